"""The whole system on one clock: pose source → perception → behaviour → actions → robot driver.

The loop runs at the control rate. Frames are read at the source's frame rate; a decision taken
at tick t starts its motion at the next tick, as on a real robot where the command for t is
already out. The clock decides what a tick costs: `SimulatedClock` runs as fast as the machine
allows and gives the same result twice; `RealTimeClock` paces the loop against the wall clock
(with a speed factor and pause, for the demo's view). Everything the loop does is published as
events (`masquerade.events`) for the viewer, the event log and the metrics.
"""

from __future__ import annotations

import math
import random
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Protocol

from masquerade.actions.faces import face_command
from masquerade.actions.library import ActionLibrary
from masquerade.actions.player import ActionPlayer
from masquerade.behavior.database import BehaviorDatabase
from masquerade.behavior.engine import BehaviorEngine, Decision, EngineConfig
from masquerade.behavior.turn_taking import TurnTaking, TurnTakingConfig
from masquerade.drivers.base import RobotDriver
from masquerade.errors import PlanningError
from masquerade.events import (
    DecisionEvent,
    Event,
    EventBus,
    FaceEvent,
    FrameEvent,
    JointsEvent,
    ObservationChange,
    PersonFrame,
    PersonOfInterestChange,
    SessionStart,
    TransitionStart,
    WarningEvent,
    WatchdogEvent,
)
from masquerade.perception.config import PerceptionConfig
from masquerade.perception.engine import Perception
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import PoseSource
from masquerade.vocabulary import Guest, Vocabulary

if TYPE_CHECKING:
    from masquerade.evaluation.metrics import MetricsReport


class Clock(Protocol):
    """Paces the loop: `wait_until(t)` returns when runtime time t may be processed."""

    def wait_until(self, t: float) -> None: ...


class SimulatedClock:
    """No waiting: simulated time runs as fast as the machine allows."""

    def wait_until(self, t: float) -> None:
        return None


class RealTimeClock:
    """Runtime time follows the wall clock × `speed`; `paused` holds it."""

    def __init__(self, speed: float = 1.0) -> None:
        self.speed = speed
        self.paused = False
        self._origin_wall = time.monotonic()
        self._origin_t = 0.0

    def set_speed(self, speed: float, now_t: float) -> None:
        """Change speed without a jump: re-anchor at the current runtime time."""
        self._origin_wall, self._origin_t = time.monotonic(), now_t
        self.speed = max(speed, 1e-3)

    def wait_until(self, t: float) -> None:
        while self.paused:
            time.sleep(0.05)
            self._origin_wall, self._origin_t = time.monotonic(), t
        delay = (t - self._origin_t) / self.speed - (time.monotonic() - self._origin_wall)
        if delay > 0:
            time.sleep(delay)


@dataclass(frozen=True, slots=True)
class RuntimeConfig:
    """How the loop runs.

    control_rate      joint commands per second.
    watchdog_timeout  seconds without a frame before the robot goes to its safe idle pose.
    seed              seeds the behaviour engine's RNG (stochastic rows).
    """

    control_rate: float = 100.0
    watchdog_timeout: float = 0.5
    seed: int = 0
    engine: EngineConfig = field(default_factory=EngineConfig)
    turn_taking: TurnTakingConfig = field(default_factory=TurnTakingConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)


