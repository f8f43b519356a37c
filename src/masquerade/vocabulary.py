"""The robot's cues as data: motions, facial expressions and the observation factors of a person.

This is the ground floor: perception produces `Observation`s and `Guest`s and behaviour consumes
them, and both only know this module. The default vocabulary is the paper's (13 motions, 12 faces, 72
observations, Table I), plus `nobody` for an empty scene.
"""

from __future__ import annotations

import hashlib
import itertools
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import TypeVar

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from masquerade.io import InputError, load_model

NOBODY_KEY = "nobody"
T = TypeVar("T")
NAME_PATTERN = r"^[A-Za-z0-9_\-]+$"


@dataclass(frozen=True, slots=True)
class Observation:
    """What one person does, as (factor, value) pairs in vocabulary order; empty means nobody."""

    values: tuple[tuple[str, str], ...]
    key: str = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        key = ";".join(f"{name}={value}" for name, value in self.values) if self.values else NOBODY_KEY
        object.__setattr__(self, "key", key)

    @classmethod
    def parse(cls, key: str) -> Observation:
        """The inverse of `key`: `raised_hands=0;distance=far;...` or `nobody`."""
        if key == NOBODY_KEY:
            return NOBODY
        pairs = []
        for part in key.split(";"):
            name, sep, value = part.partition("=")
            if not sep or not name or not value:
                raise ValueError(f"observation key {key!r}: {part!r} is not name=value")
            pairs.append((name, value))
        return cls(tuple(pairs))

    def get(self, factor: str) -> str | None:
        """The value of one factor, or None when this observation lacks it (nobody)."""
        for name, value in self.values:
            if name == factor:
                return value
        return None

    @property
    def is_nobody(self) -> bool:
        return not self.values

    def __str__(self) -> str:
        return self.key


NOBODY = Observation(())


@dataclass(frozen=True, slots=True)
class Guest:
    """One tracked person at one instant, as perception gives them to the behaviour engine.

    `curiosity` is the raw Φ(p) of equation (5), habituation included; turn-taking refines it.
    `heading` is atan2(y, x) of the person in the robot's body frame (REP-103: 0 straight ahead of
    the body, positive to its left), the direction the robot turns to face them.
    """

    id: str
    observation: Observation
    curiosity: float
    heading: float
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)


class Cue(BaseModel):
    """A motion or facial expression the robot can show."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    name: str = Field(pattern=NAME_PATTERN)
    description: str = Field(min_length=1, description="One line, shown to the language model.")


class Factor(BaseModel):
    """One discrete feature of a person, such as distance close|far."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    name: str = Field(pattern=NAME_PATTERN)
    description: str = Field(min_length=1)
    values: tuple[str, ...] = Field(min_length=2)
    wording: dict[str, str] = Field(
        default_factory=dict,
        description="Each value in plain words, as the language model reads it (`far: far away`).",
    )

    @field_validator("values", mode="before")
    @classmethod
    def _values_as_text(cls, values: object) -> object:
        # YAML reads `0` as an int; factor values are labels.
        if isinstance(values, list | tuple):
            return tuple(str(value) for value in values)
        return values

    @field_validator("values")
    @classmethod
    def _distinct_names(cls, values: tuple[str, ...]) -> tuple[str, ...]:
        _require_distinct(values, "value")
        for value in values:
            if not value or any(ch in value for ch in ";= "):
                raise ValueError(f"value {value!r} must be non-empty without ';', '=' or spaces")
        return values

    @model_validator(mode="after")
    def _wording_of_own_values(self) -> Factor:
        unknown = sorted(set(self.wording) - set(self.values))
        if unknown:
            raise ValueError(f"wording given for unknown value(s) {unknown}; values are {list(self.values)}")
        return self

    def words(self, value: str) -> str:
        """One value in plain words; a value without wording reads as `description: value`."""
        return self.wording.get(value) or f"{self.description}: {value}"


class Impossible(BaseModel):
    """Factor values that cannot occur together, why, and which observation answers for them.

    A behaviour database still has a row for such an observation (a vocabulary change must not make
    old databases invalid), filled from the observation with `read_as` applied.
    """

    model_config = ConfigDict(frozen=True, extra="forbid")
    when: dict[str, str] = Field(min_length=1, description="The factor values that never occur together.")
    reason: str = Field(min_length=1)
    read_as: dict[str, str] = Field(
        min_length=1, description="The values that replace them to give the observation that stands in."
    )

    @field_validator("when", "read_as", mode="before")
    @classmethod
    def _values_as_text(cls, values: object) -> object:
        if isinstance(values, dict):
            return {str(name): str(value) for name, value in values.items()}
        return values

    def matches(self, observation: Observation) -> bool:
        return all(observation.get(name) == value for name, value in self.when.items())


