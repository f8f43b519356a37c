"""Behaviour metrics from the runtime's events: how fast, how varied and how fair the robot is.

They measure the limits the paper names (section V): slow reaction in groups, repetitive
behaviour, one person served while others wait. `BehaviorMetrics` is a subscriber: feed it the
events live (`bus.subscribe(metrics)`) or from a log (`metrics_from_log(path)`), then read
`report()`. It keeps only sums and the decisions, so an hours-long log streams through it.

Definitions (times are the events' `t`, seconds on the runtime's clock):

- **Stimulus**: a `PersonOfInterestChange` (to a person or to None), or an `ObservationChange` of
  the person who is the person of interest at that moment.
- **Answer**: the first later `DecisionEvent` for the stimulus's person (and, for an observation
  change, with that observation). A stimulus still waiting when a newer one replaces it (any
  person-of-interest change; an observation change of the same person) is *superseded*: the
  robot never answered it. One decision may answer several stimuli (a new person of interest
  and their first observation), each measured from its own time.
- **Decision latency**: answer time − stimulus time (turn-taking and engine delays).
- **Reaction latency**: motion start − stimulus time, where the motion start is the first
  `TransitionStart` to the decision's motion after the decision and before the next decision
  (exact: the runtime publishes it when the new motion begins). Without one (the motion did not
  change, or the runtime published no transitions) it is the first `JointsEvent` after the
  decision (the event log thins joints to 25 Hz but always keeps that one, so a log gives the
  run's own figures); `motion_start` counts which source each reaction used. A decision followed by neither before
  the next decision (or the end) never moved the robot: its stimuli are counted `unexecuted`.
- **Distinct states per minute**: the mean, over consecutive whole minutes from the first event,
  of the number of states the robot was in for some time during the minute (a log shorter than
  a minute is one window). The state before the first decision is its `previous_state`.
- **Repeat share**: the share of decisions (after the first) whose motion is the previous
  decision's motion.
- **State entropy**: Shannon entropy, in bits, of the share of time spent in each state.
- **Attention fairness**: Jain's index (Σx)² / (n·Σx²) over the people who were ever present
  together with someone else, where x is the share of that shared time during which the person
  was the person of interest. Shares, not seconds, so someone who left early is not counted as
  served less; time alone with the robot does not count, as there is nobody to be fair to.
  Presence comes from `FrameEvent`s; a watchdog "lost" empties the scene until the next frame.
- **Time to first engagement**: time from the first person appearing (first frame with people,
  or first observation change) to the first decision at or after it whose person is not None.
- **Watchdog**: the number of "lost" and "resumed" `WatchdogEvent`s.
"""

from __future__ import annotations

import itertools
from collections import Counter, defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.stats import entropy

from masquerade.events import (
    DecisionEvent,
    Event,
    FrameEvent,
    JointsEvent,
    ObservationChange,
    PersonOfInterestChange,
    TransitionStart,
    WatchdogEvent,
    read_event_log,
)

MINUTE = 60.0


SECONDS_DIGITS = 6
"""Summed durations are reported to the microsecond: a run's live figures and its log's then agree
although the log may split an interval at other event times (float sums differ in the last bit)."""


@dataclass(frozen=True, slots=True)
class Summary:
    """Median, 95th percentile (linear interpolation) and maximum; None when there are no values."""

    count: int
    median: float | None
    p95: float | None
    max: float | None

    @classmethod
    def of(cls, values: Sequence[float]) -> Summary:
        if not values:
            return cls(0, None, None, None)
        array = np.asarray(values, dtype=float)
        return cls(len(values), float(np.median(array)), float(np.percentile(array, 95)), float(array.max()))


@dataclass(frozen=True, slots=True)
class Latency:
    reaction: Summary
    decision: Summary
    motion_start: dict[str, int]
    superseded: int
    unexecuted: int
    pending_at_end: int


@dataclass(frozen=True, slots=True)
class Diversity:
    states_visited: int
    distinct_states_per_minute: float | None
    repeat_motion_share: float | None
    state_entropy_bits: float | None


@dataclass(frozen=True, slots=True)
class Attention:
    jain_index: float | None
    shared_seconds: float
    attention_share: dict[str, float]
    attended_seconds: dict[str, float]


