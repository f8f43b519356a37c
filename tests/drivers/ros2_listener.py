"""A ROS 2 subscriber in plain Cyclone DDS, run as its own process by test_ros2.py.

It subscribes as a ROS 2 node on rmw_cyclonedds would (same DDS topic and type names, ROS 2's
default reliable QoS; transient-local for the face, like a latched screen topic), prints `ready`,
then one JSON line per sample received, and exits after `--count` trajectories and one face.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from masquerade.actions.robot_config import Ros2Topics
from masquerade.drivers.ros2 import resolve_topic
from masquerade.ros2.dds import open_domain
from masquerade.ros2.msgs import JointTrajectory, String, dds_topic


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--domain", type=int, required=True)
    defaults = Ros2Topics()  # the ros2 driver's topics in the root namespace
    parser.add_argument("--trajectory-topic", default=resolve_topic("/", defaults.trajectory_topic))
    parser.add_argument("--face-topic", default=resolve_topic("/", defaults.face_topic))
    parser.add_argument("--count", type=int, required=True)
    parser.add_argument("--timeout", type=float, default=20.0)
    args = parser.parse_args()

    domain = open_domain(args.domain)
    participant = DomainParticipant(args.domain)
    trajectories = Topic(participant, dds_topic(args.trajectory_topic), JointTrajectory)
    faces = Topic(participant, dds_topic(args.face_topic), String)
    reliable = Policy.Reliability.Reliable(max_blocking_time=0)
    trajectory_reader = DataReader(participant, trajectories, Qos(reliable, Policy.History.KeepAll))
    face_reader = DataReader(
        participant, faces, Qos(reliable, Policy.Durability.TransientLocal, Policy.History.KeepLast(1))
    )
    print("ready", flush=True)

    received, got_face = 0, False
    deadline = time.monotonic() + args.timeout
    while (received < args.count or not got_face) and time.monotonic() < deadline:
        for sample in trajectory_reader.take(N=100):
            point = sample.points[0]
            line = {
                "topic": "joint_trajectory",
                "type": type(sample).__idl_typename__,
                "stamp": [sample.header.stamp.sec, sample.header.stamp.nanosec],
                "frame_id": sample.header.frame_id,
                "joint_names": list(sample.joint_names),
                "positions": list(point.positions),
                "velocities": list(point.velocities),
                "accelerations": list(point.accelerations),
                "time_from_start": [point.time_from_start.sec, point.time_from_start.nanosec],
            }
            print(json.dumps(line), flush=True)
            received += 1
        for sample in face_reader.take(N=10):
            print(json.dumps({"topic": "face", "type": type(sample).__idl_typename__, "data": sample.data}))
            got_face = True
        time.sleep(0.005)
    del domain
    return 0 if received >= args.count and got_face else 1


if __name__ == "__main__":
    sys.exit(main())
