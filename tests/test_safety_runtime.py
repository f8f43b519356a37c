"""The runtime on the wall clock: a held loop is neither caught up nor unwatched, a failing source
ends with the robot at rest, and a blocking source never holds the loop.

The first tests drive an injected wall clock, so they are exact and quick. The stalling source's
run on the real wall clock, with its reader on a real thread: a read that stalls (for a while, or
for good) leaves the commands at the tick rate and takes the robot to rest within the watchdog
timeout, and the loop ends at rest even while the read never returns."""

from __future__ import annotations

import gc
import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import replace

import numpy as np
import pytest

from masquerade.actions import stage
from masquerade.actions.commands import JointCommand
from masquerade.actions.library import load_library
from masquerade.drivers.monitor import Arrival, speed_ratio
from masquerade.drivers.safety import JITTER
from masquerade.drivers.sim import SimDriver
from masquerade.errors import SourceError
from masquerade.events import DecisionEvent, Event, FrameEvent, TransitionStart, WarningEvent, WatchdogEvent
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import PoseSource, open_source
from masquerade.runtime import SETTLE, RealTimeClock, Runtime
from masquerade.session import open_runtime
from masquerade.vocabulary import default_vocabulary


class Wall:
    """The wall clock of these tests: `sleep` advances it exactly."""

    def __init__(self) -> None:
        self.now = 1000.0

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.now += seconds


class RobotOnTheWall(SimDriver):
    """A simulated robot judged as a real one (on the wall clock), keeping what reaches it and when."""

    def __init__(self, runtime: Runtime, wall: Callable[[], float]) -> None:
        robot = runtime.library.robot
        super().__init__(robot.joints, lambda v: runtime.bus.publish(WarningEvent(v.t, str(v))))
        self.start(robot.rest_pose.tolist(), wall)
        self.wall = wall
        self.arrivals: list[Arrival] = []

    def _forward(self, command: JointCommand) -> None:
        self.arrivals.append(Arrival(self.wall(), command))


class Misbehaving:
    """A pose source that, once at `at` seconds, blocks for `block` s of the wall clock or raises."""

    blocking = False  # read on the loop, so that the injected wall clock sees the block

    def __init__(self, inner: PoseSource, wall: Wall, at: float, block: float = 0.0) -> None:
        self.inner, self.wall, self.at, self.block = inner, wall, at, block
        self.frame_rate, self.duration = inner.frame_rate, inner.duration
        self.done = False

    def read(self, t: float) -> Frame | None:
        if t >= self.at and not self.done:
            self.done = True
            if not self.block:
                raise RuntimeError("Frame didn't arrive within 5000")
            self.wall.now += self.block
        return self.inner.read(t)

    def close(self) -> None:
        self.inner.close()


@pytest.fixture(scope="module")
def library():
    return load_library("default", motion_names=default_vocabulary().motion_names)


def session(library, block: float) -> tuple[Runtime, RobotOnTheWall, list[Event]]:
    wall = Wall()
    inner = open_source("sim:greeting", rng=np.random.default_rng(0))
    source = Misbehaving(inner, wall, at=2.5, block=block)
    clock = RealTimeClock(wall=wall, sleep=wall.sleep)
    runtime = open_runtime("minion", source, seed=0, clock=clock, library=library, source_name="greeting")
    robot = RobotOnTheWall(runtime, wall)
    runtime.driver = robot
    events: list[Event] = []
    runtime.bus.subscribe(type("Collect", (), {"on_event": staticmethod(events.append)})())
    return runtime, robot, events


def test_a_blocked_source_trips_the_watchdog_and_nothing_is_caught_up(library) -> None:
    runtime, robot, events = session(library, block=3.0)
    runtime.run(seconds=8.0)
    lost = [e for e in events if isinstance(e, WatchdogEvent) and e.status == "lost"]
    assert lost and "the loop was held 2.99 s" in lost[0].message  # 3 s less the tick it was due in
    assert any(isinstance(e, WarningEvent) and "not caught up" in e.message for e in events)
    assert robot.guard.limited == robot.guard.rejected == 0  # re-planned: nothing needed limiting
    gaps = np.diff([arrival.at for arrival in robot.arrivals])
    assert gaps.max() == pytest.approx(3.0, abs=0.02)  # the robot heard nothing while the source blocked
    assert gaps.min() > 0.009  # and no burst after it
    assert speed_ratio(robot.arrivals, robot.joints) <= 1.1


def slow_collisions(monkeypatch: pytest.MonkeyPatch, robot, wall: Wall, cost: float) -> None:
    """Each collision query costs `cost` s of the wall clock, as a detailed mesh model's does."""
    query = robot.collisions

    def slow(q):
        wall.now += cost
        return query(q)

    monkeypatch.setattr(robot, "collisions", slow)


