from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from masquerade.cli import main
from masquerade.perception.formats.jsonl import read_recording


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    try:
        main(list(args))
        code = 0
    except SystemExit as exit:
        code = int(exit.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def test_observe_json_lines(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "observe", "sim:two_people", "--json", "--seconds", "6")
    assert code == 0
    lines = [json.loads(line) for line in out.splitlines()]
    assert len(lines) == 180 and lines[0]["t"] == 0.0
    last = lines[-1]
    assert {p["id"] for p in last["people"]} == {"ben", "cleo"}
    assert last["person_of_interest"] in {"ben", "cleo"}
    for person in last["people"]:
        assert person["observation"].startswith("raised_hands=") and person["curiosity"] >= 0


def test_observe_text_marks_the_person_of_interest(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "observe", "sim:greeting", "--seconds", "6")
    assert code == 0 and "*ana" in out.splitlines()[-1]


def test_record_then_observe_the_replay(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    path = tmp_path / "greeting.jsonl"
    code, out, _ = run(capsys, "record", "sim:greeting", "-o", str(path), "--seconds", "5")
    assert code == 0 and "150 frames" in out
    assert len(read_recording(path)) == 150
    code, out, _ = run(capsys, "observe", f"replay:{path}", "--json")
    assert code == 0 and len(out.splitlines()) == 150


def test_bad_source_is_one_clear_line(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "observe", "sim:nowhere")
    assert code == 1 and err.startswith("error: no scenario 'nowhere'")


def test_schemas_are_published(capsys: pytest.CaptureFixture[str]) -> None:
    for name in ("scenario", "perception"):
        code, out, _ = run(capsys, "schema", name)
        assert code == 0 and json.loads(out)["type"] == "object"


def start_recording(path: Path) -> subprocess.Popen[bytes]:
    """`masquerade record` of an endless source in its own process, once its file holds 300 frames
    (a recorder that keeps them in memory never gets there: the wait gives up after a minute)."""
    process = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "from masquerade.cli import main; main()",
            "record",
            "loop:sim:cafe",
            "-o",
            str(path),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    for _ in range(1200):
        if path.exists() and path.read_bytes().count(b"\n") >= 300:
            return process
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    process.kill()
    pytest.fail("the recording wrote no frames to disk while running")


@pytest.mark.slow
def test_a_recording_killed_with_sigkill_keeps_its_frames(tmp_path: Path) -> None:
    path = tmp_path / "killed.jsonl"
    process = start_recording(path)
    process.kill()
    process.wait()
    frames = read_recording(path)
    assert len(frames) >= 300
    assert [frame.t for frame in frames] == sorted(frame.t for frame in frames)


@pytest.mark.slow
def test_sigterm_ends_a_recording_cleanly(tmp_path: Path) -> None:
    path = tmp_path / "stopped.jsonl"
    process = start_recording(path)
    process.send_signal(signal.SIGTERM)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    count = len(read_recording(path))
    assert out.decode().strip() == f"{path}: {count} frames" and count >= 300


def test_a_recording_cut_off_mid_line_is_read_up_to_it(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    path = tmp_path / "cut.jsonl"
    run(capsys, "record", "sim:greeting", "-o", str(path), "--seconds", "1")
    whole = path.read_bytes()
    path.write_bytes(whole + whole.splitlines(keepends=True)[-1][:25])
    code, out, err = run(capsys, "observe", f"replay:{path}", "--json")
    assert code == 0 and len(out.splitlines()) == 30
    assert f"warning: {path}:31: the last line is cut off" in err
