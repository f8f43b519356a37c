"""A stand-in for the ZED ROS 2 wrapper, run as its own process by test_ros2_source.py.

Publishes a real walk (Bandai Namco mocap) as zed_msgs/msg/ObjectsStamped over Cyclone DDS, the
way the wrapper does on rmw_cyclonedds (reliable, volatile, keep last 10, XCDR1), at 30 Hz, over
and over until killed. The messages are built with rosbags from the wrapper's own .msg files.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.topic import Topic
from tests.ros2.zed_data import OBJECTS, official_typestore, walk, walk_messages

from masquerade.ros2.dds import XCDR1, open_domain
from masquerade.ros2.msgs import dds_topic
from masquerade.ros2.zed_msgs import ObjectsStamped


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--domain", type=int, required=True)
    parser.add_argument("--topic", required=True)
    parser.add_argument("--shared-data", type=Path, required=True)
    args = parser.parse_args()

    store = official_typestore(args.shared_data)
    wire = [bytes(store.serialize_cdr(m, OBJECTS)) for m in walk_messages(store, walk(args.shared_data), 2)]
    samples = [ObjectsStamped.deserialize(data) for data in wire]
    domain = open_domain(args.domain)
    participant = DomainParticipant(args.domain)
    qos = Qos(
        Policy.Reliability.Reliable(max_blocking_time=0),
        Policy.Durability.Volatile,
        Policy.History.KeepLast(10),
        XCDR1,
    )
    writer = DataWriter(participant, Topic(participant, dds_topic(args.topic), ObjectsStamped), qos)
    print("ready", flush=True)
    while True:
        for sample in samples:
            writer.write(sample)
            time.sleep(1 / 30)
    del domain


if __name__ == "__main__":
    sys.exit(main())