@pytest.mark.parametrize("lead", [0.0, 0.3])
def test_a_long_search_for_a_way_does_not_hold_the_loop(library, monkeypatch, lead) -> None:
    """With collision queries of 4 ms each, a motion's way searched whole when chosen holds the loop
    past the jitter; given `plan_lead` (and no steps at once), the search runs in the ticks' spare
    time: commands keep the tick rate to the end (the rest's way is searched so too), each motion
    starts the lead later, and the run ends with the robot at rest."""
    monkeypatch.setattr(stage, "AT_ONCE", 0)
    runtime, robot, events = session(library, block=0.0)
    runtime.source.at = math.inf  # no failure: only the searches are slow
    runtime.actions.plan_lead = lead
    slow_collisions(monkeypatch, library.robot, runtime.clock._wall, 0.004)
    runtime.run(seconds=6.0)
    starts = [e for e in events if isinstance(e, TransitionStart)]
    gaps = np.diff([arrival.at for arrival in robot.arrivals])
    assert len(starts) >= 2
    if lead:
        assert gaps.max() < 0.01 + JITTER and robot.guard.limited == 0 and runtime.most_late < JITTER
        assert at_rest(library, robot.arrivals[-1].command)
        decided = [e.t for e in events if isinstance(e, DecisionEvent)]
        assert all(any(abs(s.t - (d + lead)) < 0.011 for d in decided) for s in starts)
    else:
        assert gaps.max() > 0.01 + JITTER and runtime.most_late > JITTER


def test_a_search_longer_than_its_lead_does_not_hold_the_loop_either(library, monkeypatch) -> None:
    """With a lead of 50 ms, the same searches run past their motions' due ticks: commands still
    keep the tick rate, no motion starts before its lead, and those found late start once their
    way is found (searched again where the robot had moved on), within the limits."""
    monkeypatch.setattr(stage, "AT_ONCE", 0)
    runtime, robot, events = session(library, block=0.0)
    runtime.source.at = math.inf
    runtime.actions.plan_lead = 0.05
    slow_collisions(monkeypatch, library.robot, runtime.clock._wall, 0.004)
    runtime.run(seconds=6.0)
    starts = [e for e in events if isinstance(e, TransitionStart)]
    decided = [e.t for e in events if isinstance(e, DecisionEvent)]
    gaps = np.diff([arrival.at for arrival in robot.arrivals])
    assert gaps.max() < 0.01 + JITTER and robot.guard.limited == robot.guard.rejected == 0
    assert at_rest(library, robot.arrivals[-1].command)
    after = [s.t - max(d for d in decided if d < s.t) for s in starts]
    assert len(starts) >= 4 and min(after) >= 0.05 - 1e-6
    assert sum(delay > 0.05 + 0.011 for delay in after) >= 2  # found late, searched again
    assert not any(isinstance(e, WarningEvent) for e in events)


def test_a_failing_source_brings_the_robot_to_rest_then_reports_one_error(library) -> None:
    runtime, robot, events = session(library, block=0.0)
    with pytest.raises(SourceError, match="pose source greeting failed: Frame didn't arrive within 5000"):
        runtime.run(seconds=8.0)
    last = robot.arrivals[-1].command
    assert last.positions == tuple(library.robot.rest_pose.tolist())
    assert not any(last.velocities) and robot.guard.limited == robot.guard.rejected == 0
    assert any(isinstance(e, WarningEvent) and "robot to its rest pose" in e.message for e in events)
    assert speed_ratio(robot.arrivals, robot.joints) <= 1.1


def test_the_loop_runs_with_the_library_out_of_the_collectors_scans(library) -> None:
    """A full collection over the objects alive at the start (the library, the model) can hold the
    loop; frozen, they are not scanned while it runs, and are again once it returns."""
    runtime, robot, _ = session(library, block=0.0)
    frozen: list[int] = []
    forward = robot._forward
    robot._forward = lambda command: (frozen.append(gc.get_freeze_count()), forward(command))  # type: ignore[method-assign]
    before = gc.get_freeze_count()
    with pytest.raises(SourceError):
        runtime.run(4.0)
    assert min(frozen) > before + 10_000 and gc.get_freeze_count() == before


