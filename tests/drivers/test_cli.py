"""`masquerade drivers ...` and `masquerade schema drivers`."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from typer.testing import CliRunner

from masquerade.actions.commands import JointCommand, JointSpec
from masquerade.actions.faces import face_command
from masquerade.actions.robot import load_robot
from masquerade.cli import app, main
from masquerade.drivers import open_driver
from masquerade.drivers.record import read_recording

runner = CliRunner()
NAMES = ("waist_yaw", "head_pan", "r_shoulder")


def rest_session(path: Path) -> tuple[JointSpec, ...]:
    """A recording of the default robot: from its rest pose, the first joint slowly forward."""
    robot = load_robot("default")
    rest = robot.rest_pose.tolist()
    with open_driver(f"record:{path}", robot.joints, rest=rest) as driver:
        driver.show_face(face_command(0.0, "yawn"))
        for k in range(10):
            positions = (rest[0] + 0.0002 * k, *rest[1:])
            driver.send(JointCommand(0.01 * k, robot.joint_names, positions, (), ()))
    return robot.joints


def test_replay_sends_a_recording_through_another_driver(tmp_path: Path) -> None:
    source, copy = tmp_path / "source.jsonl", tmp_path / "copy.jsonl"
    rest_session(source)
    result = runner.invoke(
        app, ["drivers", "replay", str(source), "--driver", f"record:{copy}", "--speed", "0"]
    )
    assert result.exit_code == 0, result.output
    assert "replayed 11 commands" in result.output and "0 limit warnings" in result.output
    assert read_recording(copy) == read_recording(source)


def test_replay_takes_the_limits_from_this_robot_not_the_recording(tmp_path: Path) -> None:
    hostile, copy = tmp_path / "hostile.jsonl", tmp_path / "copy.jsonl"
    joints = rest_session(tmp_path / "honest.jsonl")
    lines = (tmp_path / "honest.jsonl").read_text(encoding="utf-8").splitlines()
    hello = json.loads(lines[0])
    for limits in hello["joints"]:  # the file claims ±100 rad and 100 rad/s
        limits.update(lower=-100.0, upper=100.0, max_velocity=100.0, max_acceleration=1000.0)
    jump = json.loads(lines[-1])
    jump["t"] += 0.01
    jump["positions"] = [10.2] * len(jump["positions"])
    hostile.write_text("\n".join([json.dumps(hello), *lines[1:], json.dumps(jump)]) + "\n", encoding="utf-8")
    result = runner.invoke(
        app, ["drivers", "replay", str(hostile), "--driver", f"record:{copy}", "--speed", "0"]
    )
    assert result.exit_code == 0, result.output
    assert "are not this robot's" in result.output and "position 10.2 past limit" in result.output
    replayed = read_recording(copy)
    assert replayed.joints == joints
    for command in replayed.joint_commands:
        for spec, position in zip(joints, command.positions, strict=True):
            assert spec.lower <= position <= spec.upper


def test_faces_writes_a_drawn_face_per_vocabulary_face(tmp_path: Path) -> None:
    result = runner.invoke(app, ["drivers", "faces", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "😢  cry" in result.output
    svgs = sorted(tmp_path.glob("*.svg"))
    assert len(svgs) == 12
    for svg in svgs:
        assert ET.parse(svg).getroot().tag.endswith("svg")


def test_list_and_schema() -> None:
    listed = json.loads(runner.invoke(app, ["drivers", "list", "--json"]).output)
    assert {"sim", "record:FILE", "stream:ws://HOST:PORT", "ros2[:/NAMESPACE]"} == set(listed)
    schema = json.loads(runner.invoke(app, ["schema", "drivers"]).output)
    assert schema["discriminator"]["propertyName"] == "type"


def test_a_missing_recording_is_a_message_not_a_traceback(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as exit_:
        main(["drivers", "replay", str(tmp_path / "none.jsonl")])
    assert exit_.value.code == 1
    assert "none.jsonl: no such file" in capsys.readouterr().err


def test_ros2_config_prints_the_drivers_cyclone_configuration() -> None:
    result = runner.invoke(app, ["drivers", "ros2-config"])
    root = ET.fromstring(result.output)
    assert root.tag == "CycloneDDS"
    assert root.find("./Domain/General/Interfaces/NetworkInterface").get("address") == "127.0.0.1"  # type: ignore[union-attr]


def test_a_recording_cut_off_mid_line_replays_up_to_it(
    joints: tuple[JointSpec, ...], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    source = tmp_path / "source.jsonl"
    with open_driver(f"record:{source}", joints) as driver:
        for k in range(3):
            driver.send(JointCommand(0.01 * k, NAMES, (0.01 * k, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    source.write_bytes(source.read_bytes() + b'{"type":"joints","t":0.03,"names":["wai')
    with pytest.raises(SystemExit) as exit_:
        main(["drivers", "replay", str(source), "--speed", "0"])
    assert exit_.value.code == 0
    out, err = capsys.readouterr()
    assert "replayed 3 commands" in out
    assert f"warning: {source}:5: the last line is cut off" in err
