"""Reading a persona text: affect and traits from the lexicon, behaviour cues tied to situations."""

from __future__ import annotations

from importlib import resources

import pytest

from masquerade.persona.traits import find_cues, parse_lexicon, read_text, shipped_lexicon


def cues(text: str) -> dict[str, tuple[bool, set[str]]]:
    return {"/".join(h.names): (h.negated, set(h.situations)) for h in find_cues(text) if h.kind == "motion"}


def test_the_lexicon_is_large_and_states_its_source_and_licence():
    lexicon = shipped_lexicon()
    assert len(lexicon.entries) >= 2000
    assert sum(len(key) > 1 for key in lexicon.entries) >= 50  # multi-word expressions
    header = (resources.files("masquerade.persona") / "lexicon.txt").read_text().splitlines()[:8]
    assert any("Written for masquerade" in line for line in header)
    assert any("licence" in line for line in header)


def test_words_the_old_lexicon_missed_are_read():
    for word, dimension, sign in [
        ("sad", "valence", -1),
        ("happy", "valence", 1),
        ("bored", "arousal", -1),
        ("lonely", "valence", -1),
        ("suspicious", "agreeableness", -1),
        ("grief", "valence", -1),
        ("charming", "agreeableness", 1),
        ("haughty", "dominance", 1),
        ("proud", "dominance", 1),
        ("flirt", "extraversion", 1),
    ]:
        assert sign * read_text(f"A {word} robot.").scores[dimension] > 0.3, word
    # everyday manners and states, as people describe a character in ordinary words
    barista = read_text("A barista who is always in a hurry and has no time for chit-chat.")
    assert barista.arousal > 0.3 and barista.agreeableness < 0.1
    assert read_text("A bouncer who takes no nonsense.").dominance > 0.5
    assert read_text("An overworked nurse at the end of a long night shift.").arousal < -0.3


def test_everyday_words_carry_no_trait():
    reading = read_text("It walks down the room to talk about those things that went wrong, then leaves.")
    assert all(abs(value) < 0.3 for value in reading.scores.values()), reading.as_dict()


def test_inflections_negation_intensifiers_and_contrast():
    assert read_text("It sobs.").hits and read_text("It is sobbing.").hits
    shy, not_shy, very_shy = (read_text(t).extraversion for t in ("Shy.", "Not shy.", "Very shy."))
    assert very_shy < shy < 0 < not_shy
    assert read_text("Never angry.").agreeableness >= 0 and read_text("Angry.").agreeableness < 0
    kind_but_shy, shy_but_kind = read_text("Kind but shy."), read_text("Shy but kind.")
    assert shy_but_kind.agreeableness > kind_but_shy.agreeableness
    assert kind_but_shy.extraversion < shy_but_kind.extraversion
    assert read_text("It can't wait to play.").extraversion > 0  # an idiom, not a negation


def test_what_an_attitude_is_about_describes_it_less_than_the_persona():
    janitor = read_text("A grumpy old janitor, tired of noisy happy children.")
    assert janitor.valence < 0 and janitor.agreeableness < 0  # the children are happy, not him
    nurse, dogs = read_text("A kind nurse, afraid of aggressive dogs."), read_text("Aggressive dogs.")
    assert dogs.agreeableness < 0 < nurse.agreeableness
    assert next(h for h in nurse.hits if h.words == "aggressive").scale < 0.5
    # the scope ends with the segment: what comes after "and" is the persona again
    scales = {h.words: h.scale for h in read_text("Fond of cats and cheerful.").hits}
    assert scales["cats"] < 0.5 and scales["cheerful"] == 1.0


def test_multi_word_expressions_are_read_whole():
    reading = read_text("A bad-tempered old man.")
    assert reading.hits[0].words == "bad tempered"
    assert reading.agreeableness < -0.3
    custom = parse_lexicon("A+.9 | full_of_beans\nA-.9 | beans")
    assert read_text("full of beans", custom).agreeableness > 0.5


def test_descriptions_without_names_are_still_characters():
    pirate, wizard = read_text("A grumpy old pirate."), read_text("A grumpy old wizard.")
    assert pirate.as_dict() != wizard.as_dict() and wizard.openness > pirate.openness


def test_cues_name_motions_and_the_situations_the_text_ties_them_to():
    assert cues("A butler who greets every guest with a bow.") == {
        "small_bow": (False, {"greeting", "approaching"})
    }
    assert cues("It hides whenever anyone gets near.") == {
        "hide_away": (False, {"approaching", "crowding_in"})
    }
    assert cues("A teacher who waves the children over.") == {"attract_closer": (False, set())}
    assert cues("A doorman who waves them goodbye.") == {"wave_hand_small": (False, {"leaving"})}
    assert cues("It never cries.") == {"cry": (True, set())}
    assert cues("A troll who shoves people away and yawns when alone.") == {
        "push_away": (False, set()),
        "yawn": (False, {"nobody"}),
    }
    assert "wave_hand_big/wave_hand_small" in cues("It waves at you.")  # big or small: the affect decides


@pytest.mark.parametrize(
    ("text", "motion"),
    [
        ("It dozes off.", "yawn"),
        ("It naps.", "yawn"),
        ("She pokes fun at everyone.", "teasing"),
        ("He folds his arms.", "cross_arms"),
        ("It is weeping.", "cry"),
        ("He beckons you closer.", "attract_closer"),
        ("He pushes people away.", "push_away"),
        ("She would rather read.", "read_book"),
        ("It looks around.", "look_around"),
        ("She curtsies.", "small_bow"),
    ],
)
def test_paraphrases_and_inflections_of_motions(text, motion):
    assert motion in cues(text)