class Runtime:
    """Owns one session: its source, perception, engine, player and driver, and the event bus."""

    def __init__(
        self,
        *,
        source: PoseSource,
        source_name: str,
        database: BehaviorDatabase,
        vocabulary: Vocabulary,
        library: ActionLibrary,
        driver: RobotDriver,
        bus: EventBus | None = None,
        clock: Clock | None = None,
        config: RuntimeConfig | None = None,
        personas: dict[str, BehaviorDatabase] | None = None,
    ) -> None:
        self.config = config or RuntimeConfig()
        self.source = source
        self.source_name = source_name
        self.vocabulary = vocabulary
        self.library = library
        self.driver = driver
        self.bus = bus or EventBus()
        self.clock = clock or SimulatedClock()
        # gaze is measured from the robot's camera, whose place the robot config gives
        camera = {"camera_position": library.robot.config.camera_position}
        self.perception = Perception(vocabulary, self.config.perception.model_copy(update=camera))
        self.player = ActionPlayer(library, self.config.control_rate)
        self.database = database
        self.engine = self._engine(database)
        self._personas = dict(personas or {database.persona.name: database})
        self._requested_persona: str | None = None
        self._observations: dict[str, str] = {}
        self._person_of_interest: str | None = None
        self._face: str | None = None
        self._last_frame_t = 0.0
        self._lost = False
        self._stopping = False
        self.t = 0.0

    def _engine(self, database: BehaviorDatabase) -> BehaviorEngine:
        return BehaviorEngine(
            database,
            config=self.config.engine,
            turn_taking=TurnTaking(self.config.turn_taking),
            rng=random.Random(self.config.seed),
        )

    # controls (the viewer calls these from its own thread; they only set flags read by the loop)
    @property
    def personas(self) -> Sequence[str]:
        return tuple(self._personas)

    def set_paused(self, paused: bool) -> None:
        if isinstance(self.clock, RealTimeClock):
            self.clock.paused = paused

    def set_speed(self, speed: float) -> None:
        if isinstance(self.clock, RealTimeClock):
            self.clock.set_speed(speed, self.t)

    def set_persona(self, name: str) -> None:
        if name in self._personas:
            self._requested_persona = name

    def stop(self) -> None:
        """Ask the loop to end: the robot goes to rest, then `run` returns."""
        self._stopping = True

    def run(self, seconds: float | None = None) -> float:
        """Run until `seconds` of runtime time, `stop()`, or the source's end; returns the end time.

        When the source ends, the watchdog takes the robot to rest as it would for an unplugged
        camera; in every case the loop returns once the robot is at rest, within its limits.
        """
        rate = self.config.control_rate
        frame_period = 1.0 / self.source.frame_rate
        end = math.inf if seconds is None else seconds
        source_end = math.inf if self.source.duration is None else self.source.duration
        self._publish_start(0.0)
        next_frame_t = 0.0
        tick = 0
        resting_until: float | None = None
        while True:
            t = tick / rate
            self.t = t
            self.clock.wait_until(t)
            command = self.player.step(t)
            self.driver.send(command)
            self.bus.publish(JointsEvent(t, command.names, command.positions))
            if resting_until is not None:
                if t >= resting_until:
                    return t
            elif self._stopping or t >= end:
                resting_until = t + self.player.rest(t + 1.0 / rate) + 1.0 / rate
                self._set_face(t, self._idle_face())
            elif t > source_end and self._lost and not self.player.in_transition:
                return t
            else:
                if t >= next_frame_t - 1e-9:
                    next_frame_t += frame_period
                    frame = self.source.read(t)
                    if frame is not None:
                        self._on_frame(t, frame)
                self._watchdog(t)
            tick += 1

    def _publish_start(self, t: float) -> None:
        self.bus.publish(
            SessionStart(
                t=t,
                persona=self.database.persona.name,
                robot_urdf=str(self.library.robot.urdf_path),
                source=self.source_name,
                database=self.database.model_dump(mode="json"),
            )
        )

    def _on_frame(self, t: float, frame: Frame) -> None:
        self._last_frame_t = t
        if self._lost:
            self._lost = False
            self.bus.publish(WatchdogEvent(t, "resumed", "frames are back: resuming the current state"))
            self._start_motion(t, self.engine.state.motion, self.engine.heading)
            self._set_face(t, self.engine.state.face)
        if self._requested_persona is not None:
            self._switch_persona(t, self._requested_persona)
        guests = self.perception.update(frame)
        self._publish_observations(t, guests)
        decision = self.engine.step(t, guests)
        person = self.engine.person_of_interest
        if person != self._person_of_interest:
            self.bus.publish(PersonOfInterestChange(t, self._person_of_interest, person))
            self._person_of_interest = person
        self.bus.publish(FrameEvent(t, tuple(self._person_frame(g) for g in guests), person))
        if decision is not None:
            self._act(t, decision)

    def _publish_observations(self, t: float, guests: Sequence[Guest]) -> None:
        seen = set()
        for guest in guests:
            seen.add(guest.id)
            key = guest.observation.key
            previous = self._observations.get(guest.id)
            if previous != key:
                self._observations[guest.id] = key
                self.bus.publish(ObservationChange(t, guest.id, previous, key))
        for gone in self._observations.keys() - seen:
            del self._observations[gone]

    def _person_frame(self, guest: Guest) -> PersonFrame:
        skeleton = self.perception.skeleton(guest.id)
        keypoints = dict(skeleton.keypoints) if skeleton is not None else {}
        return PersonFrame(
            id=guest.id,
            keypoints=keypoints,
            observation=guest.observation.key,
            curiosity=guest.curiosity,
            refined_curiosity=self.engine.turn_taking.refined(guest.id),
            heading=guest.heading,
        )

    def _act(self, t: float, decision: Decision) -> None:
        self.bus.publish(
            DecisionEvent(
                t=t,
                previous_state=decision.previous_state.name,
                state=decision.state.name,
                motion=decision.state.motion,
                face=decision.state.face,
                trigger=decision.trigger,
                person=decision.person,
                observation=decision.observation.key,
                reason=decision.reason,
                heading=decision.heading,
            )
        )
        if (
            decision.changed
            or decision.trigger in ("initial", "person")
            or self._off_target(decision.heading)
        ):
            self._start_motion(t, decision.state.motion, decision.heading)
        self._set_face(t, decision.state.face)

    def _off_target(self, heading: float) -> bool:
        """Restart an unchanged motion only when the person has moved by two yaw variants or more
        (40°): re-aiming at every small step would replay the motion from its start."""
        current = self.player.yaw_index
        return current is None or abs(self.library.nearest_variant(heading) - current) >= 2

    def _start_motion(self, t: float, motion: str, heading: float) -> None:
        """Plan the motion to begin at the next tick: the command for t has already been sent."""
        start = t + 1.0 / self.config.control_rate
        previous = self.player.current_motion or "rest"
        yaw = self.library.nearest_variant(heading)
        try:
            duration = self.player.play(start, motion, yaw)
        except PlanningError as error:  # no transition could be planned: keep the motion that plays
            self.bus.publish(WarningEvent(t, f"{previous} → {motion} not played: {error}"))
            return
        self.bus.publish(TransitionStart(start, previous, motion, duration, yaw))

    def _set_face(self, t: float, face: str) -> None:
        if face == self._face:
            return
        self._face = face
        command = face_command(t, face)
        self.driver.show_face(command)
        self.bus.publish(FaceEvent(t, command.face, command.emoji))

    def _idle_face(self) -> str:
        names = self.vocabulary.face_names
        return "neutral" if "neutral" in names else names[0]

    def _watchdog(self, t: float) -> None:
        if self._lost or t - self._last_frame_t <= self.config.watchdog_timeout:
            return
        self._lost = True
        duration = self.player.rest(t + 1.0 / self.config.control_rate)
        self.bus.publish(
            WatchdogEvent(
                t,
                "lost",
                f"no frame for {self.config.watchdog_timeout:g} s: robot to its rest pose in {duration:.2f} s",
            )
        )
        self._set_face(t, self._idle_face())

    def _switch_persona(self, t: float, name: str) -> None:
        self._requested_persona = None
        if name == self.database.persona.name:
            return
        self.database = self._personas[name]
        self.engine = self._engine(self.database)
        self.bus.publish(WarningEvent(t, f"persona changed to {name}"))
        self._publish_start(t)