@dataclass(frozen=True, slots=True)
class MetricsReport:
    duration: float
    decisions: int
    people: int
    latency: Latency
    diversity: Diversity
    attention: Attention
    time_to_first_engagement: float | None
    watchdog: dict[str, int]

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True, slots=True)
class _Stimulus:
    t: float
    person: str | None
    observation: str | None  # None: a person-of-interest change, answered by any decision for the person


@dataclass(slots=True)
class _Reaction:
    """Stimuli answered by one decision, waiting for the decision's motion to start."""

    stimuli: list[float]
    motion: str
    first_joints: float | None = None

    def latencies(self, start: float) -> list[float]:
        return [start - t for t in self.stimuli]


def jain_index(values: Sequence[float]) -> float | None:
    """(Σx)² / (n·Σx²): 1 when all equal, 1/n when one value holds everything; None if all are 0."""
    array = np.asarray(values, dtype=float)
    squares = float(np.sum(array**2))
    if array.size == 0 or squares == 0.0:
        return None
    return float(array.sum() ** 2 / (array.size * squares))


class BehaviorMetrics:
    """A subscriber accumulating the metrics of one session; see the module docstring."""

    def __init__(self) -> None:
        self._start: float | None = None
        self._end = 0.0
        self._clock: float | None = None
        self._people: frozenset[str] = frozenset()
        self._seen: set[str] = set()
        self._person_of_interest: str | None = None
        self._first_person: float | None = None
        self._first_engagement: float | None = None
        self._pending: list[_Stimulus] = []
        self._reaction: _Reaction | None = None
        self._reaction_latencies: list[float] = []
        self._decision_latencies: list[float] = []
        self._motion_start: Counter[str] = Counter()
        self._superseded = 0
        self._unexecuted = 0
        self._decisions: list[DecisionEvent] = []
        self._shared: defaultdict[str, float] = defaultdict(float)
        self._attended_shared: defaultdict[str, float] = defaultdict(float)
        self._attended: defaultdict[str, float] = defaultdict(float)
        self._shared_seconds = 0.0
        self._watchdog: Counter[str] = Counter()

    def on_event(self, event: Event) -> None:
        self._advance(event.t)
        if isinstance(event, FrameEvent):
            self._people = frozenset(person.id for person in event.people)
            self._seen |= self._people
            self._person_of_interest = event.person_of_interest
            if self._people and self._first_person is None:
                self._first_person = event.t
        elif isinstance(event, PersonOfInterestChange):
            self._superseded += len(self._pending)
            self._pending = [_Stimulus(event.t, event.person, None)]
            self._person_of_interest = event.person
        elif isinstance(event, ObservationChange):
            self._seen.add(event.person)
            if self._first_person is None:
                self._first_person = event.t
            if event.person == self._person_of_interest:
                kept = [s for s in self._pending if s.observation is None or s.person != event.person]
                self._superseded += len(self._pending) - len(kept)
                self._pending = [*kept, _Stimulus(event.t, event.person, event.observation)]
        elif isinstance(event, DecisionEvent):
            self._on_decision(event)
        elif isinstance(event, TransitionStart):
            if self._reaction is not None and event.to_motion == self._reaction.motion:
                self._finish_reaction(self._reaction, event.t, "transition_start")
        elif isinstance(event, JointsEvent):
            if self._reaction is not None and self._reaction.first_joints is None:
                self._reaction.first_joints = event.t
        elif isinstance(event, WatchdogEvent):
            self._watchdog[event.status] += 1
            if event.status == "lost":
                self._people = frozenset()

    def _advance(self, t: float) -> None:
        """Credit the time since the last event to the people present and the person of interest."""
        if self._start is None:
            self._start = t
        self._end = max(self._end, t)
        if self._clock is not None and t > self._clock:
            elapsed = t - self._clock
            if self._person_of_interest is not None and self._person_of_interest in self._people:
                self._attended[self._person_of_interest] += elapsed
            if len(self._people) >= 2:
                self._shared_seconds += elapsed
                for person in self._people:
                    self._shared[person] += elapsed
                if self._person_of_interest in self._people:
                    self._attended_shared[str(self._person_of_interest)] += elapsed
        self._clock = t if self._clock is None else max(self._clock, t)

    def _on_decision(self, decision: DecisionEvent) -> None:
        if self._reaction is not None:
            if self._reaction.first_joints is None:
                self._unexecuted += len(self._reaction.stimuli)
                self._reaction = None
            else:
                self._finish_reaction(self._reaction, self._reaction.first_joints, "joints")
        if (
            self._first_engagement is None
            and decision.person is not None
            and self._first_person is not None
            and decision.t >= self._first_person
        ):
            self._first_engagement = decision.t
        answered = [
            s
            for s in self._pending
            if s.person == decision.person
            and (s.observation is None or s.observation == decision.observation)
        ]
        if answered:
            self._pending = [s for s in self._pending if s not in answered]
            self._decision_latencies.extend(decision.t - s.t for s in answered)
            self._reaction = _Reaction([s.t for s in answered], decision.motion)
        self._decisions.append(decision)

    def _finish_reaction(self, reaction: _Reaction, start: float, source: str) -> None:
        self._reaction_latencies.extend(reaction.latencies(start))
        self._motion_start[source] += len(reaction.stimuli)
        self._reaction = None

    def report(self) -> MetricsReport:
        """The metrics so far; a reaction still waiting for a transition uses its first joints event."""
        reaction_latencies = list(self._reaction_latencies)
        motion_start = Counter(self._motion_start)
        unexecuted = self._unexecuted
        waiting = self._reaction
        if waiting is not None and waiting.first_joints is None:
            unexecuted += len(waiting.stimuli)
        elif waiting is not None and waiting.first_joints is not None:
            reaction_latencies += waiting.latencies(waiting.first_joints)
            motion_start["joints"] += len(waiting.stimuli)
        shares = {p: self._attended_shared.get(p, 0.0) / self._shared[p] for p in sorted(self._shared)}
        start = self._start if self._start is not None else 0.0
        first_person = self._first_person
        engagement = self._first_engagement
        return MetricsReport(
            duration=self._end - start,
            decisions=len(self._decisions),
            people=len(self._seen),
            latency=Latency(
                reaction=Summary.of(reaction_latencies),
                decision=Summary.of(self._decision_latencies),
                motion_start={source: motion_start[source] for source in ("transition_start", "joints")},
                superseded=self._superseded,
                unexecuted=unexecuted,
                pending_at_end=len(self._pending),
            ),
            diversity=diversity(self._decisions, start, self._end),
            attention=Attention(
                jain_index=jain_index(list(shares.values())),
                shared_seconds=round(self._shared_seconds, SECONDS_DIGITS),
                attention_share=shares,
                attended_seconds={
                    p: round(self._attended.get(p, 0.0), SECONDS_DIGITS) for p in sorted(self._seen)
                },
            ),
            time_to_first_engagement=(
                engagement - first_person if engagement is not None and first_person is not None else None
            ),
            watchdog={status: self._watchdog[status] for status in ("lost", "resumed")},
        )