def test_no_control_changes_the_clock_of_a_real_robot(library) -> None:
    runtime = open_runtime(
        "minion", "sim:greeting", "stream:ws://127.0.0.1:0", clock=RealTimeClock(), library=library
    )
    try:
        assert not runtime.clock_adjustable
        runtime.set_speed(10.0)
        runtime.set_paused(True)
        assert isinstance(runtime.clock, RealTimeClock)
        assert (runtime.clock.speed, runtime.clock.paused) == (1.0, False)
        assert len(runtime._notices) == 2 and "refused" in runtime._notices[0]
    finally:
        runtime.driver.close()
    simulated = open_runtime("minion", "sim:greeting", clock=RealTimeClock(), library=library)
    assert simulated.clock_adjustable
    simulated.set_speed(1000.0)  # a simulated robot may run fast; a bad number is still refused
    simulated.set_speed(float("nan"))
    assert isinstance(simulated.clock, RealTimeClock) and simulated.clock.speed == 1000.0
    assert "not a positive number" in simulated._notices[0]


class Stalling:
    """A blocking pose source: a scenario's frames until `at` s, then one read that waits on the wall
    clock for `stall` s (None: until `release` is set), or raises."""

    blocking = True

    def __init__(self, inner: PoseSource, at: float, stall: float | None = None, fail: bool = False) -> None:
        self.inner, self.at, self.stall, self.fail = inner, at, stall, fail
        self.frame_rate, self.duration = inner.frame_rate, None
        self.release = threading.Event()
        self.stalled = False

    def read(self, t: float) -> Frame | None:
        if t >= self.at and not self.stalled:
            self.stalled = True
            if self.fail:
                raise RuntimeError("Frame didn't arrive within 5000")
            self.release.wait(self.stall)
        return self.inner.read(t)

    def close(self) -> None:
        self.inner.close()


def on_the_wall(library, source: Stalling) -> tuple[Runtime, RobotOnTheWall, list[Event]]:
    runtime = open_runtime(
        "minion", source, seed=0, clock=RealTimeClock(), library=library, source_name="stall"
    )
    robot = RobotOnTheWall(runtime, time.monotonic)
    runtime.driver = robot
    events: list[Event] = []
    runtime.bus.subscribe(type("Collect", (), {"on_event": staticmethod(events.append)})())
    return runtime, robot, events


def at_rest(library, command: JointCommand) -> bool:
    rest = tuple(library.robot.rest_pose.tolist())
    return command.positions == rest and not any(command.velocities)


def rest_seconds(event: WatchdogEvent) -> float:
    """How long the watchdog said the way to rest takes ("... robot to its rest pose in 1.23 s")."""
    return float(event.message.rsplit(" in ", 1)[1].removesuffix(" s"))


class Loaded(RobotOnTheWall):
    """A robot whose commands reach it after up to `delay` s of other work in the tick (a loaded
    machine): each tick's wait is on time, and the time before its command leaves is drawn at random."""

    def __init__(self, runtime: Runtime, wall: Wall, delay: float) -> None:
        super().__init__(runtime, wall)
        self.delays = np.random.default_rng(1)
        self.delay = delay

    def send(self, command: JointCommand) -> None:
        self.wall.now += self.delays.uniform(0.0, self.delay)
        super().send(command)


@pytest.mark.parametrize("seconds", [6.0, None])
def test_on_a_loaded_machine_the_run_ends_only_once_the_rest_pose_itself_is_sent(
    library, seconds: float | None
) -> None:
    """Commands that leave at uneven times reach the robot closer together than their stamps; the
    guard then forwards the limited move toward them, a little behind. The run, stopped or at its
    source's end, goes on sending the rest pose until the guard forwards it as it is: the robot ends
    at rest, not just short of it."""
    runtime, _, _ = session(library, block=0.0)
    runtime.source.at = math.inf
    robot = Loaded(runtime, runtime.clock._wall, delay=2 * JITTER)
    runtime.driver = robot
    end = runtime.run(seconds=seconds)
    assert end > (seconds or runtime.source.duration)
    assert robot.guard.limited > 0  # the uneven times did make the guard limit commands
    assert at_rest(library, robot.arrivals[-1].command)
    assert robot.guard.rejected == 0 and speed_ratio(robot.arrivals, robot.joints) <= 1.1


def test_a_robot_never_sent_the_rest_pose_as_it_is_still_ends_the_run_in_bounded_time(library) -> None:
    runtime, robot, events = session(library, block=0.0)
    runtime.source.at = math.inf

    def a_hair_short(command: JointCommand) -> JointCommand:
        """A guard that never forwards a command as it is."""
        return replace(command, positions=(command.positions[0] - 1e-9, *command.positions[1:]))

    robot.guard.check = a_hair_short  # type: ignore[method-assign]
    end = runtime.run(seconds=3.0)
    warnings = [e for e in events if isinstance(e, WarningEvent) and "not at rest" in e.message]
    assert [e.t for e in warnings] == [end] and 3.0 + SETTLE < end < 3.0 + SETTLE + 2.0


