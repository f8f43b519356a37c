"""The runtime on an injected wall clock: a blocked source is neither caught up nor unwatched, and a
failing source ends with the robot at rest. Time is driven by the test, so this is exact and quick."""

from __future__ import annotations

import numpy as np
import pytest

from masquerade.actions.commands import JointCommand
from masquerade.actions.library import load_library
from masquerade.drivers.monitor import Arrival, speed_ratio
from masquerade.drivers.sim import SimDriver
from masquerade.errors import SourceError
from masquerade.events import Event, WarningEvent, WatchdogEvent
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import PoseSource, open_source
from masquerade.runtime import RealTimeClock, Runtime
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

    def __init__(self, runtime: Runtime, wall: Wall) -> None:
        robot = runtime.library.robot
        super().__init__(robot.joints, lambda v: runtime.bus.publish(WarningEvent(v.t, str(v))))
        self.start(robot.rest_pose.tolist(), wall)
        self.wall = wall
        self.arrivals: list[Arrival] = []

    def _forward(self, command: JointCommand) -> None:
        self.arrivals.append(Arrival(self.wall.now, command))


class Misbehaving:
    """A pose source that, once at `at` seconds, blocks for `block` s of the wall clock or raises."""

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


def test_a_failing_source_brings_the_robot_to_rest_then_reports_one_error(library) -> None:
    runtime, robot, events = session(library, block=0.0)
    with pytest.raises(SourceError, match="pose source greeting failed: Frame didn't arrive within 5000"):
        runtime.run(seconds=8.0)
    last = robot.arrivals[-1].command
    assert last.positions == tuple(library.robot.rest_pose.tolist())
    assert not any(last.velocities) and robot.guard.limited == robot.guard.rejected == 0
    assert any(isinstance(e, WarningEvent) and "robot to its rest pose" in e.message for e in events)
    assert speed_ratio(robot.arrivals, robot.joints) <= 1.1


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
