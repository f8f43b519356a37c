"""Bad input from a new user: one clear line naming what is wrong, exit status 1, nothing clobbered."""

from __future__ import annotations

from pathlib import Path

import pytest

from masquerade.cli import main


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    try:
        main(list(args))
        code = 0
    except SystemExit as exit_:
        code = int(exit_.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def refused(capsys: pytest.CaptureFixture[str], *args: str) -> str:
    """The one line of a refused command (and no traceback)."""
    code, _, err = run(capsys, *args)
    assert code == 1, err
    assert err.startswith("error: ") and err.count("\n") == 1 and "Traceback" not in err, err
    return err


@pytest.mark.parametrize(
    "args",
    [
        ("simulate", "--persona", "minion", "--scenario", "greeting", "--seconds", "nan"),
        ("simulate", "--persona", "minion", "--scenario", "greeting", "--seconds", "-5"),
        ("demo", "--speed", "0", "--seconds", "1"),
        ("demo", "--speed", "nan", "--seconds", "1"),
        ("record", "sim:greeting", "-o", "unused.jsonl", "--seconds", "inf"),
        ("replay", "unused.jsonl", "--speed", "-1"),
    ],
)
def test_numbers_that_would_run_forever_backwards_or_not_at_all(capsys, args):
    flag = next(a for a in args if a in ("--seconds", "--speed"))
    assert f"{flag} must be a positive number" in refused(capsys, *args)


def test_drivers_replay_speed_nan(capsys, tmp_path: Path):
    assert "--speed must be ≥ 0, got nan" in refused(
        capsys, "drivers", "replay", str(tmp_path / "r.jsonl"), "--speed", "nan"
    )


@pytest.mark.parametrize(
    "args",
    [
        ("simulate", "--persona", "minion", "--scenario", "greeting", "--log", "{out}"),
        ("record", "sim:greeting", "-o", "{out}"),
        ("actions", "export", "read_book", "yawn", "-o", "{out}"),
        ("infuse", "a shy cat", "-o", "{out}", "--model", "m", "--base-url", "http://127.0.0.1:9/v1"),
    ],
)
@pytest.mark.parametrize("out", ["folder", "/proc/masquerade-out"])
def test_an_unwritable_output_is_refused_before_the_work(capsys, tmp_path: Path, args, out):
    """A folder as the file, or a place no file can go: named before any work (the infuser's
    language model is never called: nothing listens on its port)."""
    target = str(tmp_path) if out == "folder" else out
    line = refused(capsys, *(a.replace("{out}", target) for a in args))
    assert line.startswith(f"error: {target}: ") and ("is a folder" in line or "cannot write" in line)


@pytest.mark.skipif(not Path("/dev/full").is_char_device(), reason="needs /dev/full")
def test_a_full_disk_is_one_line_and_the_device_stays(capsys):
    assert "No space left" in refused(capsys, "actions", "export", "read_book", "yawn", "-o", "/dev/full")
    assert Path("/dev/full").is_char_device()


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("[1, 2]", "an event is a JSON object, got list"),
        ('"frame"', "an event is a JSON object, got str"),
        (
            '{"kind":"frame","t":"soon","people":[],"person_of_interest":null}',
            "t: Input should be a valid number",
        ),
        ('{"kind":"joints","t":0.1,"names":["a","b"],"positions":[1.0]}', "2 joint names but 1 positions"),
    ],
)
@pytest.mark.parametrize("command", ["metrics", "replay"])
def test_a_damaged_event_log_line_is_named(capsys, tmp_path: Path, line, message, command):
    log = tmp_path / "bad.jsonl"
    log.write_text(line + "\n")
    extra = ("--exit", "--port", "0") if command == "replay" else ()
    assert f"{log}:1: " in (err := refused(capsys, command, str(log), *extra)) and message in err


def test_a_binary_file_is_not_a_log(capsys, tmp_path: Path):
    log = tmp_path / "binary.jsonl"
    log.write_bytes(bytes(range(256)) * 4)
    assert "binary.jsonl" in refused(capsys, "metrics", str(log))


@pytest.mark.parametrize(
    ("name", "text"), [("deep.json", "[" * 100_000 + "]" * 100_000), ("deep.yaml", "a: " + "[" * 100_000)]
)
def test_a_file_nested_too_deeply_is_one_line(capsys, tmp_path: Path, name, text):
    path = tmp_path / name
    path.write_text(text)
    assert "nested too deeply" in refused(capsys, "check", str(path))


GREETING = """name: typo
visitors:
  - id: ana
    timeline:
      - {at: AT, do: enter, distance: DISTANCE}
      - {at: 3.5, do: look}
"""


@pytest.mark.parametrize(
    ("at", "distance", "field"),
    [
        (".inf", "1.2", "timeline.0.enter.at"),
        ("1e300", "1.2", "timeline.0.enter.at"),
        (".nan", "1.2", "timeline.0.enter.at"),
        ("0.5", ".inf", "timeline.0.enter.distance"),
        ("0.5", "1e300", "timeline.0.enter.distance"),
    ],
)
def test_scenario_values_that_never_end_or_never_show_are_refused(
    capsys, tmp_path: Path, at, distance, field
):
    path = tmp_path / "typo.yaml"
    path.write_text(GREETING.replace("AT", at).replace("DISTANCE", distance))
    code, _, err = run(capsys, "observe", f"sim:{path}", "--seconds", "1")
    assert code == 1 and f"visitors.0.{field}" in err and "Traceback" not in err


def test_two_visitors_with_one_id_are_refused(capsys, tmp_path: Path):
    path = tmp_path / "twins.yaml"
    twin = GREETING.replace("AT", "0.5").replace("DISTANCE", "1.2").split("visitors:\n")[1]
    path.write_text(f"name: twins\nvisitors:\n{twin}{twin}")
    assert "two visitors share the id 'ana'" in refused(capsys, "observe", f"sim:{path}", "--seconds", "1")


def test_keypoints_out_of_any_cameras_range_are_refused(capsys, tmp_path: Path):
    """1e300 is finite, but the features of such a point overflow into NaN curiosity."""
    path = tmp_path / "far.jsonl"
    path.write_text('{"t": 0.0, "people": [{"id": "a", "keypoints": {"nose": [1e300, 0, 1.6]}}]}\n')
    line = refused(capsys, "observe", f"replay:{path}")
    assert f"{path}:1: people[0].keypoints.nose" in line and "beyond 1000 m" in line


def test_a_recording_whose_time_runs_backwards_is_refused(capsys, tmp_path: Path):
    path = tmp_path / "backwards.jsonl"
    path.write_text("".join(f'{{"t": {10 - k}, "people": []}}\n' for k in range(5)))
    line = refused(capsys, "record", f"replay:{path}", "-o", str(tmp_path / "copy.jsonl"))
    assert f"{path}:2: t 9 is before the previous frame's 10" in line


def test_soak_needs_someone_to_soak_with(capsys):
    assert "--max-people must be at least 1" in refused(
        capsys, "soak", "--max-people", "0", "--sim-hours", "0.01"
    )
