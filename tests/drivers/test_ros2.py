"""The ros2 driver: a DDS subscriber in another process receives JointTrajectory and face String."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from driver_clock import ManualClock
from ros2_reader import Ros2Reader

from masquerade.actions.commands import JointCommand, JointSpec
from masquerade.actions.faces import face_command
from masquerade.actions.robot import load_robot
from masquerade.actions.robot_config import Ros2Topics
from masquerade.drivers import open_driver
from masquerade.drivers.ros2 import Ros2Driver, resolve_topic
from masquerade.drivers.safety import HOLD
from masquerade.io import InputError
from masquerade.ros2.msgs import JointTrajectory, Time, dds_topic

LISTENER = Path(__file__).with_name("ros2_listener.py")
NAMES = ("waist_yaw", "head_pan", "r_shoulder")


def test_ros_names_follow_ros2_on_dds() -> None:
    assert dds_topic("/masquerade/joint_trajectory") == "rt/masquerade/joint_trajectory"
    assert resolve_topic("/", "cmd_vel") == "/cmd_vel"
    assert (
        resolve_topic("/lab/tiago", "arm_controller/joint_trajectory")
        == "/lab/tiago/arm_controller/joint_trajectory"
    )
    assert resolve_topic("/lab/tiago", "/cmd_vel") == "/cmd_vel"
    assert Time.of(1.7) == Time(sec=1, nanosec=700_000_000)
    assert Time.of(-1.7) == Time(sec=-2, nanosec=300_000_000)


def test_a_subscriber_in_another_process_receives_trajectories_and_the_face(
    joints: tuple[JointSpec, ...], monkeypatch: pytest.MonkeyPatch, clock: ManualClock
) -> None:
    domain = 100 + os.getpid() % 100  # apart from other test runs on this machine
    monkeypatch.setenv("ROS_DOMAIN_ID", str(domain))
    monkeypatch.delenv("CYCLONEDDS_URI", raising=False)
    namespace = f"/masquerade_test_{os.getpid()}"
    count = 6
    listener = subprocess.Popen(
        [
            sys.executable,
            str(LISTENER),
            "--domain",
            str(domain),
            "--trajectory-topic",
            f"{namespace}/joint_trajectory_controller/joint_trajectory",
            "--face-topic",
            f"{namespace}/masquerade/face",
            "--count",
            str(count),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={k: v for k, v in os.environ.items() if k != "CYCLONEDDS_URI"},
    )
    try:
        assert listener.stdout is not None
        assert listener.stdout.readline().strip() == "ready"
        with open_driver(
            f"ros2:{namespace}", joints, rest=(0.0, 0.0, -0.5), clock=clock, assume_rest=True
        ) as driver:
            assert isinstance(driver, Ros2Driver)
            deadline = time.monotonic() + 15.0
            while driver.subscribers < 1:
                assert time.monotonic() < deadline, "the listener never matched"
                time.sleep(0.02)
            driver.show_face(face_command(0.5, "scared"))
            for k in range(count - 1):
                t = 0.5 + 0.01 * k
                clock.now += 0.01
                driver.send(
                    JointCommand(t, NAMES, (0.0005 * k, 0.0, -0.5), (0.05, 0.0, 0.0), (0.0, 0.5, 0.0))
                )
            driver.send(
                JointCommand(2.0, NAMES, (0.05, 4.0, math.pi), (0.0, 9.0, 0.0), (0.0, 0.0, 0.0))
            )  # refused
            clock.now += 0.01
            driver.send(JointCommand(0.55, NAMES, (0.0025, 0.4, 0.4), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
            out, err = listener.communicate(timeout=30)
    finally:
        listener.kill()
    assert listener.returncode == 0, err
    lines = [json.loads(line) for line in out.splitlines()]
    trajectories = [m for m in lines if m["topic"] == "joint_trajectory"]
    faces = [m for m in lines if m["topic"] == "face"]
    assert faces == [{"topic": "face", "type": "std_msgs::msg::dds_::String_", "data": "scared"}]
    assert len(trajectories) == count
    first = trajectories[0]
    assert first["type"] == "trajectory_msgs::msg::dds_::JointTrajectory_"
    assert first["joint_names"] == list(NAMES)
    # as a streaming joint_trajectory_controller takes it: start now, positions reached one step later
    assert first["stamp"] == [0, 0]
    assert first["positions"] == [0.0, 0.0, -0.5]
    assert first["velocities"] == [] and first["accelerations"] == []
    assert first["time_from_start"] == [0, round(HOLD * 1e9)]
    assert trajectories[3]["positions"] == [0.0015, 0.0, -0.5]
    assert trajectories[3]["time_from_start"] == [0, 10_000_000]
    limited = trajectories[-1]  # the jump of head_pan and r_shoulder, as a limit-respecting move
    assert limited["positions"][0] == 0.0025 and 0.0 < limited["positions"][1] < 0.01
    assert -0.5 < limited["positions"][2] < -0.49


def test_each_controller_gets_its_own_joints_and_a_wrong_joint_is_named(
    joints: tuple[JointSpec, ...], domain: int
) -> None:
    robot = load_robot("default").config
    arm = {"/arm_controller/joint_trajectory": ["r_shoulder"]}
    config = robot.model_copy(
        update={
            "ros2": Ros2Topics(trajectory_topic="/body_controller/joint_trajectory", trajectory_topics=arm)
        }
    )
    reader = Ros2Reader(domain, dict.fromkeys([*arm, "/body_controller/joint_trajectory"], JointTrajectory))
    with open_driver("ros2", joints, robot=config, assume_rest=True) as driver:
        reader.wait_matched(*reader.samples)
        driver.send(JointCommand(0.0, NAMES, (0.0, 0.0, 0.0), (), ()))
        (to_arm,) = reader.wait_for("/arm_controller/joint_trajectory", 1)
        (to_body,) = reader.wait_for("/body_controller/joint_trajectory", 1)
    assert to_arm.joint_names == ["r_shoulder"] and to_body.joint_names == ["waist_yaw", "head_pan"]
    wrong = robot.model_copy(
        update={"ros2": Ros2Topics(trajectory_topics={"arm/joint_trajectory": ["elbow"]})}
    )
    with pytest.raises(InputError, match=r"ros2\.trajectory_topics: elbow: not joints the robot moves"):
        open_driver("ros2", joints, robot=wrong)


def test_a_bad_namespace_is_refused(joints: tuple[JointSpec, ...]) -> None:
    with pytest.raises(InputError, match="namespace"):
        open_driver("ros2:robot one", joints)


def test_drivers_on_one_domain_share_it_and_reopen(joints: tuple[JointSpec, ...]) -> None:
    first = Ros2Driver(joints, domain_id=212)
    second = Ros2Driver(joints, namespace="/other_robot", domain_id=212)
    assert second.trajectory_topic == "/other_robot/joint_trajectory_controller/joint_trajectory"
    assert first.face_topic == "/masquerade/face" and first.cmd_vel_topic is None
    first.close()
    second.close()
    Ros2Driver(joints, domain_id=212).close()


def test_a_bad_domain_id_is_a_clear_error(
    joints: tuple[JointSpec, ...], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", "lab")
    with pytest.raises(InputError, match="ROS_DOMAIN_ID='lab'"):
        open_driver("ros2", joints)


def test_the_bytes_on_the_wire_are_ros2_cdr() -> None:
    """rosbags implements ROS 2's message definitions and CDR: our samples must be byte-identical."""
    from rosbags.typesys import Stores, get_typestore

    from masquerade.drivers.ros2 import base_twist, joint_trajectory
    from masquerade.ros2.msgs import Header, String, Twist, TwistStamped

    store = get_typestore(Stores.ROS2_HUMBLE)
    command = JointCommand(12.25, NAMES, (0.1, -0.2, 0.3), (1.0, 0.0, -1.0), (0.5, 0.25, 0.0))
    ours = joint_trajectory(command, 1.25, frame_id="base_link").serialize()
    ros = store.deserialize_cdr(ours, "trajectory_msgs/msg/JointTrajectory")
    assert (ros.header.stamp.sec, ros.header.stamp.nanosec, ros.header.frame_id) == (0, 0, "base_link")
    assert ros.joint_names == list(NAMES)
    assert ros.points[0].positions.tolist() == [0.1, -0.2, 0.3]
    assert (ros.points[0].time_from_start.sec, ros.points[0].time_from_start.nanosec) == (1, 250_000_000)
    assert ros.points[0].velocities.tolist() == ros.points[0].effort.tolist() == []
    assert store.serialize_cdr(ros, "trajectory_msgs/msg/JointTrajectory").tobytes() == ours
    twist = base_twist(-0.75).serialize()
    ros_twist = store.deserialize_cdr(twist, "geometry_msgs/msg/Twist")
    assert [ros_twist.angular.x, ros_twist.angular.y, ros_twist.angular.z] == [0.0, 0.0, -0.75]
    assert [ros_twist.linear.x, ros_twist.linear.y, ros_twist.linear.z] == [0.0, 0.0, 0.0]
    assert store.serialize_cdr(ros_twist, "geometry_msgs/msg/Twist").tobytes() == twist
    ros_vector, ros_twist_type = (
        store.types["geometry_msgs/msg/Vector3"],
        store.types["geometry_msgs/msg/Twist"],
    )
    written_by_ros = ros_twist_type(linear=ros_vector(1.5, 0.0, 0.0), angular=ros_vector(0.0, 0.0, 0.25))
    read_here = Twist.deserialize(store.serialize_cdr(written_by_ros, "geometry_msgs/msg/Twist").tobytes())
    assert (read_here.linear.x, read_here.angular.z, read_here.angular.x) == (1.5, 0.25, 0.0)
    stamped = TwistStamped(header=Header(frame_id="base_link"), twist=base_twist(0.5)).serialize()
    ros_stamped = store.deserialize_cdr(stamped, "geometry_msgs/msg/TwistStamped")
    assert (ros_stamped.header.stamp.sec, ros_stamped.header.frame_id) == (0, "base_link")
    assert ros_stamped.twist.angular.z == 0.5
    assert store.serialize_cdr(ros_stamped, "geometry_msgs/msg/TwistStamped").tobytes() == stamped
    text = store.deserialize_cdr(String(data="nod_head").serialize(), "std_msgs/msg/String")
    assert text.data == "nod_head"
