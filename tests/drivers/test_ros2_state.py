"""Start from where the robot stands: the ros2 driver reads sensor_msgs/JointState before its first
command, and the runtime moves from there within the limits; no reading, no start. Over real DDS
in this process, with a stand-in for ros2_control's joint_state_broadcaster."""

from __future__ import annotations

import math
import os
import re
import threading
from collections.abc import Sequence
from types import TracebackType

import numpy as np
import pytest
from ros2_reader import Ros2Reader
from tests.conftest import CliRunner

from masquerade.actions.commands import JointSpec
from masquerade.actions.robot import load_robot
from masquerade.drivers import open_driver
from masquerade.drivers.ros2 import STATE_TIMEOUT, Ros2Driver
from masquerade.events import WarningEvent
from masquerade.io import InputError
from masquerade.ros2.dds import XCDR1, open_domain
from masquerade.ros2.msgs import Header, JointState, JointTrajectory, Time, dds_topic

RAISED = "right_shoulder_pitch"  # a previous program left this arm raised


class JointStateBroadcaster:
    """Publishes the robot's joints at `positions`, 50 times a second, as a joint_state_broadcaster
    does (reliable, volatile: a subscriber that joins late gets the next message)."""

    def __init__(self, domain_id: int, topic: str, names: Sequence[str], positions: Sequence[float]) -> None:
        from cyclonedds.core import Policy, Qos
        from cyclonedds.domain import DomainParticipant
        from cyclonedds.pub import DataWriter
        from cyclonedds.topic import Topic

        self._domain = open_domain(domain_id)
        participant = DomainParticipant(domain_id)
        qos = Qos(Policy.Reliability.Reliable(max_blocking_time=0), Policy.History.KeepLast(10), XCDR1)
        self._writer = DataWriter(participant, Topic(participant, dds_topic(topic), JointState), qos)
        self._message = JointState(
            name=list(names), position=list(positions), velocity=[0.0] * len(names), effort=[]
        )
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._publish, daemon=True)

    def _publish(self) -> None:
        while not self._stop.wait(0.02):
            self._writer.write(self._message)

    def __enter__(self) -> JointStateBroadcaster:
        self._thread.start()
        return self

    def __exit__(
        self, kind: type[BaseException] | None, error: BaseException | None, trace: TracebackType | None
    ) -> None:
        self._stop.set()
        self._thread.join()


class Warnings:
    def __init__(self) -> None:
        self.messages: list[str] = []

    def on_event(self, event: object) -> None:
        if isinstance(event, WarningEvent):
            self.messages.append(event.message)


def raised_arm() -> tuple[list[float], int]:
    """The default robot's rest pose with one arm most of the way up, and that joint's index."""
    robot = load_robot("default")
    i = robot.joint_names.index(RAISED)
    pose = robot.rest_pose.tolist()
    pose[i] += 0.9 * (robot.joints[i].upper - pose[i])
    return pose, i


def test_joint_state_bytes_are_ros2_cdr() -> None:
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    ours = JointState(
        header=Header(stamp=Time.of(3.5), frame_id="base_link"),
        name=["a", "b"],
        position=[0.25, -1.5],
        velocity=[0.0, 0.5],
        effort=[],
    ).serialize()
    ros = store.deserialize_cdr(ours, "sensor_msgs/msg/JointState")
    assert (ros.header.stamp.sec, ros.header.stamp.nanosec, ros.header.frame_id) == (
        3,
        500_000_000,
        "base_link",
    )
    assert ros.name == ["a", "b"] and ros.position.tolist() == [0.25, -1.5]
    assert ros.velocity.tolist() == [0.0, 0.5] and ros.effort.tolist() == []
    assert store.serialize_cdr(ros, "sensor_msgs/msg/JointState").tobytes() == ours
    message = store.types["sensor_msgs/msg/JointState"]
    written_by_ros = message(ros.header, ["elbow"], np.array([0.7]), np.array([]), np.array([2.0]))
    read_here = JointState.deserialize(
        store.serialize_cdr(written_by_ros, "sensor_msgs/msg/JointState").tobytes()
    )
    assert (read_here.name, read_here.position, read_here.effort) == (["elbow"], [0.7], [2.0])


