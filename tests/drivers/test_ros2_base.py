"""The ros2 driver and a robot that turns its mobile base: the turn as geometry_msgs/Twist on cmd_vel,
the other joints as JointTrajectory, read back over real DDS in this process."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest
from driver_clock import ManualClock
from ros2_reader import Ros2Reader
from tests.conftest import CliRunner

from masquerade.actions.commands import JointCommand, JointSpec
from masquerade.actions.robot import load_robot
from masquerade.actions.robot_config import Ros2Topics
from masquerade.drivers import open_driver
from masquerade.drivers.ros2 import Ros2Driver
from masquerade.drivers.safety import HOLD
from masquerade.ros2.msgs import JointTrajectory, Time, Twist, TwistStamped

BASE = JointSpec("base_yaw", -math.pi, math.pi, max_velocity=1.0, max_acceleration=2.0, max_jerk=10.0)


class Collect:
    def __init__(self) -> None:
        self.seen: list[object] = []

    def on_event(self, event: object) -> None:
        self.seen.append(event)


def test_the_base_turns_by_twist_and_stops_on_a_refusal_a_silence_and_close(
    joints: tuple[JointSpec, ...], domain: int, clock: ManualClock
) -> None:
    robot = (BASE, *joints[1:])
    names = tuple(spec.name for spec in robot)
    namespace = f"/base_test_{os.getpid()}"
    driver = Ros2Driver(robot, namespace, base_yaw="base_yaw", domain_id=domain)
    driver.start(None, clock)
    assert driver.cmd_vel_topic == f"{namespace}/cmd_vel"
    reader = Ros2Reader(domain, {driver.trajectory_topic: JointTrajectory, driver.cmd_vel_topic: Twist})
    reader.wait_matched(driver.trajectory_topic, driver.cmd_vel_topic)
    for k in range(5):  # the base speeding up at 1 rad/s², within its limits
        clock.now += 0.01
        t = 0.01 * k
        driver.send(JointCommand(0.5 + t, names, (0.5 * t * t, 0.0, -0.5), (t, 0.0, 0.0), (1.0, 0.0, 0.0)))
    twists = reader.wait_for(driver.cmd_vel_topic, 5)
    assert [t.angular.z for t in twists] == [0.01 * k for k in range(5)]
    assert all((t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y) == (0,) * 5 for t in twists)
    trajectories = reader.wait_for(driver.trajectory_topic, 5)
    assert {tuple(m.joint_names) for m in trajectories} == {names[1:]}  # a real robot has no base_yaw joint

    driver.send(
        JointCommand(0.55, names, (4.0, 0.0, -0.5), (0.1, 0.0, 0.0), (0.0,) * 3)
    )  # outside the limits
    assert driver.guard.rejected == 1
    assert reader.wait_for(driver.cmd_vel_topic, 6)[-1].angular.z == 0.0
    clock.now += 0.01
    driver.send(JointCommand(0.56, names, (0.5 * 0.06**2, 0.0, -0.5), (0.06, 0.0, 0.0), (1.0, 0.0, 0.0)))
    resumed = reader.wait_for(driver.cmd_vel_topic, 7)[-1].angular.z
    assert 0.0 < resumed <= BASE.max_acceleration * 0.02  # from a standstill, within its acceleration

    clock.now += 2 * HOLD  # the control loop stops sending: the driver's own watchdog stops the base
    assert reader.wait_for(driver.cmd_vel_topic, 8)[-1].angular.z == 0.0
    driver.close()
    final = reader.wait_for(driver.cmd_vel_topic, 9)
    assert final[-1].angular.z == 0.0 and len(reader.take()[driver.trajectory_topic]) == 6


def test_a_stamped_base_twist_for_a_diff_drive_controller(joints: tuple[JointSpec, ...], domain: int) -> None:
    robot = (BASE, *joints[1:])
    topics = Ros2Topics(cmd_vel_topic="/diff_drive_controller/cmd_vel", cmd_vel_stamped=True)
    with Ros2Driver(robot, topics=topics, base_yaw="base_yaw", domain_id=domain) as driver:
        reader = Ros2Reader(domain, {"/diff_drive_controller/cmd_vel": TwistStamped})
        reader.wait_matched(*reader.samples)
        driver.send(JointCommand(0.0, ("base_yaw",), (0.0,), (0.0,), (1.0,)))
        driver.send(JointCommand(0.01, ("base_yaw",), (0.00005,), (0.01,), (1.0,)))
        sent = reader.wait_for("/diff_drive_controller/cmd_vel", 2)
    assert [m.twist.angular.z for m in sent] == [0.0, 0.01]
    assert sent[-1].header.stamp == Time(sec=0, nanosec=0)  # the controller stamps it on arrival


def test_a_robot_facing_people_with_its_waist_sends_no_twist(domain: int) -> None:
    robot = load_robot("default")
    assert robot.heading_by == "waist"
    namespace = f"/waist_test_{os.getpid()}"
    cmd_vel = f"{namespace}/cmd_vel"
    trajectory = f"{namespace}/joint_trajectory_controller/joint_trajectory"
    reader = Ros2Reader(domain, {trajectory: JointTrajectory, cmd_vel: Twist})
    rest = robot.rest_pose.tolist()
    with open_driver(
        f"ros2:{namespace}", robot.joints, rest=rest, robot=robot.config, assume_rest=True
    ) as driver:
        assert isinstance(driver, Ros2Driver) and driver.cmd_vel_topic is None
        reader.wait_matched(trajectory)
        zeros = (0.0,) * len(rest)
        for k in range(3):
            driver.send(JointCommand(0.01 * k, robot.joint_names, tuple(rest), zeros, zeros))
        (message, *_) = reader.wait_for(trajectory, 3)
    assert tuple(message.joint_names) == robot.joint_names and "waist_yaw" in message.joint_names
    assert reader.take()[cmd_vel] == []


@pytest.mark.slow
def test_tiago_turns_its_base_by_twists_that_add_up_to_the_heading_the_runtime_chose(
    domain: int, tmp_path: Path, run_cli: CliRunner
) -> None:
    from tests.actions.test_any_robot import URDFS, robots_folder

    from masquerade.actions.library import load_library
    from masquerade.events import JointsEvent, TransitionStart
    from masquerade.runtime import Runtime
    from masquerade.session import open_runtime
    from masquerade.vocabulary import default_vocabulary

    config = tmp_path / "tiago.yaml"
    assert (
        run_cli(["actions", "init-robot", str(robots_folder() / URDFS["tiago"]), "-o", str(config)])[0] == 0
    )
    library = load_library(config, motion_names=default_vocabulary().motion_names)
    robot = library.robot
    assert robot.heading_by == "base"
    cmd_vel, trajectory = "/cmd_vel", "/joint_trajectory_controller/joint_trajectory"  # the defaults
    reader = Ros2Reader(domain, {trajectory: JointTrajectory, cmd_vel: Twist})
    runtime: Runtime = open_runtime(
        "minion", "sim:greeting", "ros2", robot=str(config), library=library, assume_rest=True
    )
    driver = runtime.driver
    assert isinstance(driver, Ros2Driver)
    driver.start(robot.rest_pose.tolist(), lambda: runtime.t)  # the guard on the simulated clock: no waiting
    events = Collect()
    runtime.bus.subscribe(events)
    reader.wait_matched(trajectory, cmd_vel)
    runtime.run()
    driver.close()
    commanded = np.array(
        [e.positions[robot.heading_index] for e in events.seen if isinstance(e, JointsEvent)]
    )
    turns = [e.yaw_index for e in events.seen if isinstance(e, TransitionStart)]
    twists = reader.wait_for(cmd_vel, len(commanded) + 1)  # one per command, and the zero twist at close
    assert driver.guard.rejected == driver.guard.limited == 0
    assert len(set(turns)) > 1 and np.max(np.abs(commanded - commanded[0])) > 0.1  # it turned to someone
    period = 1.0 / runtime.config.control_rate
    turned = np.cumsum([t.angular.z for t in twists[:-1]]) * period  # each twist holds for one period
    # the base stands where it was commanded one period earlier (the trajectory's joints lag alike)
    np.testing.assert_allclose(turned[:-1], commanded[1:] - commanded[0], atol=0.01)
    assert max(abs(t.angular.z) for t in twists) <= robot.joints[robot.heading_index].max_velocity
    assert twists[-1].angular.z == 0.0 and twists[-2].angular.z == 0.0  # at rest, then closed
    names = {tuple(m.joint_names) for m in reader.take()[trajectory]}
    assert names == {tuple(n for n in robot.joint_names if n != "base_yaw")}
