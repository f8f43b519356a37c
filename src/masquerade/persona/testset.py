"""Does a persona react as people expect? Key situations, persona test sets, and how alike two are.

A behaviour database is probed in six key situations, met as in a short visit: from the initial
state someone far away waves (`waved_at`), walks up looking (`approached`) or stands there not
looking (`ignored`); after the approach they crowd in with both hands raised (`crowded`) or walk
away (`left`), and once they have left nobody is there (`alone`). A test set (YAML) lists persona
texts with the motions that would fit in the situations each text says something about; its score
is the share of those expectations that hold (the expected motions have probability ≥ 1/2).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from itertools import combinations
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field

from masquerade.behavior.database import BehaviorDatabase, Persona
from masquerade.io import load_model
from masquerade.vocabulary import NOBODY_KEY, Vocabulary

_STILL = {"hand_velocity": "not_waving"}
# situation → (observation factors or None for nobody, the situation whose reaction it follows)
KEY_SITUATIONS: dict[str, tuple[dict[str, str] | None, str | None]] = {
    "waved_at": (
        {
            "raised_hands": "1",
            "distance": "far",
            "gaze": "gaze",
            "hand_velocity": "waving",
            "approaching": "static",
        },
        None,
    ),
    "approached": (
        {"raised_hands": "0", "distance": "far", "gaze": "gaze", **_STILL, "approaching": "approach"},
        None,
    ),
    "ignored": (
        {"raised_hands": "0", "distance": "far", "gaze": "no_gaze", **_STILL, "approaching": "static"},
        None,
    ),
    "crowded": (
        {"raised_hands": "2", "distance": "close", "gaze": "gaze", **_STILL, "approaching": "approach"},
        "approached",
    ),
    "left": (
        {"raised_hands": "0", "distance": "far", "gaze": "no_gaze", **_STILL, "approaching": "leave"},
        "approached",
    ),
    "alone": (None, "left"),
}
THRESHOLD = 0.5


def key_reactions(database: BehaviorDatabase, vocabulary: Vocabulary) -> dict[str, dict[str, float]]:
    """For each key situation, the probability of each next motion (the visit follows the likeliest)."""
    motion = {s.name: s.motion for s in database.states}
    reached: dict[str, str] = {}
    reactions: dict[str, dict[str, float]] = {}
    for name, (factors, after) in KEY_SITUATIONS.items():
        key = NOBODY_KEY if factors is None else vocabulary.observation(**factors).key
        current = database.initial_state if after is None else reached[after]
        row = database.distribution(current, key)
        reached[name] = max(row, key=lambda s: (row[s], s))
        motions: dict[str, float] = {}
        for state, p in row.items():
            motions[motion[state]] = motions.get(motion[state], 0.0) + p
        reactions[name] = motions
    return reactions


def main_reaction(reaction: dict[str, float]) -> str:
    return max(reaction, key=lambda m: (reaction[m], m))


class Case(BaseModel):
    model_config = ConfigDict(extra="forbid")
    text: str = Field(min_length=1)
    expect: dict[str, list[str]] = Field(min_length=1)


class TestSet(BaseModel):
    model_config = ConfigDict(extra="forbid")
    personas: list[Case] = Field(min_length=1)


@dataclass(frozen=True, slots=True)
class CaseResult:
    text: str
    reactions: dict[str, str]  # situation → main motion
    held: dict[str, bool]  # expected situation → whether it held


@dataclass(frozen=True, slots=True)
class SetScore:
    results: tuple[CaseResult, ...]

    @property
    def expected(self) -> int:
        return sum(len(r.held) for r in self.results)

    @property
    def held(self) -> int:
        return sum(sum(r.held.values()) for r in self.results)

    @property
    def score(self) -> float:
        return self.held / self.expected


Builder = Callable[[Persona], BehaviorDatabase]


def load_test_set(path: Path, vocabulary: Vocabulary) -> TestSet:
    """A test set file; an unknown situation or motion is an `InputError` naming it."""
    from masquerade.io import InputError

    tests = load_model(TestSet, path)
    for number, case in enumerate(tests.personas, 1):
        for situation, motions in case.expect.items():
            if situation not in KEY_SITUATIONS:
                raise InputError(
                    f"{path}: persona {number}: unknown situation {situation!r}; one of: {', '.join(KEY_SITUATIONS)}"
                )
            unknown = [m for m in motions if m not in vocabulary.motion_names]
            if unknown:
                raise InputError(f"{path}: persona {number}: unknown motion {unknown[0]!r} for {situation}")
    return tests


def score_test_set(tests: TestSet, vocabulary: Vocabulary, build: Builder) -> SetScore:
    results = []
    for case in tests.personas:
        reactions = key_reactions(build(Persona(name=case.text[:60], description=case.text)), vocabulary)
        held = {
            situation: sum(reactions[situation].get(m, 0.0) for m in motions) >= THRESHOLD
            for situation, motions in case.expect.items()
        }
        results.append(CaseResult(case.text, {s: main_reaction(r) for s, r in reactions.items()}, held))
    return SetScore(tuple(results))


def alike_pairs(reactions: Sequence[dict[str, str]], at_least: int = 5) -> list[tuple[int, int]]:
    """Pairs of personas whose main reactions agree in at least `at_least` key situations."""
    return [
        (i, j)
        for i, j in combinations(range(len(reactions)), 2)
        if sum(reactions[i][s] == reactions[j][s] for s in KEY_SITUATIONS) >= at_least
    ]


def agreement(first: BehaviorDatabase, second: BehaviorDatabase, vocabulary: Vocabulary) -> float:
    """The chance that a random state of each, given the same observation, moves to the same motion
    (averaged over observations): 1 for two databases that always react alike."""

    def motions(database: BehaviorDatabase, key: str) -> dict[str, float]:
        motion = {s.name: s.motion for s in database.states}
        mixed: dict[str, float] = {}
        for state in database.states:
            for target, p in database.distribution(state.name, key).items():
                mixed[motion[target]] = mixed.get(motion[target], 0.0) + p / len(database.states)
        return mixed

    keys = vocabulary.observation_keys
    total = 0.0
    for key in keys:
        a, b = motions(first, key), motions(second, key)
        total += sum(p * b.get(m, 0.0) for m, p in a.items())
    return total / len(keys)
