"""The offline backend: traits → affect → motions, faces, transitions; deterministic and explained."""

from __future__ import annotations

import pytest

from masquerade.behavior.database import Persona, find_problems, load_database, statistics
from masquerade.persona.infuser import infuse, motion_bounds
from masquerade.persona.offline import appraise, build_offline, probability_row
from masquerade.persona.presets import PRESETS, preset, preset_database_path
from masquerade.vocabulary import NOBODY

ENGAGING = {"wave_hand_big", "wave_hand_small", "attract_closer", "teasing"}
REJECTING = {"push_away", "cross_arms"}
EXTROVERTED = ["extroverted-cooperative", "extroverted-uncooperative", "minion", "captain-america"]
INTROVERTED = ["introverted-cooperative", "introverted-uncooperative", "spock", "sloth"]
UNCOOPERATIVE = ["extroverted-uncooperative", "introverted-uncooperative", "scrooge"]
COOPERATIVE = ["extroverted-cooperative", "introverted-cooperative", "captain-america"]


def motions(name: str, vocab) -> set[str]:
    chosen = preset(name)
    database, _ = build_offline(Persona(name=chosen.title, description=chosen.description), vocab)
    return {state.motion for state in database.states}


@pytest.mark.parametrize("name", [p.name for p in PRESETS])
def test_every_preset_builds_a_valid_database_that_matches_the_shipped_one(name, vocab):
    result = infuse(name, vocab)
    database = result.database
    assert find_problems(database, vocab) == []
    lower, upper = motion_bounds(vocab)
    assert lower <= len(database.states) <= upper
    assert statistics(database, vocab).never_left == ()
    shipped = load_database(preset_database_path(name), vocab)
    assert shipped.model_dump(exclude={"provenance"}) == database.model_dump(exclude={"provenance"})
    assert shipped.provenance.backend == "offline"


def test_extroverted_personas_choose_more_engaging_motions_than_introverted_ones(vocab):
    engaging = {name: len(motions(name, vocab) & ENGAGING) for name in EXTROVERTED + INTROVERTED}
    for extrovert, introvert in zip(EXTROVERTED, INTROVERTED, strict=True):
        assert engaging[extrovert] > engaging[introvert], engaging
    assert min(engaging[n] for n in EXTROVERTED) >= 1 and max(engaging[n] for n in INTROVERTED) == 0


def test_uncooperative_personas_choose_more_rejecting_motions_than_cooperative_ones(vocab):
    rejecting = {name: len(motions(name, vocab) & REJECTING) for name in UNCOOPERATIVE + COOPERATIVE}
    for rude, kind in zip(UNCOOPERATIVE, COOPERATIVE, strict=True):
        assert rejecting[rude] > rejecting[kind], rejecting


def test_characters_show_their_signature_cues(vocab):
    def cues(name: str) -> set[tuple[str, str]]:
        database = infuse(name, vocab).database
        return {(s.motion, s.face) for s in database.states}

    assert ("hide_away", "scared") in cues("cowardly-lion")
    assert ("teasing", "tongue_out") in cues("minion")
    assert ("push_away", "angry") in cues("scrooge")
    assert ("standstill", "neutral") in cues("spock")


def test_the_same_text_gives_the_same_database(vocab):
    text = "A nervous but friendly robot that hides when people come too close."
    assert infuse(text, vocab).database.model_dump(exclude={"provenance"}) == infuse(
        text, vocab
    ).database.model_dump(exclude={"provenance"})


def test_crowding_a_timid_persona_makes_it_hide_and_greeting_a_friendly_one_makes_it_engage(vocab):
    close_approach = vocab.observation(
        raised_hands=0, distance="close", gaze="gaze", hand_velocity="not_waving", approaching="approach"
    )
    wave = vocab.observation(
        raised_hands=1, distance="far", gaze="gaze", hand_velocity="waving", approaching="static"
    )
    lion = infuse("cowardly-lion", vocab).database
    assert all(lion.transitions[s.name][close_approach.key] == "hide_away" for s in lion.states)
    friendly = infuse("extroverted-cooperative", vocab).database
    assert all(friendly.transitions[s.name][wave.key] in ENGAGING for s in friendly.states)


def test_appraisal_reads_observations_as_social_situations(vocab):
    def situation(**values: object) -> str:
        return appraise(vocab.observation(**values)).situation  # type: ignore[arg-type]

    base = {"raised_hands": 0, "distance": "far", "gaze": "no_gaze", "hand_velocity": "not_waving"}
    assert appraise(NOBODY).situation == "nobody"
    assert situation(**base, approaching="static") == "ignoring"
    assert situation(**base, approaching="leave") == "leaving"
    assert situation(**base, approaching="approach") == "approaching"
    assert situation(**{**base, "distance": "close"}, approaching="approach") == "crowding_in"
    assert situation(**{**base, "gaze": "gaze"}, approaching="static") == "attending"
    assert (
        situation(**{**base, "raised_hands": 2, "hand_velocity": "waving"}, approaching="static")
        == "greeting"
    )


def test_a_temperature_gives_probability_rows_that_sum_to_one(vocab):
    persona = Persona(name="Minion", description=preset("minion").description)
    database, _ = build_offline(persona, vocab, temperature=0.3)
    assert find_problems(database, vocab) == []
    assert statistics(database, vocab).stochastic_rows > 0


def test_probability_rows_drop_the_unlikely_tail_and_collapse_to_a_name():
    assert probability_row({"a": 1, "b": 1, "c": 1}) == {"a": 0.333334, "b": 0.333333, "c": 0.333333}
    assert probability_row({"a": 99, "b": 1}) == "a"


def test_explanation_names_the_traits_and_why_each_motion_was_chosen(vocab):
    result = infuse("scrooge", vocab)
    assert result.explanation is not None
    text = "\n".join(result.explanation.lines)
    assert "agreeableness     -1.00" in text and "greedy" in text
    for state in result.database.states:
        assert f"  {state.name} " in text
    assert "initial state: cross_arms" in text