@pytest.mark.slow
def test_the_robot_moves_from_where_it_stands_to_rest_within_its_limits(domain: int) -> None:
    from masquerade.session import open_runtime

    robot = load_robot("default")
    measured, raised = raised_arm()
    namespace = f"/state_test_{os.getpid()}"
    trajectory = f"{namespace}/joint_trajectory_controller/joint_trajectory"
    reader = Ros2Reader(domain, {trajectory: JointTrajectory})
    names = [*robot.joint_names, "gripper_finger"]  # a joint_states topic may name more joints
    with JointStateBroadcaster(domain, f"{namespace}/joint_states", names, [*measured, 0.04]):
        runtime = open_runtime("minion", "sim:greeting", f"ros2:{namespace}")
    driver = runtime.driver
    assert isinstance(driver, Ros2Driver) and driver.state().positions == tuple(measured)
    driver.start(measured, lambda: runtime.t)  # the guard on the simulated clock: no waiting
    warnings = Warnings()
    runtime.bus.subscribe(warnings)
    reader.wait_matched(trajectory)
    end = runtime.run(3.0)
    driver.close()
    sent = reader.wait_for(trajectory, round(end * runtime.config.control_rate) + 1)
    positions = np.array([m.points[0].positions for m in sent])
    steps = np.array([m.points[0].time_from_start.nanosec * 1e-9 for m in sent])
    assert driver.guard.limited == driver.guard.rejected == 0
    np.testing.assert_array_equal(positions[0], measured)  # the controller starts where the arm is
    reach = np.array([spec.max_velocity for spec in robot.joints]) * steps[1:, None]
    assert np.all(np.abs(np.diff(positions, axis=0)) <= reach * (1 + 1e-9))  # no jump between commands
    np.testing.assert_allclose(positions[-1], robot.rest_pose, atol=1e-9)  # stopped at rest
    (first, *_) = warnings.messages
    assert first.startswith(
        f"the robot starts away from its rest pose ({RAISED} +{measured[raised]:.2f} rad)"
    )


def test_a_base_robot_starts_its_heading_at_zero_and_a_measured_pose_outside_the_limits_is_refused(
    joints: tuple[JointSpec, ...], domain: int
) -> None:
    base = JointSpec("base_yaw", -math.pi, math.pi, max_velocity=1.0, max_acceleration=2.0, max_jerk=10.0)
    robot = (base, *joints[1:])
    broadcaster = JointStateBroadcaster(domain, "/joint_states", ["head_pan", "r_shoulder"], [0.25, -1.0])
    with broadcaster, Ros2Driver(robot, base_yaw="base_yaw", domain_id=domain) as driver:
        assert driver.measure() == (0.0, 0.25, -1.0)  # base_yaw is no joint of the real robot
    outside = JointStateBroadcaster(domain, "/joint_states", [s.name for s in joints], [0.0, 0.0, 0.7])
    refusal = "/joint_states: r_shoulder stands at 0.7, outside its limits [-2, 0.5]: move it inside before starting"
    with outside, pytest.raises(InputError, match=f"^driver ros2: {re.escape(refusal)}$"):
        open_driver("ros2", joints)


def test_a_joint_state_without_every_joint_is_no_reading(joints: tuple[JointSpec, ...], domain: int) -> None:
    partial = JointStateBroadcaster(domain, "/joint_states", ["waist_yaw"], [0.0])
    lacking = r"on /joint_states in 2 s \(those there lack head_pan, r_shoulder\)"
    with partial, pytest.raises(InputError, match=lacking):
        open_driver("ros2", joints)


@pytest.mark.slow
def test_run_refuses_a_robot_it_cannot_read_unless_told_it_stands_at_rest_and_starts_one_it_reads(
    domain: int, run_cli: CliRunner
) -> None:
    namespace = f"/unread_{os.getpid()}"
    arguments = ["run", "-p", "minion", "--source", "sim:greeting", "--driver", f"ros2:{namespace}"]
    code, out, err = run_cli([*arguments, "--seconds", "0.2"])
    assert code == 1 and out == ""
    assert err == (
        f"error: driver ros2: no sensor_msgs/JointState on {namespace}/joint_states in {STATE_TIMEOUT:g} s: "
        "where the robot stands is unknown, so it is not started (--assume-rest starts it as if it "
        "stood at its rest pose)\n"
    )
    code, out, err = run_cli([*arguments, "--seconds", "0.2", "--assume-rest"])
    assert code == 0, err
    assert "stopped after" in out and "starts away" not in err
    measured, raised = raised_arm()
    with JointStateBroadcaster(
        domain, f"{namespace}/joint_states", load_robot("default").joint_names, measured
    ):
        code, out, err = run_cli([*arguments, "--seconds", "0.2"])
    assert code == 0, err
    assert f"warning: the robot starts away from its rest pose ({RAISED} +{measured[raised]:.2f} rad)" in err