def open_runtime(
    persona: str,
    source: str,
    driver: str = "sim",
    *,
    seed: int = 0,
    clock: Clock | None = None,
    config: RuntimeConfig | None = None,
    vocabulary: Vocabulary | None = None,
    robot: str = "default",
    personas: Sequence[str] = (),
    bus: EventBus | None = None,
    library: ActionLibrary | None = None,
) -> Runtime:
    """Build a runtime from names: a persona (preset or database file), a pose source spec
    (`sim:cafe`, `replay:FILE`, `camera:0`, ...), a driver spec (`sim`, `record:FILE`, ...).

    `personas` are further presets the viewer may switch to. The seed drives everything random:
    the scenario's noise and the engine's stochastic rows. Pass a loaded `library` to run many
    sessions without checking the robot's 91 motion variants again each time.
    """
    import numpy as np

    from masquerade.actions.library import load_library
    from masquerade.drivers.registry import open_driver
    from masquerade.perception.sources import open_source
    from masquerade.persona.presets import load_persona
    from masquerade.vocabulary import default_vocabulary

    vocab = vocabulary or default_vocabulary()
    database = load_persona(persona, vocab)
    choices = {database.persona.name: database}
    for name in personas:
        other = load_persona(name, vocab)
        choices.setdefault(other.persona.name, other)
    library = library or load_library(robot, motion_names=vocab.motion_names)
    bus = bus or EventBus()
    robot_driver = open_driver(
        driver,
        library.robot.joints,
        on_violation=lambda violation: bus.publish(WarningEvent(violation.t, str(violation))),
    )
    pose_source = open_source(source, rng=np.random.default_rng(seed))
    return Runtime(
        source=pose_source,
        source_name=source,
        database=database,
        vocabulary=vocab,
        library=library,
        driver=robot_driver,
        bus=bus,
        clock=clock,
        config=replace(config or RuntimeConfig(), seed=seed),
        personas=choices,
    )


class DecisionRecord:
    """A subscriber keeping what `masquerade simulate` reports: who got decisions, which states ran."""

    def __init__(self) -> None:
        self.per_person: dict[str, int] = {}
        self.states: list[str] = []

    def on_event(self, event: Event) -> None:
        if isinstance(event, DecisionEvent):
            person = event.person or "nobody"
            self.per_person[person] = self.per_person.get(person, 0) + 1
            if event.state not in self.states:
                self.states.append(event.state)


def simulation_summary(
    report: MetricsReport, record: DecisionRecord, sim_seconds: float, wall_seconds: float
) -> dict[str, Any]:
    """The `simulate --json` object: everything but `wall_seconds` and `speed` is the same for a seed."""

    def ms(value: float | None) -> float | None:
        return None if value is None else round(value * 1000.0, 3)

    reaction = report.latency.reaction
    return {
        "reaction_latency_ms": {
            "median": ms(reaction.median),
            "p95": ms(reaction.p95),
            "max": ms(reaction.max),
        },
        "decisions": report.decisions,
        "decisions_per_person": dict(sorted(record.per_person.items())),
        "states_visited": record.states,
        "sim_seconds": sim_seconds,
        "wall_seconds": wall_seconds,
        "speed": sim_seconds / wall_seconds if wall_seconds > 0 else None,
        "metrics": report.to_dict(),
    }
