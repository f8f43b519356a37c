"""The whole system on one clock: pose source → perception → behaviour → actions → robot driver.

The loop runs at the control rate. Frames are read at the source's frame rate; a decision taken
at tick t starts its motion at the next tick, as on a real robot where the command for t is
already out. The clock decides what a tick costs: `SimulatedClock` runs as fast as the machine
allows and gives the same result twice; `RealTimeClock` paces the loop against the wall clock
(with a speed factor and pause, for the demo's view). On the wall clock the loop never waits on a
source: a blocking one (a camera, a pipe, a ROS 2 topic) is read on its own thread and its newest
frame taken at the first tick after it arrived; a source silent for the watchdog timeout takes the
robot to rest. Everything the loop does is published as events (`masquerade.events`) for the
viewer, the event log and the metrics.
"""

from __future__ import annotations

import gc
import math
import random
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import Protocol

import numpy as np

from masquerade.actions.commands import JointCommand
from masquerade.actions.library import ActionLibrary
from masquerade.actions.stage import Actions, Outcome
from masquerade.behavior.database import BehaviorDatabase
from masquerade.behavior.engine import BehaviorEngine, Decision, EngineConfig
from masquerade.behavior.turn_taking import TurnTaking, TurnTakingConfig
from masquerade.drivers.base import RobotDriver
from masquerade.drivers.safety import JITTER
from masquerade.errors import SourceError
from masquerade.events import (
    DecisionEvent,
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
from masquerade.perception.sources.newest import OffLoopSource
from masquerade.vocabulary import Guest, Vocabulary

# wall seconds a tick keeps free of the search for a way (`Actions.search`) before the next tick: a
# search step (one collision query of a detailed mesh model) takes up to about a millisecond
SEARCH_MARGIN = 0.003

# runtime seconds past the planned end of the way to rest that the loop goes on sending the rest
# pose, for a real robot's guard to forward it as it is (`Runtime._sent_as_is`); then it gives up
SETTLE = 2.0


class Clock(Protocol):
    """Paces the loop: `wait_until(t)` returns when runtime time t may be processed, with how late
    (wall seconds, 0.0 when on time); `skip(t)` drops the backlog so that t is now; `time_left(t)`
    is how long until then (wall seconds: the loop's spare time)."""

    def wait_until(self, t: float) -> float: ...

    def skip(self, t: float) -> None: ...

    def time_left(self, t: float) -> float: ...


class SimulatedClock:
    """No waiting: simulated time runs as fast as the machine allows, and a tick has all the time a
    search for a way needs (it ends in the tick it begins: see `Actions.due`)."""

    def wait_until(self, t: float) -> float:
        return 0.0

    def skip(self, t: float) -> None:
        return None

    def time_left(self, t: float) -> float:
        return math.inf


class RealTimeClock:
    """Runtime time follows the wall clock × `speed`; `paused` holds it.

    The wall clock is read here, at the pacing layer (`wall` and `sleep` are injected for tests).
    A late tick is reported; with a real robot the runtime then `skip`s the backlog instead of
    sending what it missed at once.
    """

    def __init__(
        self,
        speed: float = 1.0,
        wall: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        self.speed = speed
        self.paused = False
        self._wall, self._sleep = wall, sleep
        self._origin: tuple[float, float] | None = None  # (wall, runtime time), set by the first tick

    def set_speed(self, speed: float, now_t: float) -> None:
        """Change speed without a jump: re-anchor at the current runtime time."""
        self._origin = (self._wall(), now_t)
        self.speed = max(speed, 1e-3)

    def wait_until(self, t: float) -> float:
        if self._origin is None:
            self._origin = (self._wall(), t)
        while self.paused:
            self._sleep(0.05)
            self._origin = (self._wall(), t)
        wall, origin_t = self._origin
        delay = (t - origin_t) / self.speed - (self._wall() - wall)
        if delay > 0:
            self._sleep(delay)
        return max(0.0, -delay)

    def skip(self, t: float) -> None:
        self._origin = (self._wall(), t)

    def time_left(self, t: float) -> float:
        if self._origin is None or self.paused:
            return 0.0
        wall, origin_t = self._origin
        return (t - origin_t) / self.speed - (self._wall() - wall)


@dataclass(frozen=True, slots=True)
class RuntimeConfig:
    """How the loop runs.

    control_rate      joint commands per second.
    plan_lead         seconds from choosing a motion to its start when its way clear of the body is
                      not found at once (`Actions.play`): the search gets the loop's spare time
                      meanwhile, about 5 ms a tick at 100 Hz, so 0.3 s covers 150 ms of search; a
                      longer one goes on after, the motion playing going on (`Actions.due`).
    watchdog_timeout  seconds without a frame before the robot goes to its safe idle pose: 15
                      frames of a 30 fps camera, past a pose model's slowest frame (~0.1 s), and
                      as far as a visitor walks (~0.7 m) while the robot does not see.
    seed              seeds the behaviour engine's RNG (stochastic rows).
    """

    control_rate: float = 100.0
    plan_lead: float = 0.3
    watchdog_timeout: float = 0.5
    seed: int = 0
    engine: EngineConfig = field(default_factory=EngineConfig)
    turn_taking: TurnTakingConfig = field(default_factory=TurnTakingConfig)
    perception: PerceptionConfig = field(default_factory=PerceptionConfig)


class Runtime:
    """Owns one session: its source, perception, engine, actions and driver, and the event bus."""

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
        self.clock = clock or SimulatedClock()
        # on the wall clock a blocking read must not hold the loop; a simulated run stays exact
        wall = isinstance(self.clock, RealTimeClock)
        self.source = OffLoopSource(source, source_name) if wall and source.blocking else source
        self.source_name = source_name
        self.vocabulary = vocabulary
        self.library = library
        self.driver = driver
        self.bus = bus or EventBus()
        # gaze is measured from the robot's camera, whose place the robot config gives
        camera = {"camera_position": library.robot.config.camera.position}
        self.perception = Perception(vocabulary, self.config.perception.model_copy(update=camera))
        self.actions = Actions(library, self.config.control_rate, self.config.plan_lead)
        self.database = database
        self.engine = self._engine(database)
        self._personas = dict(personas or {database.persona.name: database})
        self._requested_persona: str | None = None
        self._observations: dict[str, str] = {}
        self._person_of_interest: str | None = None
        self._last_frame_t = 0.0
        self._lost = False
        self._stopping = False
        self._failure: SourceError | None = None
        self._notices: deque[str] = deque()
        self.t = 0.0
        self.most_late = 0.0  # wall seconds: the longest the loop was held past a tick, at worst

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

    @property
    def real_robot(self) -> bool:
        """Whether the driver's robot executes commands as they arrive (judged on the wall clock)."""
        return self.driver.guard.clock is not None

    @property
    def clock_adjustable(self) -> bool:
        """Pause and speed exist only for a simulated robot: a real robot's clock is the wall clock,
        and nothing from the view may make it move faster."""
        return isinstance(self.clock, RealTimeClock) and not self.real_robot

    def set_paused(self, paused: bool) -> None:
        if not self.clock_adjustable:
            self.notify("pause refused: the robot is real, its clock is the wall clock")
        elif isinstance(self.clock, RealTimeClock):
            self.clock.paused = bool(paused)

    def set_speed(self, speed: float) -> None:
        if not self.clock_adjustable:
            self.notify(f"speed {speed!r} refused: the robot is real, its clock is the wall clock")
        elif not (isinstance(speed, int | float) and math.isfinite(speed) and speed > 0):
            self.notify(f"speed {speed!r} refused: not a positive number")
        elif isinstance(self.clock, RealTimeClock):
            self.clock.set_speed(speed, self.t)

    def notify(self, message: str) -> None:
        """A warning from another thread (the view): published by the loop at its next tick."""
        self._notices.append(message)

    def set_persona(self, name: str) -> None:
        if name in self._personas:
            self._requested_persona = name

    def stop(self) -> None:
        """Ask the loop to end: the robot goes to rest, then `run` returns."""
        self._stopping = True

    def run(self, seconds: float | None = None) -> float:
        """Run until `seconds` of runtime time, `stop()`, or the source's end; returns the end time.

        When the source ends, the watchdog takes the robot to rest as it would for an unplugged
        camera; in every case the loop returns once the robot is at rest, within its limits. A
        source that raises is a `SourceError`, raised once the robot is at rest.

        While the loop runs, what was alive at its start (the action library and the robot model,
        over a hundred thousand objects) is frozen out of the garbage collector's scans: a full
        collection over three robots' libraries takes 77 ms, long enough to hold the loop (the
        likely cause of a 0.42 s gap the test suite once saw on a busy machine).
        """
        gc.freeze()
        try:
            return self._loop(seconds)
        finally:
            gc.unfreeze()

    def _loop(self, seconds: float | None) -> float:
        rate = self.config.control_rate
        # a source read off the loop is asked every tick: its frame is taken as soon as it is there
        frame_period = 1.0 / (rate if isinstance(self.source, OffLoopSource) else self.source.frame_rate)
        end = math.inf if seconds is None else seconds
        source_end = math.inf if self.source.duration is None else self.source.duration
        self._publish_start(0.0)
        self._start_from_robot(0.0)
        next_frame_t = 0.0
        tick = 0
        resting_until: float | None = None
        while True:
            t = tick / rate
            self.t = t
            late = self.clock.wait_until(t)
            self.most_late = max(self.most_late, late)
            if late > JITTER and self.real_robot:  # a simulated robot may catch up; a real one must not
                self.clock.skip(t)
                replanned = self._after_gap(t, late)
                if resting_until is not None and resting_until < math.inf and replanned is not None:
                    resting_until = t + replanned + 1.0 / rate
            while self._notices:
                self.bus.publish(WarningEvent(t, self._notices.popleft()))
            outcome = self.actions.due(t)
            if outcome.rest is not None and resting_until is not None:  # the stop's way to rest begins
                resting_until = t + outcome.rest + 1.0 / rate
            self._perform(t, outcome)
            command = self.actions.player.step(t)
            self.driver.send(command)
            self.bus.publish(JointsEvent(t, command.names, command.positions))
            if resting_until is None:
                if self._stopping or t >= end:
                    duration = self.actions.rest(t)  # None: its way begins when found (`Actions.due`)
                    resting_until = math.inf if duration is None else t + duration + 1.0 / rate
                    self._perform(t, Outcome(face=self.actions.show(t, self._idle_face())))
                elif (
                    t > source_end
                    and self._lost
                    and not (self.actions.player.in_transition or self.actions.waiting)
                ):
                    resting_until = t  # the watchdog's way to rest is over
                else:
                    if t >= next_frame_t - 1e-9:
                        next_frame_t += frame_period
                        frame = self._read(t)
                        if frame is not None:
                            self._on_frame(t, frame)
                    self._watchdog(t)
            if resting_until is not None and t >= resting_until:
                if self._sent_as_is(command):
                    return self._ended(t)
                if t >= resting_until + SETTLE:
                    self.bus.publish(
                        WarningEvent(t, f"the robot is not at rest {SETTLE:.0f} s after its way there")
                    )
                    return self._ended(t)
            self.actions.search(partial(self._spare, (tick + 1) / rate))
            tick += 1

    def _sent_as_is(self, command: JointCommand) -> bool:
        """Whether the robot was sent this command itself, past the way to rest (at the tick the way
        ends, rounding can leave the player on it, where ruckig's velocities are 1e-13, not 0). On a
        loaded machine commands reach a real robot closer together than their stamps, and the
        driver's guard forwards the limited move toward them, a little behind: the loop then goes on
        sending the rest pose until it is there."""
        if self.actions.player.in_transition:
            return False
        state = self.driver.state()
        return state.positions == command.positions and state.velocities == command.velocities

    def _spare(self, next_t: float) -> bool:
        """Whether the tick has time left for another search step before `next_t`."""
        return self.clock.time_left(next_t) > SEARCH_MARGIN

    def _read(self, t: float) -> Frame | None:
        """The source's frame; a source that raises stops the session (the robot goes to rest)."""
        try:
            return self.source.read(t)
        except Exception as error:  # any source's failure (a camera's timeout, a closed file, ...)
            self._failure = SourceError(f"pose source {self.source_name} failed: {error}")
            self.bus.publish(WarningEvent(t, f"{self._failure}; robot to its rest pose"))
            self._stopping = True
            return None

    def _ended(self, t: float) -> float:
        if self._failure is not None:
            raise self._failure
        return t

    def _start_from_robot(self, t: float) -> None:
        """A real robot may not stand at its rest pose (its driver measured it elsewhere): the first
        commands are then a planned, limit-respecting move from where it stands, never a jump."""
        robot = self.library.robot
        state = self.driver.state()
        positions = np.array([state.position(name) for name in robot.joint_names])
        offset = positions - robot.rest_pose
        if np.allclose(offset, 0.0, rtol=0.0, atol=1e-9):
            return
        zeros = np.zeros_like(offset)
        duration = self.actions.replan(t, (positions, zeros, zeros))
        farthest = int(np.argmax(np.abs(offset)))
        self.bus.publish(
            WarningEvent(
                t,
                f"the robot starts away from its rest pose ({robot.joint_names[farthest]} "
                f"{offset[farthest]:+.2f} rad): moving there in {duration:.2f} s",
            )
        )

    def _after_gap(self, t: float, skipped: float) -> float | None:
        """The loop was held `skipped` s (a frozen process, a loaded machine): the
        commands of that time are not sent. A robot that stood still meanwhile gets its motion
        re-planned from where it is (and a warning); a gap past the watchdog timeout trips the
        watchdog. Returns the re-planned duration, if any."""
        duration = None
        if self.driver.guard.holding():
            state = self.driver.state()
            start = (np.array(state.positions), np.array(state.velocities), np.array(state.accelerations))
            duration = self.actions.replan(t, start)
        if duration is not None:
            message = f"the loop was held {skipped:.2f} s: not caught up, motion re-planned from the robot"
            self.bus.publish(WarningEvent(t, message))
        if not self._lost and skipped > self.config.watchdog_timeout:
            self._trip(t, f"the loop was held {skipped:.2f} s (a frozen or overloaded process)")
        return duration

    def _publish_start(self, t: float) -> None:
        self.bus.publish(
            SessionStart(
                t=t,
                persona=self.database.persona.name,
                robot_urdf=str(self.library.robot.display_urdf_path),
                source=self.source_name,
                database=self.database.model_dump(mode="json"),
                robot_front=self.library.robot.config.front,
                robot_base_height=self.library.robot.config.base_height,
            )
        )

    def _on_frame(self, t: float, frame: Frame) -> None:
        self._last_frame_t = t
        if self._lost:
            self._lost = False
            self.bus.publish(WatchdogEvent(t, "resumed", "frames are back: resuming the current state"))
            self._perform(t, self.actions.play(t, self.engine.state.motion, self.engine.heading))
            self._perform(t, Outcome(face=self.actions.show(t, self.engine.state.face)))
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
        self._perform(t, self.actions.apply(t, decision))

    def _perform(self, t: float, outcome: Outcome) -> None:
        """Publish what the actions stage did; the face goes to the driver."""
        if outcome.problem is not None:
            self.bus.publish(WarningEvent(t, outcome.problem))
        if outcome.motion is not None:
            start = outcome.motion
            self.bus.publish(
                TransitionStart(start.t, start.previous, start.motion, start.duration, start.yaw)
            )
        if outcome.face is not None:
            self.driver.show_face(outcome.face)
            self.bus.publish(FaceEvent(t, outcome.face.face, outcome.face.emoji))

    def _idle_face(self) -> str:
        names = self.vocabulary.face_names
        return "neutral" if "neutral" in names else names[0]

    def _watchdog(self, t: float) -> None:
        if self._lost or t - self._last_frame_t <= self.config.watchdog_timeout:
            return
        self._trip(t, f"no frame for {self.config.watchdog_timeout:g} s")

    def _trip(self, t: float, reason: str) -> None:
        self._lost = True
        duration = self.actions.rest(t)
        way = "once its way is found" if duration is None else f"in {duration:.2f} s"
        self.bus.publish(WatchdogEvent(t, "lost", f"{reason}: robot to its rest pose {way}"))
        self._perform(t, Outcome(face=self.actions.show(t, self._idle_face())))

    def _switch_persona(self, t: float, name: str) -> None:
        self._requested_persona = None
        if name == self.database.persona.name:
            return
        self.database = self._personas[name]
        self.engine = self._engine(self.database)
        self.bus.publish(WarningEvent(t, f"persona changed to {name}"))
        self._publish_start(t)
