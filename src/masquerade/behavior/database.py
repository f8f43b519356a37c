"""The behaviour database: a persona's finite-state machine over (motion, face) states.

For every state and every observation (the vocabulary's 72 plus `nobody`) it names the next
state, or gives a `{state: probability}` row (the stochastic transitions the paper left as future
work). The file is JSON in the `masquerade.behavior/1` format of DESIGN.md.
"""

from __future__ import annotations

import json
import math
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

from masquerade.io import InputError, atomic_write_text, load_model
from masquerade.vocabulary import NAME_PATTERN, Vocabulary

FORMAT: Literal["masquerade.behavior/1"] = "masquerade.behavior/1"
PROBABILITY_TOLERANCE = 1e-6

# Strict: a probability written as `true` or "1.0" is a mistake to point at, not a value to guess.
Probability = Annotated[float, Field(strict=True)]
NextState = str | dict[str, Probability]


class Persona(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(min_length=1)
    description: str = ""


class VocabularyRef(BaseModel):
    """Which vocabulary the database was built for (its content hash)."""

    model_config = ConfigDict(extra="forbid")
    name: str
    sha256: str


class State(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    name: str = Field(pattern=NAME_PATTERN)
    motion: str
    face: str


class Provenance(BaseModel):
    """How the database was made; backends add their own fields (parameters, prompt hashes)."""

    model_config = ConfigDict(extra="allow")
    backend: str
    model: str | None = None
    mode: str | None = None
    calls: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    seconds: float = 0.0


class BehaviorDatabase(BaseModel):
    """A persona's behaviour: states, the initial state, and the next state for every (state, observation)."""

    model_config = ConfigDict(extra="forbid")
    format: Literal["masquerade.behavior/1"] = FORMAT
    persona: Persona
    vocabulary: VocabularyRef
    states: list[State] = Field(min_length=1)
    initial_state: str
    transitions: dict[str, dict[str, NextState]]
    provenance: Provenance

    def state(self, name: str) -> State:
        for state in self.states:
            if state.name == name:
                return state
        raise KeyError(name)

    def distribution(self, state: str, observation: str) -> dict[str, float]:
        """The next-state row as probabilities (a plain name is probability 1)."""
        entry = self.transitions[state][observation]
        return {entry: 1.0} if isinstance(entry, str) else dict(entry)


@dataclass(frozen=True, slots=True)
class Problem:
    """One thing wrong with a database, located by state and observation where it has them."""

    message: str
    state: str | None = None
    observation: str | None = None

    def __str__(self) -> str:
        where = []
        if self.state is not None:
            where.append(f"state {self.state!r}")
        if self.observation is not None:
            where.append(f"observation {self.observation!r}")
        return f"{', '.join(where)}: {self.message}" if where else self.message


def find_problems(database: BehaviorDatabase, vocabulary: Vocabulary) -> list[Problem]:
    """Everything that makes the database unusable with this vocabulary; empty when valid."""
    problems: list[Problem] = []
    names = [s.name for s in database.states]
    known = set(names)
    if len(known) != len(names):
        duplicates = sorted({n for n in names if names.count(n) > 1})
        problems.append(Problem(f"state names appear twice: {', '.join(duplicates)}"))
    for state in database.states:
        if state.motion not in vocabulary.motion_names:
            problems.append(Problem(f"motion {state.motion!r} is not in the vocabulary", state.name))
        if state.face not in vocabulary.face_names:
            problems.append(Problem(f"face {state.face!r} is not in the vocabulary", state.name))
    if database.initial_state not in known:
        problems.append(Problem(f"initial_state {database.initial_state!r} is not a state"))
    for name in database.transitions:
        if name not in known:
            problems.append(Problem("transitions given for a state that does not exist", name))
    observations = vocabulary.observation_keys
    for name in names:
        row = database.transitions.get(name)
        if row is None:
            problems.append(Problem("no transitions", name))
            continue
        for observation in observations:
            if observation not in row:
                problems.append(Problem("missing transition", name, observation))
            else:
                problems.extend(_entry_problems(row[observation], known, name, observation))
        for observation in sorted(row.keys() - set(observations)):
            problems.append(Problem("observation is not in the vocabulary", name, observation))
    return problems


def _entry_problems(entry: NextState, known: set[str], state: str, observation: str) -> list[Problem]:
    if isinstance(entry, str):
        entry = {entry: 1.0}
    if not entry:
        return [Problem("empty probability row", state, observation)]
    problems = [
        Problem(f"next state {target!r} does not exist", state, observation)
        for target in entry
        if target not in known
    ]
    if any(not math.isfinite(p) or p < 0 for p in entry.values()):
        problems.append(Problem("probabilities must be finite and >= 0", state, observation))
    elif abs(sum(entry.values()) - 1.0) > PROBABILITY_TOLERANCE:
        problems.append(Problem(f"probabilities sum to {sum(entry.values()):.6g}, not 1", state, observation))
    return problems


def load_database(path: Path | str, vocabulary: Vocabulary) -> BehaviorDatabase:
    """Read and fully validate a database file; every problem is reported in one `InputError`."""
    path = Path(path)
    database = load_model(BehaviorDatabase, path)
    problems = find_problems(database, vocabulary)
    if problems:
        raise InputError("\n".join(f"{path}: {problem}" for problem in problems))
    return database


def save_database(database: BehaviorDatabase, path: Path | str) -> None:
    """Write atomically, so an interrupted build never leaves half a database."""
    text = json.dumps(database.model_dump(mode="json"), indent=1, ensure_ascii=False)
    atomic_write_text(Path(path), text + "\n")


@dataclass(frozen=True, slots=True)
class Statistics:
    states: int
    reachable: tuple[str, ...]
    unreachable: tuple[str, ...]
    self_loop_share: float
    stochastic_rows: int
    mean_entropy_bits: float
    never_left: tuple[str, ...]
    vocabulary_matches: bool

    def to_dict(self) -> dict[str, object]:
        return {
            "states": self.states,
            "reachable": list(self.reachable),
            "unreachable": list(self.unreachable),
            "self_loop_share": self.self_loop_share,
            "stochastic_rows": self.stochastic_rows,
            "mean_entropy_bits": self.mean_entropy_bits,
            "never_left": list(self.never_left),
            "vocabulary_matches": self.vocabulary_matches,
        }


def statistics(database: BehaviorDatabase, vocabulary: Vocabulary) -> Statistics:
    """Shape of a valid database: reachability, self-loops, randomness and dead ends."""
    observations = vocabulary.observation_keys
    successors: dict[str, set[str]] = {}
    self_mass = 0.0
    entropies = []
    for state in database.states:
        successors[state.name] = set()
        for observation in observations:
            row = database.distribution(state.name, observation)
            successors[state.name].update(target for target, p in row.items() if p > 0)
            self_mass += row.get(state.name, 0.0)
            if len(row) > 1:
                entropies.append(-sum(p * math.log2(p) for p in row.values() if p > 0))
    reachable = _reachable(database.initial_state, successors)
    order = [s.name for s in database.states]
    return Statistics(
        states=len(order),
        reachable=tuple(n for n in order if n in reachable),
        unreachable=tuple(n for n in order if n not in reachable),
        self_loop_share=self_mass / (len(order) * len(observations)),
        stochastic_rows=len(entropies),
        mean_entropy_bits=sum(entropies) / len(entropies) if entropies else 0.0,
        never_left=tuple(n for n in order if successors[n] == {n}),
        vocabulary_matches=database.vocabulary.sha256 == vocabulary.sha256,
    )


def _reachable(start: str, successors: dict[str, set[str]]) -> set[str]:
    seen = {start}
    queue = deque([start])
    while queue:
        for target in successors[queue.popleft()]:
            if target not in seen:
                seen.add(target)
                queue.append(target)
    return seen
