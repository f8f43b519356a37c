"""The behaviour selection engine: when to step the persona's state machine, and to what.

The paper decides at two points: the observation of the person of interest changes, or the
person of interest changes. Beyond the paper: a minimum dwell time per motion (a trigger that
comes sooner waits, and the situation at the end of the dwell decides), `nobody` when the scene
is empty, an idle timeout that re-queries an unchanged situation (so a bored persona can yawn),
stochastic rows sampled with an injected RNG, and an optional penalty on repeating recent motions.
"""

from __future__ import annotations

import random
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

from masquerade.behavior.database import BehaviorDatabase, State
from masquerade.behavior.turn_taking import TurnTaking
from masquerade.vocabulary import NOBODY, Guest, Observation

INITIAL = "initial"
OBSERVATION = "observation"
PERSON = "person"
IDLE = "idle"


@dataclass(frozen=True, slots=True)
class EngineConfig:
    """When the engine decides.

    min_dwell           seconds a new motion plays before an observation change may replace it (a
                        decision that kept the motion starts no dwell: there is nothing to protect). A new
                        person of interest is answered at once: turn-taking's minimum turn already
                        spaces those out, and a crowd needs a robot that reacts (section V).
    idle_timeout        seconds of an unchanged situation after which the table is asked again.
    repetition_penalty  0..1: weight lost by a next state per appearance among the last
                        `repetition_window` states (only stochastic rows can avoid repeats).
    """

    min_dwell: float = 0.5
    idle_timeout: float = 20.0
    repetition_penalty: float = 0.0
    repetition_window: int = 3


@dataclass(frozen=True, slots=True)
class Decision:
    """A state chosen at time t, and why: the trigger, the person and the observation it answered."""

    t: float
    previous_state: State
    state: State
    trigger: str
    person: str | None
    observation: Observation
    heading: float
    reason: str

    @property
    def changed(self) -> bool:
        return self.state != self.previous_state


class BehaviorEngine:
    """Steps a behaviour database with the guests of each instant."""

    def __init__(
        self,
        database: BehaviorDatabase,
        *,
        config: EngineConfig | None = None,
        turn_taking: TurnTaking | None = None,
        rng: random.Random | None = None,
    ) -> None:
        self.database = database
        self.config = config or EngineConfig()
        self.turn_taking = turn_taking or TurnTaking()
        self.rng = rng or random.Random(0)
        self._states = {s.name: s for s in database.states}
        self.state = self._states[database.initial_state]
        self.person_of_interest: str | None = None
        self.observation: Observation = NOBODY
        self.heading = 0.0
        self._last_change_t: float | None = None
        self._last_query_t = 0.0
        self._pending: str | None = INITIAL
        self._recent: deque[str] = deque(maxlen=max(1, self.config.repetition_window))

    def step(self, t: float, guests: Sequence[Guest]) -> Decision | None:
        """Advance to time t; returns a decision when the table was consulted, else None."""
        person = self.turn_taking.update(t, guests)
        guest = next((g for g in guests if g.id == person), None) if person is not None else None
        observation = guest.observation if guest else NOBODY
        if guest is not None:
            self.heading = guest.heading
        if person != self.person_of_interest:
            # Overrides a pending observation change (the new person must be answered and aimed
            # at now) and the initial trigger (a person in view on the first frame is answered).
            self._pending = PERSON
        elif self._pending is None:
            # perception hands over the same object for the same observation: == only when it does not
            if observation is not self.observation and observation != self.observation:
                self._pending = OBSERVATION
            elif t - self._last_query_t >= self.config.idle_timeout:
                self._pending = IDLE
        self.person_of_interest = person
        self.observation = observation
        if self._pending is None:
            return None
        dwelling = self._last_change_t is not None and t - self._last_change_t < self.config.min_dwell
        if dwelling and self._pending != PERSON:
            return None
        return self._decide(t, self._pending)

    def _decide(self, t: float, trigger: str) -> Decision:
        previous = self.state
        if trigger == INITIAL:
            chosen = previous
            reason = f"initial state of {self.database.persona.name}"
        else:
            row = self.database.distribution(previous.name, self.observation.key)
            chosen = self._states[self._sample(row)]
            who = (
                "nobody is there" if self.person_of_interest is None else f"person {self.person_of_interest}"
            )
            reason = f"{_TRIGGER_TEXT[trigger]}: {who}, {self.observation.key} → {chosen.name}"
            if len(row) > 1:
                reason += f" (p={row[chosen.name]:.2f})"
        # the states are the database's own, told apart by name (pydantic's == compares every field)
        if chosen.name != previous.name or trigger == INITIAL:
            self._last_change_t = t
        self.state = chosen
        self._pending = None
        self._last_query_t = t
        self._recent.append(chosen.motion)
        return Decision(
            t=t,
            previous_state=previous,
            state=chosen,
            trigger=trigger,
            person=self.person_of_interest,
            observation=self.observation,
            heading=self.heading,
            reason=reason,
        )

    def _sample(self, row: dict[str, float]) -> str:
        if len(row) == 1:
            return next(iter(row))
        penalty = self.config.repetition_penalty
        if penalty == 0.0:  # no weight lost to repeats: the row's own probabilities
            return self.rng.choices(list(row), weights=list(row.values()))[0]
        weights = [
            p * (1.0 - penalty) ** sum(m == self._states[name].motion for m in self._recent)
            for name, p in row.items()
        ]
        if sum(weights) <= 0.0:
            weights = list(row.values())
        return self.rng.choices(list(row), weights=weights)[0]


_TRIGGER_TEXT = {
    OBSERVATION: "observation changed",
    PERSON: "person of interest changed",
    IDLE: "unchanged for the idle timeout",
}
