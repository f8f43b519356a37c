"""The record driver writes documented JSONL lines that read back into the same commands."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.actions.faces import face_command
from masquerade.drivers import open_driver
from masquerade.drivers.record import read_recording
from masquerade.io import InputError

NAMES = ("waist_yaw", "head_pan", "r_shoulder")


def session() -> list[JointCommand | FaceCommand]:
    items: list[JointCommand | FaceCommand] = [face_command(0.0, "neutral")]
    for k in range(50):
        t = 0.01 * k
        items.append(
            JointCommand(
                t,
                NAMES,
                (0.4 * (1.0 - math.cos(t)), 0.05 * t * t, -1.0 + 0.3 * t * t),
                (0.4 * math.sin(t), 0.1 * t, 0.6 * t),
                (0.4 * math.cos(t), 0.1, 0.6),
            )
        )
        if k == 25:
            items.append(face_command(t, "tongue_out"))
    items.append(JointCommand(0.5, ("head_pan",), (0.0125,), (), ()))
    return items


def test_a_recording_reads_back_exactly(joints: tuple[JointSpec, ...], tmp_path: Path) -> None:
    path = tmp_path / "run" / "robot.jsonl"
    items = session()
    with open_driver(f"record:{path}", joints, rest=(0.0, 0.0, -1.0)) as driver:
        for item in items:
            if isinstance(item, JointCommand):
                driver.send(item)
            else:
                driver.show_face(item)
    recording = read_recording(path)
    assert recording.joints == joints
    assert recording.commands == tuple(items)
    assert [f.face for f in recording.faces] == ["neutral", "tongue_out"]
    assert len(recording.joint_commands) == 51


def test_the_line_format_is_the_documented_one(joints: tuple[JointSpec, ...], tmp_path: Path) -> None:
    path = tmp_path / "robot.jsonl"
    with open_driver(f"record:{path}", joints, rest=(0.1, 0.2, 0.3)) as driver:
        driver.show_face(face_command(0.0, "smile"))
        driver.send(JointCommand(0.01, NAMES, (0.1, 0.2, 0.3), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    hello, face, joint = (json.loads(line) for line in path.read_text(encoding="utf-8").splitlines())
    assert hello["type"] == "hello" and hello["format"] == "masquerade.drivers/1"
    assert hello["joints"][0] == {
        "name": "waist_yaw",
        "lower": -1.0,
        "upper": 1.0,
        "max_velocity": 2.0,
        "max_acceleration": 8.0,
        "max_jerk": 50.0,
    }
    assert face == {"type": "face", "t": 0.0, "face": "smile", "emoji": "😊"}
    assert joint == {
        "type": "joints",
        "t": 0.01,
        "names": list(NAMES),
        "positions": [0.1, 0.2, 0.3],
        "velocities": [0.0, 0.0, 0.0],
        "accelerations": [0.0, 0.0, 0.0],
    }


def test_only_checked_commands_are_recorded(joints: tuple[JointSpec, ...], tmp_path: Path) -> None:
    path = tmp_path / "robot.jsonl"
    with open_driver(f"record:{path}", joints) as driver:
        driver.send(JointCommand(0.0, NAMES, (9.0, -9.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
        driver.send(JointCommand(0.1, NAMES, (math.nan, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
        driver.send(JointCommand(0.2, NAMES, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    (only,) = read_recording(path).joint_commands
    assert (only.t, only.positions) == (0.2, (0.0, 0.0, 0.0))
    assert "NaN" not in path.read_text(encoding="utf-8") and "9.0" not in path.read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("lines", "message"),
    [
        (['{"type":"joints","t":0,"names":[],"positions":[]}'], ":1: the first line must be the hello line"),
        (
            ['{"type":"hello","joints":[]}', '{"type":"joints","t":"soon","names":[],"positions":[]}'],
            ":2: joints.t",
        ),
        (['{"type":"hello","joints":[]}', '{"type":"wave"}'], ":2:"),
        ([], "empty recording"),
    ],
)
def test_a_bad_recording_names_the_file_and_line(tmp_path: Path, lines: list[str], message: str) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(InputError, match=message) as error:
        read_recording(path)
    assert str(path) in str(error.value)
    with pytest.raises(InputError, match="no such file"):
        read_recording(tmp_path / "missing.jsonl")
