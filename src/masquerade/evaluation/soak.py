"""Soak test: hours of random crowds on the simulated clock, with every output checked.

A random crowd (`perception.sources.crowds.random_crowd`: 0 to 10 people arriving and leaving,
keypoint noise and dropouts, a few camera gaps) runs for H simulated hours through one runtime. It passes when:

- no exception escapes the loop;
- every joint command is within the robot's joint specs: the driver's `LimitGuard` must never
  have had to limit or refuse one (it checks position, velocity and acceleration, declared and
  between consecutive commands), and the robot's state after every command is checked here directly
  (position in [lower, upper], |velocity| and |acceleration| within their maxima);
- every decision is valid: its states are in the behaviour database, its motion and face are the
  state's, and its observation is one of the vocabulary's keys;
- memory is flat: tracemalloc's traced size, sampled every simulated minute, grows by less than
  `MEMORY_TOLERANCE` from the sample at 10 % of the run to the end;
- on the wall clock (`wall_seconds` of another random crowd, run in real time through a stream
  robot on 127.0.0.1): a robot-side client (`drivers.monitor.SpeedMonitor`) never sees a joint
  faster than `WALL_SPEED_LIMIT` × its max velocity over any 0.2 s window.
"""

from __future__ import annotations

import time
import traceback
import tracemalloc
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers.base import RobotDriver, RobotState
from masquerade.events import DecisionEvent, Event, FrameEvent, WarningEvent, WatchdogEvent
from masquerade.io import InputError
from masquerade.perception.sources.crowds import random_crowd

if TYPE_CHECKING:
    from masquerade.actions.library import ActionLibrary
    from masquerade.behavior.database import BehaviorDatabase
    from masquerade.vocabulary import Vocabulary

MEMORY_TOLERANCE = 2 * 1024 * 1024  # bytes of growth after warm-up that still count as flat
WALL_SPEED_LIMIT = 1.1  # the most a robot may see of a joint's max velocity, on the wall clock
SAMPLE_PERIOD = 60.0  # simulated seconds between memory samples
_KEPT = 10  # problems kept verbatim (all are counted)


class CheckedDriver:
    """A driver that checks each command before the real driver gets it, and the state after."""

    def __init__(self, inner: RobotDriver, joints: tuple[JointSpec, ...]) -> None:
        self.inner = inner
        self.guard = inner.guard
        self.problems: list[str] = []
        self.violations = 0
        self.commands = 0
        names = inner.state().names
        self._specs = [(names.index(spec.name), spec) for spec in joints]

    def _problem(self, text: str) -> None:
        self.violations += 1
        if len(self.problems) < _KEPT:
            self.problems.append(text)

    def send(self, command: JointCommand) -> None:
        self.commands += 1
        self.inner.send(command)
        state = self.inner.state()
        for i, spec in self._specs:
            position, velocity, acceleration = state.positions[i], state.velocities[i], state.accelerations[i]
            if not spec.lower <= position <= spec.upper:
                self._problem(f"robot t={state.t:.3f} s {spec.name}: position {position:.6g} outside limits")
            if abs(velocity) > spec.max_velocity or abs(acceleration) > spec.max_acceleration:
                self._problem(f"robot t={state.t:.3f} s {spec.name}: velocity or acceleration past its limit")

    def show_face(self, face: FaceCommand) -> None:
        self.inner.show_face(face)

    def state(self) -> RobotState:
        return self.inner.state()

    def close(self) -> None:
        self.inner.close()


class SoakWatch:
    """A subscriber checking decisions and sampling memory; it keeps counters, not the events."""

    def __init__(self, database: BehaviorDatabase, vocabulary: Vocabulary) -> None:
        self.states = {state.name: state for state in database.states}
        self.observations = frozenset(vocabulary.observation_keys)
        self.decisions = 0
        self.invalid = 0
        self.problems: list[str] = []
        self.frames = 0
        self.max_people = 0
        self.people: set[str] = set()
        self.watchdog = {"lost": 0, "resumed": 0}
        self.memory: list[tuple[float, int]] = []
        self._next_sample = 0.0

    def on_event(self, event: Event) -> None:
        if isinstance(event, FrameEvent):
            self.frames += 1
            self.max_people = max(self.max_people, len(event.people))
            if len(self.people) < 100_000:
                self.people.update(p.id for p in event.people)
            if event.t >= self._next_sample:
                self._next_sample += SAMPLE_PERIOD
                self.memory.append((event.t, tracemalloc.get_traced_memory()[0]))
        elif isinstance(event, DecisionEvent):
            self.decisions += 1
            problem = self._decision_problem(event)
            if problem is not None:
                self.invalid += 1
                if len(self.problems) < _KEPT:
                    self.problems.append(f"decision t={event.t:.3f} s: {problem}")
        elif isinstance(event, WatchdogEvent):
            self.watchdog[event.status] = self.watchdog.get(event.status, 0) + 1
        elif isinstance(event, WarningEvent) and len(self.problems) < _KEPT:
            self.problems.append(f"warning t={event.t:.3f} s: {event.message}")  # the driver guard's reports

    def _decision_problem(self, event: DecisionEvent) -> str | None:
        state = self.states.get(event.state)
        if state is None or event.previous_state not in self.states:
            return f"state {event.state!r} (from {event.previous_state!r}) is not in the database"
        if (state.motion, state.face) != (event.motion, event.face):
            return f"{event.motion}/{event.face} is not state {state.name}'s {state.motion}/{state.face}"
        if event.observation not in self.observations:
            return f"observation {event.observation!r} is not in the vocabulary"
        return None


