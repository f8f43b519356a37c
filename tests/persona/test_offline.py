"""The embedded persona model: text → cues and affect → a plan per situation → a behaviour database."""

from __future__ import annotations

from itertools import combinations

import pytest

from masquerade.behavior.database import Persona, find_problems, load_database, statistics
from masquerade.persona.infuser import infuse
from masquerade.persona.offline import annotate, appraise, build_offline, probability_row
from masquerade.persona.presets import CHARACTERS, PRESETS, preset_database_path
from masquerade.persona.testset import agreement, alike_pairs, key_reactions, main_reaction
from masquerade.vocabulary import NOBODY, NOBODY_KEY, Vocabulary

CLASHES = {
    ("cross_arms", "reading_book"),
    ("hide_away", "confused"),
    ("hide_away", "smile"),
    ("cry", "smile"),
}
VARIED_TEXTS = [
    "A shy ghost that hides whenever anyone gets near.",
    "A grumpy troll who shoves people away.",
    "An overexcited puppy that can't wait to meet everybody.",
    "A butler who greets every guest with a bow.",
    "A weeping poet.",
    "A lazy cat that naps all day.",
    "A cheeky prankster who pokes fun at everyone.",
    "A librarian who would rather read.",
    "A magician who beckons passers-by closer.",
    "A suspicious guard with his arms crossed.",
]


def build(text: str, vocab: Vocabulary, **options: float):
    return build_offline(Persona(name=text[:20], description=text), vocab, **options)


def reactions(text: str, vocab: Vocabulary) -> dict[str, str]:
    database, _ = build(text, vocab)
    return {s: main_reaction(r) for s, r in key_reactions(database, vocab).items()}


def observation(vocab: Vocabulary, **values: object):
    base = {"raised_hands": 0, "distance": "far", "gaze": "gaze", "hand_velocity": "not_waving"}
    return vocab.observation(**{**base, "approaching": "static", **values})  # type: ignore[arg-type]


@pytest.mark.parametrize("name", [p.name for p in PRESETS])
def test_every_preset_is_the_shipped_database_with_a_truthful_provenance(name, vocab):
    database = infuse(name, vocab).database
    shipped = load_database(preset_database_path(name), vocab)
    assert shipped.model_dump(exclude={"provenance"}) == database.model_dump(exclude={"provenance"})
    provenance = shipped.provenance.model_dump()
    assert provenance["backend"] == "offline" and provenance["mode"] == "embedded"
    assert provenance["data"] == database.provenance.model_dump()["data"]  # built from today's lexicon


@pytest.mark.parametrize("text", [p.description for p in PRESETS] + VARIED_TEXTS)
def test_structure_4_to_6_states_all_reachable_and_used_faces_that_fit(text, vocab):
    database, _ = build(text, vocab)
    assert find_problems(database, vocab) == []
    assert 4 <= len(database.states) <= 6
    stats = statistics(database, vocab)
    assert stats.unreachable == () and stats.never_left == ()
    targets = {
        t
        for row in database.transitions.values()
        for entry in row.values()
        for t in ([entry] if isinstance(entry, str) else entry)
    }
    assert targets == {s.name for s in database.states}  # every state is somewhere a next state
    notes = annotate(vocab).motions
    for state in database.states:
        assert state.face in notes[state.motion].faces and (state.motion, state.face) not in CLASHES


def test_the_current_state_matters_a_hiding_robot_stays_hidden_while_the_person_is_close(vocab):
    database, _ = build("A timid mouse that hides whenever anyone gets near.", vocab)
    assert "hide_away" in {s.name for s in database.states}
    close = [
        o for o in vocab.observations if o.get("distance") == "close" and o.get("approaching") != "leave"
    ]
    assert all(database.transitions["hide_away"][o.key] == "hide_away" for o in close)
    others = [s.name for s in database.states if s.name != "hide_away"]
    # where the robot would not hide at first (someone near but turned away), it does not come out
    assert any(database.transitions[s][o.key] != "hide_away" for s in others for o in close)
    assert database.transitions["hide_away"][NOBODY_KEY] != "hide_away"  # alone again, it comes out


def test_named_cues_are_reached_in_the_situations_the_text_ties_them_to(vocab):
    assert reactions("A butler who greets every guest with a bow.", vocab)["waved_at"] == "small_bow"
    assert reactions("A ghost that hides whenever anyone gets near.", vocab)["crowded"] == "hide_away"
    assert reactions("A poet who weeps whenever someone walks away.", vocab)["left"] == "cry"
    assert reactions("A magician who beckons passers-by closer.", vocab)["ignored"] == "attract_closer"
    assert reactions("A troll who shoves away anyone who comes near.", vocab)["crowded"] == "push_away"
    assert reactions("A librarian who would rather read.", vocab)["alone"] == "read_book"
    assert reactions("A cat that yawns and dozes all day.", vocab)["alone"] == "yawn"
    assert reactions("A prankster who pokes fun at everyone.", vocab)["approached"] == "teasing"
    assert "cry" not in {s.motion for s in build("A sad clown who never cries.", vocab)[0].states}


def test_ten_different_characters_never_react_alike_in_five_of_six_situations(vocab):
    assert alike_pairs([reactions(text, vocab) for text in VARIED_TEXTS]) == []