class Vocabulary(BaseModel):
    """Motions, faces and observation factors; the observations are every combination of factors."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    name: str = Field(pattern=NAME_PATTERN)
    motions: tuple[Cue, ...] = Field(min_length=1)
    faces: tuple[Cue, ...] = Field(min_length=1)
    factors: tuple[Factor, ...] = Field(min_length=1)
    impossible: tuple[Impossible, ...] = Field(
        default=(), description="Observations the perception never produces, with the reason."
    )

    @model_validator(mode="after")
    def _distinct(self) -> Vocabulary:
        _require_distinct([m.name for m in self.motions], "motion")
        _require_distinct([f.name for f in self.faces], "face")
        _require_distinct([f.name for f in self.factors], "factor")
        return self

    @model_validator(mode="after")
    def _impossible_within_factors(self) -> Vocabulary:
        values = {f.name: f.values for f in self.factors}
        for index, rule in enumerate(self.impossible):
            for part in ("when", "read_as"):
                for name, value in getattr(rule, part).items():
                    if value not in values.get(name, ()):
                        raise ValueError(f"impossible.{index}.{part}: {name}={value} is not in the factors")
        for observation in self.observations:
            stand_in = self._stand_in(observation)
            if stand_in is not None and self._stand_in(stand_in) is not None:
                raise ValueError(f"{observation.key} reads as {stand_in.key}, which is impossible as well")
        return self

    @cached_property
    def motion_names(self) -> tuple[str, ...]:
        return tuple(m.name for m in self.motions)

    @cached_property
    def face_names(self) -> tuple[str, ...]:
        return tuple(f.name for f in self.faces)

    @cached_property
    def factor_values(self) -> dict[str, tuple[str, ...]]:
        return {f.name: f.values for f in self.factors}

    @cached_property
    def observations(self) -> tuple[Observation, ...]:
        """Every combination of factor values, first factor varying slowest."""
        names = [f.name for f in self.factors]
        return tuple(
            Observation(tuple(zip(names, combo, strict=True)))
            for combo in itertools.product(*(f.values for f in self.factors))
        )

    @cached_property
    def observation_keys(self) -> tuple[str, ...]:
        """The keys a behaviour database must cover for every state: all observations, then `nobody`."""
        return (*(o.key for o in self.observations), NOBODY_KEY)

    def impossible_reason(self, key: str) -> str | None:
        """Why the observation `key` never occurs, or None when it can."""
        observation = Observation.parse(key)
        return next((rule.reason for rule in self.impossible if rule.matches(observation)), None)

    def _stand_in(self, observation: Observation) -> Observation | None:
        rule = next((rule for rule in self.impossible if rule.matches(observation)), None)
        if rule is None:
            return None
        return Observation(tuple((name, rule.read_as.get(name, value)) for name, value in observation.values))

    @cached_property
    def stand_ins(self) -> dict[str, str]:
        """Each impossible observation's key → the key of the possible one whose next state it takes."""
        pairs = ((o.key, self._stand_in(o)) for o in self.observations)
        return {key: stand_in.key for key, stand_in in pairs if stand_in is not None}

    @cached_property
    def possible_keys(self) -> tuple[str, ...]:
        """The observation keys that can occur (what an infuser asks about), `nobody` last."""
        return tuple(key for key in self.observation_keys if key not in self.stand_ins)

    def complete_row(self, row: Mapping[str, T]) -> dict[str, T]:
        """A row over the possible keys made whole: each impossible key takes its stand-in's entry."""
        return {key: row[self.stand_ins.get(key, key)] for key in self.observation_keys}

    def describe(self, key: str) -> str:
        """An observation in plain words: `someone far away, looking at you, ...`, or nobody."""
        if key == NOBODY_KEY:
            return "nobody is there"
        observation = Observation.parse(key)
        words = [factor.words(observation.get(factor.name) or "?") for factor in self.factors]
        return "someone " + ", ".join(words)

    @cached_property
    def sha256(self) -> str:
        """Content hash, so a behaviour database can tell which vocabulary it was built for."""
        canonical = json.dumps(self.model_dump(mode="json"), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(canonical.encode()).hexdigest()

    def observation(self, **values: str | int) -> Observation:
        """Build a valid observation from factor values: `vocab.observation(raised_hands=1, ...)`."""
        unknown = set(values) - set(self.factor_values)
        if unknown:
            raise ValueError(f"unknown factor(s) {sorted(unknown)}; factors are {list(self.factor_values)}")
        pairs = []
        for factor in self.factors:
            if factor.name not in values:
                raise ValueError(f"factor {factor.name!r} missing")
            value = str(values[factor.name])
            if value not in factor.values:
                raise ValueError(f"{factor.name}={value!r} is not one of: {', '.join(factor.values)}")
            pairs.append((factor.name, value))
        return Observation(tuple(pairs))

    def to_dict(self) -> dict[str, object]:
        """The `masquerade vocabulary --json` shape."""
        return {
            "name": self.name,
            "sha256": self.sha256,
            "motions": list(self.motion_names),
            "faces": list(self.face_names),
            "factors": {name: list(values) for name, values in self.factor_values.items()},
            "observations": list(self.observation_keys),
            "impossible": {key: self.impossible_reason(key) for key in self.stand_ins},
        }


def _require_distinct(names: list[str] | tuple[str, ...], what: str) -> None:
    seen: set[str] = set()
    for name in names:
        if name in seen:
            raise ValueError(f"{what} {name!r} appears twice")
        seen.add(name)


DEFAULT_VOCABULARY = "mask"


def load_vocabulary(path: Path | str | None = None) -> Vocabulary:
    """Load a vocabulary file, or the shipped default (`mask`) when no path is given."""
    if path is None:
        return default_vocabulary()
    return load_model(Vocabulary, Path(path))


_default: Vocabulary | None = None


def default_vocabulary() -> Vocabulary:
    """The paper's vocabulary, shipped as package data (parsed once)."""
    global _default
    if _default is None:
        resource = resources.files("masquerade") / "data" / "vocabulary" / f"{DEFAULT_VOCABULARY}.yaml"
        with resources.as_file(resource) as path:
            _default = load_model(Vocabulary, path)
    return _default


__all__ = [
    "NOBODY",
    "NOBODY_KEY",
    "Cue",
    "Factor",
    "Impossible",
    "InputError",
    "Observation",
    "Vocabulary",
    "default_vocabulary",
    "load_vocabulary",
]