def state_segments(
    decisions: Sequence[DecisionEvent], start: float, end: float
) -> list[tuple[str, float, float]]:
    """(state, from, to) for the whole session; the state before the first decision is its previous."""
    if not decisions:
        return []
    times = [start, *(d.t for d in decisions), end]
    states = [decisions[0].previous_state, *(d.state for d in decisions)]
    return [(state, times[i], times[i + 1]) for i, state in enumerate(states) if times[i + 1] > times[i]]


def diversity(decisions: Sequence[DecisionEvent], start: float, end: float) -> Diversity:
    segments = state_segments(decisions, start, end)
    if not segments:
        return Diversity(0, None, None, None)
    duration = end - start
    windows = [(start, end)] if duration < MINUTE else []
    for k in range(int(duration // MINUTE)):
        windows.append((start + k * MINUTE, start + (k + 1) * MINUTE))
    per_window = [len({s for s, a, b in segments if min(b, hi) > max(a, lo)}) for lo, hi in windows]
    time_in: defaultdict[str, float] = defaultdict(float)
    for state, a, b in segments:
        time_in[state] += b - a
    repeats = [d.motion == previous.motion for previous, d in itertools.pairwise(decisions)]
    return Diversity(
        states_visited=len(time_in),
        distinct_states_per_minute=float(np.mean(per_window)),
        repeat_motion_share=sum(repeats) / len(repeats) if repeats else None,
        state_entropy_bits=float(entropy(list(time_in.values()), base=2)),
    )


def compute_metrics(events: Iterable[Event]) -> MetricsReport:
    metrics = BehaviorMetrics()
    for event in events:
        metrics.on_event(event)
    return metrics.report()


def metrics_from_log(path: Path) -> MetricsReport:
    """The metrics of an event log written by `masquerade.events.EventLog`."""
    return compute_metrics(read_event_log(path))