def test_the_presets_differ_and_each_paper_character_has_a_reaction_of_its_own(vocab):
    databases = {p.name: infuse(p.name, vocab).database for p in PRESETS}
    for a, b in combinations(databases, 2):
        assert agreement(databases[a], databases[b], vocab) <= 0.5, (a, b)
    keyed = {
        n: {s: main_reaction(r) for s, r in key_reactions(d, vocab).items()} for n, d in databases.items()
    }
    characters = [c.preset for c in CHARACTERS]  # the six of the paper's second study
    for character in characters:
        others = [o for o in characters if o != character]
        assert any(all(keyed[character][s] != keyed[o][s] for o in others) for s in keyed[character]), (
            character
        )


def test_agreement_counts_the_same_next_motion_for_the_same_observation(vocab):
    scrooge = infuse("scrooge", vocab).database
    keys = vocab.observation_keys
    always_cross = scrooge.model_copy(
        update={"transitions": {s.name: dict.fromkeys(keys, "cross_arms") for s in scrooge.states}}
    )
    assert agreement(always_cross, always_cross, vocab) == pytest.approx(1.0)
    half = {key: "cross_arms" if i % 2 else "push_away" for i, key in enumerate(keys)}
    halved = scrooge.model_copy(update={"transitions": {s.name: half for s in scrooge.states}})
    assert agreement(always_cross, halved, vocab) == pytest.approx(36 / 73)
    assert agreement(scrooge, infuse("extroverted-cooperative", vocab).database, vocab) < 0.1


def test_texts_that_differ_in_meaning_give_different_databases(vocab):
    def dump(text: str) -> dict:
        return build(text, vocab)[0].model_dump(exclude={"provenance", "persona"})

    assert dump("A grumpy old pirate.") != dump("A grumpy old wizard.")
    assert dump("Friendly to children but cold and rude to adults.") != dump(
        "Cold and rude to children but friendly to adults."
    )
    assert dump("Not shy.") != dump("Shy.")


def test_openness_makes_a_curious_robot_look_around_and_a_closed_one_stand_still(vocab):
    assert reactions("A curious, inquisitive, imaginative robot.", vocab)["alone"] == "look_around"
    assert reactions("A conventional, traditional, unimaginative robot.", vocab)["alone"] == "standstill"


def test_an_unpredictable_persona_gets_stochastic_rows_and_a_steady_one_none(vocab):
    wild, _ = build("An impulsive, erratic, unpredictable and chaotic imp.", vocab)
    steady, _ = build("A calm, disciplined and orderly guard.", vocab)
    assert statistics(wild, vocab).stochastic_rows > 0 and statistics(steady, vocab).stochastic_rows == 0
    for row in wild.transitions.values():
        for entry in row.values():
            assert isinstance(entry, str) or sum(entry.values()) == pytest.approx(1.0)


def test_a_text_with_little_evidence_gets_a_polite_default_and_says_so(vocab):
    database, explanation = build("Darth Vader from Star Wars.", vocab)
    assert explanation.little_evidence and explanation.summary.startswith("little evidence in the text")
    assert "\n" not in explanation.summary
    keyed = {s: main_reaction(r) for s, r in key_reactions(database, vocab).items()}
    assert keyed["waved_at"] in {"wave_hand_small", "wave_hand_big", "small_bow"}
    _, rich = build("A shy ghost that hides whenever anyone gets near.", vocab)
    assert (
        not rich.little_evidence and rich.summary.startswith("understood: ") and "hide_away" in rich.summary
    )


def test_the_explanation_lists_words_cues_and_the_reaction_they_led_to(vocab):
    _, explanation = build("A grumpy guard who folds his arms when greeted.", vocab)
    text = "\n".join(explanation.lines)
    assert "grumpy" in text and '"folds his arms" → motion cross_arms when greeting' in text
    assert any(line.strip().startswith("greeting") and "cross_arms" in line for line in explanation.lines)


def test_another_vocabulary_with_unannotated_cues_still_builds(vocab):
    data = vocab.model_dump()
    data["name"] = "dance"
    data["motions"] = [*data["motions"], {"name": "moonwalk", "description": "glide backwards"}]
    other = Vocabulary.model_validate(data)
    database, _ = build("A cheerful dancer.", other)
    assert find_problems(database, other) == []


def test_appraisal_reads_observations_as_social_situations(vocab):
    def situation(**values: object) -> str:
        return appraise(observation(vocab, **values)).situation

    assert appraise(NOBODY).situation == "nobody"
    assert situation(gaze="no_gaze") == "ignoring"
    assert situation(gaze="no_gaze", approaching="leave") == "leaving"
    assert situation(approaching="approach") == "approaching"
    assert situation(distance="close", approaching="approach") == "crowding_in"
    assert situation(distance="close", raised_hands=2) == "crowding_in"
    assert situation() == "attending"
    assert situation(raised_hands=1, hand_velocity="waving") == "greeting"


def test_a_temperature_gives_probability_rows(vocab):
    database, _ = build("A playful minion.", vocab, temperature=0.3)
    assert find_problems(database, vocab) == [] and statistics(database, vocab).stochastic_rows > 0


def test_probability_rows_drop_the_unlikely_tail_and_collapse_to_a_name():
    assert probability_row({"a": 1, "b": 1, "c": 1}) == {"a": 0.333334, "b": 0.333333, "c": 0.333333}
    assert probability_row({"a": 99, "b": 1}) == "a"
