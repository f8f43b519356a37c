"""`run --ros2-events`: what masquerade perceives and decides reaches another process's DDS readers."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from rosbags.rosbag2 import StoragePlugin
from tests.ros2.test_ros2_source import CLI, environment
from tests.ros2.zed_data import walk_messages, write_bag

from masquerade.perception.skeleton import Frame
from masquerade.ros2.dds import XCDR1, open_domain
from masquerade.ros2.events import body_id
from masquerade.ros2.hri_msgs import Engagement, EngagementLevel, IdsList
from masquerade.ros2.msgs import String


def test_body_ids_are_ros_name_tokens() -> None:
    assert body_id("7") == "body_7"
    assert body_id("1.walker-2") == "body_1_walker_2"


@pytest.mark.slow
def test_perceptions_and_decisions_appear_on_their_topics(
    tmp_path: Path, zed_store: Any, walk_frames: tuple[Frame, ...], monkeypatch: pytest.MonkeyPatch
) -> None:
    bag = write_bag(tmp_path / "bag", zed_store, walk_messages(zed_store, walk_frames, 2), StoragePlugin.MCAP)
    domain = 40 + os.getpid() % 90
    monkeypatch.delenv("CYCLONEDDS_URI", raising=False)
    _loopback = open_domain(domain)  # held while the readers live
    participant = DomainParticipant(domain)
    qos = Qos(Policy.Reliability.Reliable(max_blocking_time=0), Policy.History.KeepAll, XCDR1)

    def reader(topic: str, kind: type) -> DataReader:
        return DataReader(participant, Topic(participant, "rt" + topic, kind), qos)

    readers = {
        "people": reader("/masquerade/people", String),
        "decision": reader("/masquerade/decision", String),
        "tracked": reader("/humans/bodies/tracked", IdsList),
        "engagement": reader("/humans/bodies/body_7/engagement_status", EngagementLevel),
    }
    run = subprocess.Popen(
        [
            sys.executable,
            *CLI,
            "run",
            "-p",
            "scrooge",
            "--source",
            f"rosbag:{bag}",
            "--simulated",
            "--ros2-events",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=environment(domain),
    )
    received: dict[str, list[Any]] = {name: [] for name in readers}
    while True:
        finished = run.poll() is not None
        time.sleep(0.05)  # the last samples are in flight when the process ends
        for name, r in readers.items():
            received[name] += r.take(N=1000)
        if finished:
            break
    _, err = run.communicate()
    assert run.returncode == 0, err

    people = [json.loads(s.data) for s in received["people"] if isinstance(s, String)]
    assert people, "no perception reached the listener"
    walker = [p for frame in people for p in frame["people"]]
    assert {p["id"] for p in walker} == {"7"} and {p["body_id"] for p in walker} == {"body_7"}
    assert any(p["person_of_interest"] for p in walker)
    assert any("approaching=approach" in p["observation"] for p in walker)
    decisions = [json.loads(s.data) for s in received["decision"] if isinstance(s, String)]
    assert decisions and {"state", "motion", "face", "reason"} <= decisions[-1].keys()
    tracked = [s for s in received["tracked"] if isinstance(s, IdsList)]
    assert tracked and all(list(s.ids) == ["body_7"] for s in tracked)
    levels = {Engagement(s.level) for s in received["engagement"] if isinstance(s, EngagementLevel)}
    assert Engagement.ENGAGED in levels