@dataclass(frozen=True, slots=True)
class SoakReport:
    persona: str
    seed: int
    sim_seconds: float
    wall_seconds: float
    speed: float
    visitors: int
    people_tracked: int
    max_people_at_once: int
    frames: int
    decisions: int
    invalid_decisions: int
    joint_commands: int
    limit_violations: int  # robot states outside the limits
    driver_guard: dict[str, int]
    watchdog: dict[str, int]
    memory_start_bytes: int
    memory_end_bytes: int
    memory_growth_bytes: int
    memory_peak_bytes: int
    memory_samples: tuple[tuple[float, int], ...]
    exception: str | None
    problems: tuple[str, ...]
    wall_clock_seconds: float = 0.0
    wall_clock_speed_ratio: float | None = None  # the worst joint speed a robot saw / max velocity

    @property
    def memory_flat(self) -> bool:
        return self.memory_growth_bytes < MEMORY_TOLERANCE

    @property
    def passed(self) -> bool:
        return (
            self.exception is None
            and self.invalid_decisions == 0
            and self.limit_violations == 0
            and sum(self.driver_guard.values()) == 0
            and self.memory_flat
            and (self.wall_clock_speed_ratio is None or self.wall_clock_speed_ratio <= WALL_SPEED_LIMIT)
        )

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["memory_samples"] = [list(sample) for sample in self.memory_samples]
        return {"passed": self.passed, "memory_flat": self.memory_flat, **data}


def soak(
    sim_hours: float,
    seed: int = 0,
    persona: str = "minion",
    *,
    max_people: int = 10,
    library: ActionLibrary | None = None,
    wall_seconds: float = 0.0,
) -> SoakReport:
    """Run one persona through `sim_hours` of random crowds seeded by `seed` and check everything,
    then `wall_seconds` on the wall clock through a stream robot whose speeds are measured."""
    from masquerade.perception.sources.scenario import SimSource
    from masquerade.session import open_runtime

    if not sim_hours > 0:
        raise InputError(f"--sim-hours must be positive, not {sim_hours}")
    seconds = sim_hours * 3600.0
    crowd = random_crowd(
        np.random.default_rng(seed),
        name=f"soak-{seed}",
        duration=seconds,
        max_people=max_people,
        mean_stay=60.0,
        gaps=True,
    )
    source = SimSource(crowd, np.random.default_rng(seed))
    runtime = open_runtime(persona, source, seed=seed, library=library, source_name=f"sim:{crowd.name}")
    checked = CheckedDriver(runtime.driver, runtime.library.robot.joints)
    runtime.driver = checked
    watch = SoakWatch(runtime.database, runtime.vocabulary)
    runtime.bus.subscribe(watch)
    exception = None
    tracing = tracemalloc.is_tracing()
    if not tracing:
        tracemalloc.start()
    started = time.perf_counter()
    end = 0.0
    try:
        end = runtime.run()
    except Exception:
        exception = traceback.format_exc(limit=8)
        end = runtime.t
    finally:
        wall = time.perf_counter() - started
        current, peak = tracemalloc.get_traced_memory()
        if not tracing:
            tracemalloc.stop()
        runtime.driver.close()
        runtime.source.close()
    samples = [*watch.memory, (end, current)]
    warm = next((bytes_ for t, bytes_ in samples if t >= 0.1 * seconds), samples[0][1])
    ratio = None
    if wall_seconds > 0 and exception is None:
        ratio = wall_clock_speed_ratio(wall_seconds, seed, persona, max_people, runtime.library)
    return SoakReport(
        persona=runtime.database.persona.name,
        seed=seed,
        sim_seconds=end,
        wall_seconds=wall,
        speed=end / wall if wall > 0 else 0.0,
        visitors=len(crowd.visitors),
        people_tracked=len(watch.people),
        max_people_at_once=watch.max_people,
        frames=watch.frames,
        decisions=watch.decisions,
        invalid_decisions=watch.invalid,
        joint_commands=checked.commands,
        limit_violations=checked.violations,
        driver_guard={"limited": checked.guard.limited, "rejected": checked.guard.rejected},
        watchdog=watch.watchdog,
        memory_start_bytes=warm,
        memory_end_bytes=current,
        memory_growth_bytes=current - warm,
        memory_peak_bytes=peak,
        memory_samples=tuple(samples),
        exception=exception,
        problems=tuple([*checked.problems, *watch.problems]),
        wall_clock_seconds=wall_seconds if ratio is not None else 0.0,
        wall_clock_speed_ratio=ratio,
    )


def wall_clock_speed_ratio(
    seconds: float, seed: int, persona: str, max_people: int, library: ActionLibrary
) -> float:
    """`seconds` of a random crowd in real time through a stream robot on 127.0.0.1, measured by a
    robot-side client: the worst joint speed it saw over any window, as a multiple of max velocity."""
    from masquerade.drivers.monitor import SpeedMonitor
    from masquerade.drivers.stream import StreamDriver
    from masquerade.perception.sources.scenario import SimSource
    from masquerade.runtime import RealTimeClock
    from masquerade.session import open_runtime

    rng = np.random.default_rng(seed + 1)
    crowd = random_crowd(rng, name=f"wall-{seed}", duration=seconds, max_people=max_people, mean_stay=10.0)
    source = SimSource(crowd, rng)
    runtime = open_runtime(
        persona, source, "stream:ws://127.0.0.1:0", seed=seed, clock=RealTimeClock(), library=library
    )
    try:
        if not isinstance(runtime.driver, StreamDriver):
            raise TypeError(f"the wall-clock soak needs a stream driver, got {type(runtime.driver).__name__}")
        monitor = SpeedMonitor(runtime.driver.url)
        try:
            runtime.run(seconds)
        finally:
            monitor.close()
    finally:
        runtime.driver.close()
        runtime.source.close()
    return monitor.ratio(library.robot.joints)
