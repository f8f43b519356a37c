"""`rosbag:DIR[#TOPIC]`: bags of the ZED wrapper's body tracking, written here from real mocap."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from rosbags.rosbag2 import StoragePlugin, Writer
from tests.ros2.zed_data import (
    CAMERA,
    LAYOUTS,
    OBJECTS,
    TOPIC,
    body,
    camera_keypoints,
    objects_stamped,
    walk_messages,
    write_bag,
)

from masquerade.cli import main
from masquerade.perception.formats.jsonl import read_recording
from masquerade.perception.formats.zed_ros import skeletons_from_objects
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import open_source

STORAGES = [StoragePlugin.SQLITE3, StoragePlugin.MCAP]


def cli(argv: list[str]) -> None:
    """Run the `masquerade` command; it must succeed."""
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 0


def observe_json(capsys: pytest.CaptureFixture[str], spec: str) -> list[dict[str, Any]]:
    cli(["observe", spec, "--json"])
    captured = capsys.readouterr()
    return [json.loads(line) for line in captured.out.splitlines()]


def fails(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    """The one error line of a command that must fail cleanly."""
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    assert exit_info.value.code == 1
    lines = [line for line in capsys.readouterr().err.splitlines() if line.startswith("error:")]
    assert len(lines) == 1
    return lines[0]


@pytest.mark.parametrize("storage", STORAGES, ids=["sqlite3", "mcap"])
@pytest.mark.parametrize("body_format", [0, 1, 2], ids=LAYOUTS)
def test_a_bag_of_a_walk_reads_as_the_walk_toward_the_robot(
    tmp_path: Path,
    zed_store: Any,
    walk_frames: tuple[Frame, ...],
    storage: StoragePlugin,
    body_format: int,
    capsys: pytest.CaptureFixture[str],
) -> None:
    bag = write_bag(tmp_path / "bag", zed_store, walk_messages(zed_store, walk_frames, body_format), storage)
    lines = observe_json(capsys, f"rosbag:{bag}")
    assert len(lines) == len(walk_frames)
    # the walker's track id from label_id; the OFF track beside them is never a person
    assert all([p["id"] for p in line["people"]] == ["7"] for line in lines)
    observations = [line["people"][0]["observation"] for line in lines]
    assert "distance=far" in observations[0] and "distance=close" in observations[-1]
    assert sum("approaching=approach" in o for o in observations) >= 0.8 * len(observations)
    assert not any("approaching=leave" in o for o in observations)
    # time from the header stamps, starting at 0 (the clip lasts its frames' time)
    assert lines[0]["t"] == 0.0
    assert lines[-1]["t"] == pytest.approx(walk_frames[-1].t, abs=1e-3)


def test_keypoints_land_in_the_base_frame_through_the_camera_pose(
    tmp_path: Path, zed_store: Any, walk_frames: tuple[Frame, ...]
) -> None:
    bag = write_bag(tmp_path / "bag", zed_store, walk_messages(zed_store, walk_frames, 2), StoragePlugin.MCAP)
    source = open_source(f"rosbag:{bag}", camera=CAMERA)
    try:
        frame = source.read(0.0)
    finally:
        source.close()
    assert frame is not None
    (seen,) = frame.skeletons
    (truth,) = walk_frames[0].skeletons
    for name in ("nose", "left_wrist", "right_hip", "neck"):
        assert seen.keypoints[name] == pytest.approx(truth.keypoints[name], abs=1e-5)
    # the wrong camera pose puts them elsewhere: the pose is applied, not ignored
    other = open_source(f"rosbag:{bag}")
    try:
        moved = other.read(0.0)
    finally:
        other.close()
    assert moved is not None
    assert moved.skeletons[0].keypoints["nose"][2] != pytest.approx(truth.keypoints["nose"][2], abs=0.1)


def test_record_writes_the_bag_as_a_jsonl_recording(
    tmp_path: Path, zed_store: Any, walk_frames: tuple[Frame, ...], capsys: pytest.CaptureFixture[str]
) -> None:
    bag = write_bag(
        tmp_path / "bag", zed_store, walk_messages(zed_store, walk_frames, 1), StoragePlugin.SQLITE3
    )
    out = tmp_path / "walk.jsonl"
    cli(["record", f"rosbag:{bag}#{TOPIC}", "-o", str(out)])
    assert f"reading {TOPIC}" in capsys.readouterr().err  # the topic read is named
    frames = read_recording(out)
    assert len(frames) == len(walk_frames)
    assert {s.id for f in frames for s in f.skeletons} == {"7"}


def test_tracking_ok_and_searching_are_kept_off_and_terminate_are_not(
    zed_store: Any, walk_frames: tuple[Frame, ...]
) -> None:
    points = camera_keypoints(walk_frames[0].skeletons[0], "BODY_38")
    objects = [body(zed_store, i, points, 2, tracking_state=i) for i in range(4)]
    assert [s.id for s in skeletons_from_objects(objects, CAMERA)] == ["1", "2"]


def test_a_run_replays_the_bag_through_the_whole_system(
    tmp_path: Path, zed_store: Any, walk_frames: tuple[Frame, ...], capsys: pytest.CaptureFixture[str]
) -> None:
    bag = write_bag(tmp_path / "bag", zed_store, walk_messages(zed_store, walk_frames, 2), StoragePlugin.MCAP)
    log = tmp_path / "events.jsonl"
    cli(["run", "-p", "scrooge", "--source", f"rosbag:{bag}", "--simulated", "--log", str(log)])
    events = [json.loads(line) for line in log.read_text().splitlines()]
    people = {p["id"] for e in events if e["kind"] == "frame" for p in e["people"]}
    assert people == {"7"}
    assert any(e["kind"] == "decision" and e["person"] == "7" for e in events)


def two_topic_bag(path: Path, store: Any, messages: list[Any]) -> Path:
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        for topic in ("/left/body_trk/skeletons", "/right/body_trk/skeletons"):
            connection = writer.add_connection(topic, OBJECTS, typestore=store)
            writer.write(connection, 1, store.serialize_cdr(messages[0], OBJECTS))
    return path


def test_bad_bags_and_topics_give_one_clear_line(
    tmp_path: Path, zed_store: Any, walk_frames: tuple[Frame, ...], capsys: pytest.CaptureFixture[str]
) -> None:
    messages = walk_messages(zed_store, walk_frames[:5], 2)
    good = write_bag(tmp_path / "good", zed_store, messages, StoragePlugin.MCAP)
    assert "no topic /nope; its topics: /chatter (std_msgs/msg/String)" in fails(
        capsys, ["observe", f"rosbag:{good}#/nope"]
    )
    assert "topic /chatter is std_msgs/msg/String, not zed_msgs/msg/ObjectsStamped" in fails(
        capsys, ["observe", f"rosbag:{good}#/chatter"]
    )
    # a bag without a skeleton topic
    chatter = tmp_path / "chatter"
    with Writer(chatter, version=9, storage_plugin=StoragePlugin.SQLITE3) as writer:
        connection = writer.add_connection("/chatter", "std_msgs/msg/String", typestore=zed_store)
        writer.write(
            connection,
            1,
            zed_store.serialize_cdr(zed_store.types["std_msgs/msg/String"](data="x"), "std_msgs/msg/String"),
        )
    assert "no zed_msgs/msg/ObjectsStamped topics; use rosbag:DIR#TOPIC (topics: /chatter" in fails(
        capsys, ["observe", f"rosbag:{chatter}"]
    )
    # two skeleton topics: the user picks one
    both = two_topic_bag(tmp_path / "both", zed_store, messages)
    line = fails(capsys, ["observe", f"rosbag:{both}"])
    assert "2 (/left/body_trk/skeletons, /right/body_trk/skeletons), pick one" in line
    # not a bag at all, a missing one, a truncated storage file
    assert "no such bag directory" in fails(capsys, ["observe", f"rosbag:{tmp_path / 'missing'}"])
    assert "not a readable rosbag2 bag" in fails(capsys, ["observe", f"rosbag:{tmp_path}"])
    for storage, suffix in ((StoragePlugin.SQLITE3, "db3"), (StoragePlugin.MCAP, "mcap")):
        broken = write_bag(tmp_path / f"broken_{suffix}", zed_store, messages, storage)
        (data,) = broken.glob(f"*.{suffix}")
        data.write_bytes(data.read_bytes()[: len(data.read_bytes()) // 3])
        assert str(broken) in fails(capsys, ["observe", f"rosbag:{broken}"])
    # a message that is not what its topic's type says
    garbage = tmp_path / "garbage"
    with Writer(garbage, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connection = writer.add_connection(TOPIC, OBJECTS, typestore=zed_store)
        writer.write(connection, 1, b"\x00\x01\x00\x00" + bytes(np.arange(40, dtype=np.uint8)))
    assert f"{TOPIC} message 1: cannot decode" in fails(capsys, ["observe", f"rosbag:{garbage}"])
    # a body format the wrapper's message does not define (BODY_70 would be 3)
    points = camera_keypoints(walk_frames[0].skeletons[0], "BODY_38")
    seventy = [objects_stamped(zed_store, 1.0, [body(zed_store, 5, points, 3)])]
    bag70 = write_bag(tmp_path / "seventy", zed_store, seventy, StoragePlugin.SQLITE3)
    assert f"{TOPIC} message 1: object 5: body_format 3 is not 0, 1 or 2" in fails(
        capsys, ["observe", f"rosbag:{bag70}"]
    )
