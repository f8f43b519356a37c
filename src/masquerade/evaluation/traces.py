"""Runs of personas through scenarios on the simulated clock, each recorded as a `Trace`: what the
robot decided in answer to which observation, and how long it showed each motion and face with or
without people in view. The suite splits the runs into a training and a test half."""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from masquerade.events import DecisionEvent, Event, FaceEvent, FrameEvent
from masquerade.io import InputError
from masquerade.perception.sources.crowds import random_crowd
from masquerade.perception.sources.scenario import (
    Scenario,
    SimSource,
    load_scenario,
)
from masquerade.vocabulary import Vocabulary

if TYPE_CHECKING:
    from masquerade.actions.library import ActionLibrary

_MAX_FRAME_GAP = 0.1  # s: time credited per frame at most, so a camera gap is not counted as shown


@dataclass(frozen=True, slots=True)
class Case:
    """One run of the suite: a scenario, its name, the seed, and the half it belongs to."""

    scenario: Scenario
    name: str
    seed: int
    split: str  # "train" | "test"


def suite(scenarios: Sequence[str], seeds: int, crowds: int | None = None) -> list[Case]:
    """The shipped scenarios split alternately (1st, 3rd, ... train; 2nd, 4th, ... test), each run
    with `seeds` seeds (even for training, odd for testing), and `crowds` random crowds per half
    (default `seeds`; a crowd's layout comes from its seed)."""
    if seeds < 1:
        raise InputError(f"--seeds must be at least 1, not {seeds}")
    cases = []
    for i, argument in enumerate(scenarios):
        split = "train" if i % 2 == 0 else "test"
        offset = 0 if split == "train" else 1
        name = Path(argument).stem if argument.endswith((".yaml", ".yml", ".json")) else argument
        scenario = load_scenario(argument)
        cases += [Case(scenario, name, 2 * k + offset, split) for k in range(seeds)]
    for k in range(seeds if crowds is None else crowds):
        for split, seed in (("train", 2 * k), ("test", 2 * k + 1)):
            crowd = random_crowd(np.random.default_rng([7, seed]), name=f"random-{seed}")
            cases.append(Case(crowd, crowd.name, seed, split))
    return cases


@dataclass(frozen=True, slots=True)
class Choice:
    """One decision: the observation it answered and the motion and face it chose."""

    t: float
    observation: str
    person: str | None
    motion: str
    face: str


@dataclass(frozen=True, slots=True)
class Trace:
    persona: str
    case: Case
    choices: tuple[Choice, ...]
    shown_with_people: dict[str, float]  # "motion:NAME" / "face:NAME" → seconds shown with someone in view
    shown_alone: dict[str, float]  # the same with nobody in view
    seconds_with_people: float
    seconds_alone: float


class TraceRecorder:
    """A subscriber keeping a run's decisions and how long each cue was shown, with people or alone."""

    def __init__(self) -> None:
        self.choices: list[Choice] = []
        self.with_people: defaultdict[str, float] = defaultdict(float)
        self.alone: defaultdict[str, float] = defaultdict(float)
        self._motion: str | None = None
        self._face: str | None = None
        self._last_frame: float | None = None

    def on_event(self, event: Event) -> None:
        if isinstance(event, DecisionEvent):
            self.choices.append(Choice(event.t, event.observation, event.person, event.motion, event.face))
            self._motion = event.motion
        elif isinstance(event, FaceEvent):
            self._face = event.face
        elif isinstance(event, FrameEvent):
            if self._last_frame is not None:
                elapsed = min(event.t - self._last_frame, _MAX_FRAME_GAP)
                counter = self.with_people if event.people else self.alone
                counter["seconds"] += elapsed
                if self._motion is not None:
                    counter[f"motion:{self._motion}"] += elapsed
                if self._face is not None:
                    counter[f"face:{self._face}"] += elapsed
            self._last_frame = event.t

    def trace(self, persona: str, case: Case) -> Trace:
        def shown(counter: dict[str, float]) -> dict[str, float]:
            return {key: value for key, value in counter.items() if key != "seconds"}

        return Trace(
            persona,
            case,
            tuple(self.choices),
            shown(self.with_people),
            shown(self.alone),
            self.with_people["seconds"],
            self.alone["seconds"],
        )


def run_trace(persona: str, case: Case, library: ActionLibrary, vocabulary: Vocabulary) -> Trace:
    """Run one persona through one case on the simulated clock."""
    from masquerade.session import open_runtime

    source = SimSource(case.scenario, np.random.default_rng(case.seed))
    runtime = open_runtime(
        persona,
        source,
        seed=case.seed,
        library=library,
        vocabulary=vocabulary,
        source_name=f"sim:{case.name}",
    )
    recorder = TraceRecorder()
    runtime.bus.subscribe(recorder)
    try:
        runtime.run()
    finally:
        runtime.driver.close()
        runtime.source.close()
    return recorder.trace(persona, case)


def run_suite(
    personas: Sequence[str],
    cases: Sequence[Case],
    library: ActionLibrary,
    vocabulary: Vocabulary,
    progress: Callable[[str], None] | None = None,
) -> list[Trace]:
    traces = []
    for persona in personas:
        for case in cases:
            if progress is not None:
                progress(f"{persona} in {case.name} (seed {case.seed})")
            traces.append(run_trace(persona, case, library, vocabulary))
    return traces


def run_name(trace: Trace) -> str:
    """A run's name in the answers: persona@scenario#seed."""
    return f"{trace.persona}@{trace.case.name}#{trace.case.seed}"