@pytest.mark.slow
def test_a_stalled_read_leaves_the_ticks_alone_and_the_robot_rests_until_frames_are_back(library) -> None:
    inner = open_source("sim:greeting", rng=np.random.default_rng(0))
    runtime, robot, events = on_the_wall(library, Stalling(inner, at=3.0, stall=2.5))
    runtime.run(seconds=7.0)
    runtime.source.close()
    gaps = np.diff([arrival.at for arrival in robot.arrivals])
    assert gaps.max() < 0.1  # a command every tick (10 ms), the stall or not: never `HOLD` of silence
    assert len(robot.arrivals) > 0.9 * 7.0 * runtime.config.control_rate
    watchdog = [e for e in events if isinstance(e, WatchdogEvent)]
    assert [e.status for e in watchdog] == ["lost", "resumed"]
    lost, resumed = watchdog
    last_frame = max(e.t for e in events if isinstance(e, FrameEvent) and e.t < lost.t)
    assert last_frame < 3.1 and lost.t - last_frame == pytest.approx(0.5, abs=0.02)  # the staleness bound
    assert "no frame for 0.5 s" in lost.message
    arrived = lost.t + 0.01 + rest_seconds(lost) + 0.01  # from the next tick, give or take the rounding
    rested = [a.command for a in robot.arrivals if arrived < a.command.t < resumed.t]
    moving = [c.t for c in rested if not at_rest(library, c)]
    assert rested and not moving, f"lost at {lost.t}, moving at {moving[:5]}"
    # the read returned 2.5 s of the wall clock after it began (runtime time lags it on a busy machine)
    assert 4.5 < resumed.t < 5.6
    assert any(isinstance(e, TransitionStart) and e.t > resumed.t for e in events)  # the motion resumes
    assert robot.guard.limited == robot.guard.rejected == 0  # nothing needed limiting
    assert speed_ratio(robot.arrivals, robot.joints) <= 1.1


@pytest.mark.slow
def test_a_read_that_never_returns_still_ends_at_rest_in_bounded_time(library, caplog) -> None:
    inner = open_source("sim:greeting", rng=np.random.default_rng(0))
    source = Stalling(inner, at=2.0)
    runtime, robot, events = on_the_wall(library, source)
    stop = threading.Timer(3.5, runtime.stop)  # a signal, 1.5 s into the stall
    stop.start()
    try:
        started = time.monotonic()
        runtime.run()
        ran = time.monotonic() - started
        with caplog.at_level(logging.WARNING, logger="masquerade"):
            closing = time.monotonic()
            runtime.source.close()
            closed = time.monotonic() - closing
    finally:
        source.release.set()
    assert at_rest(library, robot.arrivals[-1].command)
    assert 3.5 < ran < 3.5 + 2.0  # stopped, the way to rest, and the loop returned
    assert 0.9 < closed < 1.5  # `CLOSE_TIMEOUT`, not forever
    assert "a read is still blocked; the source is left to the process's exit" in caplog.text
    assert [e.status for e in events if isinstance(e, WatchdogEvent)] == ["lost"]
    assert np.diff([arrival.at for arrival in robot.arrivals]).max() < 0.1
    assert speed_ratio(robot.arrivals, robot.joints) <= 1.1


@pytest.mark.slow
def test_a_read_that_raises_on_its_thread_brings_the_robot_to_rest_then_one_error(library) -> None:
    inner = open_source("sim:greeting", rng=np.random.default_rng(0))
    runtime, robot, events = on_the_wall(library, Stalling(inner, at=2.0, fail=True))
    with pytest.raises(SourceError, match="pose source stall failed: Frame didn't arrive within 5000"):
        runtime.run(seconds=6.0)
    runtime.source.close()
    assert at_rest(library, robot.arrivals[-1].command)
    failed = [e for e in events if isinstance(e, WarningEvent) and "failed" in e.message]
    assert len(failed) == 1 and failed[0].t < 2.1
    assert speed_ratio(robot.arrivals, robot.joints) <= 1.1


def test_a_simulated_run_reads_even_a_blocking_source_on_the_loop(library) -> None:
    inner = open_source("sim:greeting", rng=np.random.default_rng(0))
    source = Stalling(inner, at=2.0, stall=0.0)
    threads = threading.active_count()
    runtime = open_runtime("minion", source, seed=0, library=library, source_name="stall")
    assert runtime.source is source  # no reader thread: time is the loop's argument, exactly
    runtime.run(seconds=3.0)
    assert threading.active_count() == threads
