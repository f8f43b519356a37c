"""Writes data/personas/shy_librarian.json from the hand-written rules below.

The rules are the example's content, written by hand before any persona infuser existed; this
script only spells them out over the vocabulary's 72 observations + nobody.
"""

from pathlib import Path

from masquerade.behavior.database import (
    BehaviorDatabase,
    Persona,
    Provenance,
    State,
    VocabularyRef,
    find_problems,
    save_database,
)
from masquerade.vocabulary import Observation, default_vocabulary

STATES = [
    State(name="read_book", motion="read_book", face="reading_book"),
    State(name="look_around", motion="look_around", face="confused"),
    State(name="small_bow", motion="small_bow", face="smile"),
    State(name="wave_hand_small", motion="wave_hand_small", face="smile"),
    State(name="hide_away", motion="hide_away", face="scared"),
]


def next_state(current: str, o: Observation) -> str:
    if o.is_nobody:
        return "read_book"
    close, gaze = o.get("distance") == "close", o.get("gaze") == "gaze"
    hands, waving, moving = o.get("raised_hands"), o.get("hand_velocity") == "waving", o.get("approaching")
    if close and (moving == "approach" or hands == "2"):
        return "hide_away"  # too much, too near
    if waving and hands != "0":
        return "small_bow" if close else "wave_hand_small"
    if moving == "leave":
        return "wave_hand_small" if gaze and current != "read_book" else "read_book"
    if not gaze:
        return "read_book"
    if current == "read_book":
        return "look_around"  # noticed someone looking
    if current == "hide_away":
        return "look_around" if not close else "hide_away"
    return "small_bow" if close else current


def main() -> None:
    vocabulary = default_vocabulary()
    observations = [*vocabulary.observations, Observation(())]
    database = BehaviorDatabase(
        persona=Persona(
            name="Shy librarian",
            description="A shy, polite librarian who would rather read; written by hand as an example.",
        ),
        vocabulary=VocabularyRef(name=vocabulary.name, sha256=vocabulary.sha256),
        states=STATES,
        initial_state="read_book",
        transitions={s.name: {o.key: next_state(s.name, o) for o in observations} for s in STATES},
        provenance=Provenance(backend="hand-written", mode="rules", calls=0),
    )
    assert not find_problems(database, vocabulary)
    save_database(database, Path(__file__).parents[1] / "src/masquerade/data/personas/shy_librarian.json")


if __name__ == "__main__":
    main()
