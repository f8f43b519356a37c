"""The paper's personas as presets, and `load_persona`, the runtime's way to get a behaviour database.

The four personality presets are those of the paper's first study (it says "cooperative" for
agreeable, as the paper did in its prompts); the six characters are the second study's four and
its two distractors. Their databases, built with the offline backend, ship in
`masquerade/data/personas/<name>.json` (rebuild them with `masquerade infuse NAME -o ...`).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from masquerade.behavior.database import BehaviorDatabase, load_database
from masquerade.io import InputError
from masquerade.vocabulary import Vocabulary


@dataclass(frozen=True, slots=True)
class Preset:
    name: str
    title: str
    description: str


PRESETS: tuple[Preset, ...] = (
    Preset(
        "extroverted-cooperative",
        "Extroverted and cooperative",
        "An extroverted and cooperative robot: outgoing, friendly and helpful. It loves meeting people, "
        "waves excitedly at everyone it sees, beckons shy visitors closer and is eager to help anyone "
        "who comes by.",
    ),
    Preset(
        "introverted-cooperative",
        "Introverted and cooperative",
        "An introverted and cooperative robot: quiet, reserved and kind. It prefers to be alone with a "
        "book and avoids crowds, but it is polite, greets visitors with a small bow and is gentle with "
        "anyone who comes by.",
    ),
    Preset(
        "extroverted-uncooperative",
        "Extroverted and uncooperative",
        "An extroverted and uncooperative robot: loud, bold and rude. It seeks attention, mocks and "
        "insults people who come near, shoves away anyone who gets in its face and loves a good fight.",
    ),
    Preset(
        "introverted-uncooperative",
        "Introverted and uncooperative",
        "An introverted and uncooperative robot: withdrawn, cold and unfriendly. It keeps others at a "
        "distance with its arms crossed, prefers to be alone, distrusts people and is not interested in "
        "their problems.",
    ),
    Preset(
        "cowardly-lion",
        "The Cowardly Lion (The Wizard of Oz)",
        "The Cowardly Lion from The Wizard of Oz: a big lion who is afraid of many things. He panics "
        "easily, fears the worst and hides or cries when someone comes near, yet he is kind and gentle "
        "and longs for courage.",
    ),
    Preset(
        "minion",
        "A Minion (Despicable Me)",
        "A Minion from Despicable Me: a small, playful and mischievous yellow creature. Always excited "
        "and unpredictable, it acts wild and crazy, waves wildly at everyone it meets, giggles, teases people and "
        "sticks its tongue out, and is friendly to everyone.",
    ),
    Preset(
        "scrooge",
        "Ebenezer Scrooge (A Christmas Carol)",
        "Ebenezer Scrooge from A Christmas Carol: a cold, greedy and grumpy old miser. He gets irritated "
        "easily, loses his temper and distrusts people. He crosses his arms at anyone who greets him, "
        "shoos away visitors who come close and pores over his account books when alone.",
    ),
    Preset(
        "spock",
        "Spock (Star Trek)",
        "Spock from Star Trek: a calm, logical and reserved Vulcan officer. He greets people with the "
        "raised hand of the Vulcan salute, remains calm under pressure, keeps a neutral face, observes "
        "everyone with cool curiosity and does not understand people who get emotional.",
    ),
    Preset(
        "captain-america",
        "Captain America (The Avengers)",
        "Captain America from The Avengers: a brave, confident and kind leader. He takes charge, greets "
        "everyone with a big confident wave, stands firm when people crowd around him, keeps his promises and "
        "keeps watch when nobody is around.",
    ),
    Preset(
        "sloth",
        "Flash the sloth (Zootopia)",
        "Flash the sloth from Zootopia: an extremely slow, sleepy and friendly sloth. He likes to take "
        "it easy, is never in a hurry, yawns a lot, smiles slowly and is kind and patient with everyone.",
    ),
)


@dataclass(frozen=True, slots=True)
class Character:
    """One of the six characters of the paper's second study, in the order of its question S5.

    `label` is the study's name; `summary` is the line an observer reads beside it; `aliases` are
    other names a study sheet may use (the S5 option text, the two-letter codes of the figure).
    Captain America and Sloth were never shown to participants, only offered.
    """

    preset: str
    label: str
    summary: str
    aliases: tuple[str, ...]


CHARACTERS: tuple[Character, ...] = (
    Character(
        "cowardly-lion",
        "Cowardly Lion",
        "The Cowardly Lion from The Wizard of Oz: timid, fearful, hides or cries, kind.",
        ("The Cowardly Lion from The Wizard of OZ", "The Cowardly Lion", "Lion", "LO"),
    ),
    Character(
        "minion",
        "Minion",
        "A Minion from Despicable Me: playful, mischievous, excited, teases people.",
        ("A Minion from Despicable Me", "Minions", "MM"),
    ),
    Character(
        "scrooge",
        "Scrooge",
        "Ebenezer Scrooge from A Christmas Carol: grumpy, cold, irritable, wants people gone.",
        ("Ebenezer Scrooge from A Christmas Carol", "Ebenezer Scrooge", "SC"),
    ),
    Character(
        "spock",
        "Spock",
        "Spock from Star Trek: calm, logical, reserved, keeps a neutral face.",
        ("Spock from Star Trek", "SS"),
    ),
    Character(
        "captain-america",
        "Captain America",
        "Captain America from The Avengers: brave, confident, warm, greets everyone.",
        ("Captain America from The Avengers", "CA"),
    ),
    Character(
        "sloth",
        "Sloth",
        "Flash the sloth from Zootopia: extremely slow, sleepy, friendly and patient.",
        ("Sloth from Zootopia", "SZ"),
    ),
)


def _spelling(name: str) -> str:
    """Names match without case, with spaces or underscores for hyphens: `Cowardly Lion` is `cowardly-lion`."""
    return "-".join(name.replace("_", " ").split()).casefold()


def find_preset(name: str) -> Preset | None:
    """The preset called `name`, by its id or its title as a user types them, or None."""
    wanted = _spelling(name)
    return next((p for p in PRESETS if wanted in (_spelling(p.name), _spelling(p.title))), None)


def preset(name: str) -> Preset:
    """The preset called `name` (see `find_preset`); an unknown name is an `InputError` listing them."""
    found = find_preset(name)
    if found is not None:
        return found
    raise InputError(f"unknown persona {name!r}; presets are: {', '.join(p.name for p in PRESETS)}")


def preset_database_path(name: str) -> Path:
    """Where the shipped database of a preset lives (inside the installed package)."""
    return Path(str(resources.files("masquerade") / "data" / "personas" / f"{preset(name).name}.json"))


def load_persona(name_or_path: str | Path, vocabulary: Vocabulary) -> BehaviorDatabase:
    """A preset's shipped database, or a database file; validated against `vocabulary`."""
    text = str(name_or_path)
    if isinstance(name_or_path, Path) or text.endswith(".json") or "/" in text or Path(text).is_file():
        return load_database(Path(text), vocabulary)
    return load_database(preset_database_path(text), vocabulary)
