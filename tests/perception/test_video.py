"""The camera path on real clips (../shared/data/video), with the shared pose model.

Expected observations were written from looking at the frames, before any threshold was set:
- intel_asl_*: one person facing a webcam, signing yes/no/thanks/please/book at chest and chin
  height; no hand is raised above the nose, nobody waves, the face looks at the camera;
- tfjs_pose_1: a dancer facing the camera, arms low and out to the sides (frames 0–30), both hands
  overhead (45–70), then hands brought down to the face (84–119, no wave); dancing in place;
- tfjs_pose.jpg: a yoga warrior pose in profile, arms level with the shoulders: no raised hand.
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from tests.conftest import CliRunner

from masquerade.cli import main
from masquerade.errors import InputError
from masquerade.perception.config import PerceptionConfig
from masquerade.perception.engine import Perception
from masquerade.perception.features import PersonFeatures
from masquerade.perception.formats.jsonl import read_recording
from masquerade.perception.sources import open_source
from masquerade.session import open_runtime
from masquerade.vocabulary import NOBODY, Observation

pytest.importorskip("cv2", reason="the camera extra (opencv, mediapipe) is not installed")
pytest.importorskip("mediapipe", reason="the camera extra (opencv, mediapipe) is not installed")

ASL = ("yes", "no", "thanks", "please", "book")
Reading = list[tuple[str | None, Observation]]  # per frame: the one guest's id (None: nobody), observation


@pytest.fixture(scope="session")
def model(shared_data: Path) -> Path:
    return shared_data / "mediapipe" / "pose_landmarker_full.task"


@pytest.fixture(scope="session")
def read_video(shared_data: Path, model: Path) -> Callable[[str], Reading]:
    cache: dict[str, Reading] = {}

    def read(name: str) -> Reading:
        if name not in cache:
            source = open_source(f"video:{shared_data / 'video' / name}", pose_model=model)
            perception, readings, k = Perception(), [], 0
            try:
                while k / source.frame_rate < (source.duration or 0.0):
                    frame = source.read(k / source.frame_rate)
                    k += 1
                    if frame is not None:
                        guests = perception.update(frame)
                        assert len(guests) <= 1, name
                        readings.append((guests[0].id, guests[0].observation) if guests else (None, NOBODY))
            finally:
                source.close()
            cache[name] = readings
        return cache[name]

    return read


def share(readings: Reading, factor: str, value: str) -> float:
    return sum(o.get(factor) == value for _, o in readings) / len(readings)


@pytest.mark.slow
@pytest.mark.parametrize("sign", ASL)
def test_signs_at_the_chest_raise_no_hand_and_look_at_the_camera(
    read_video: Callable[[str], Reading], sign: str
) -> None:
    readings = read_video(f"intel_asl_{sign}.mkv")
    people = {person for person, _ in readings[6:]}  # the first 0.2 s confirm the detection
    assert people == {"p1"}, people
    assert share(readings[6:], "raised_hands", "0") >= 0.9
    assert share(readings[6:], "gaze", "gaze") >= 0.85
    assert share(readings, "hand_velocity", "waving") == 0


@pytest.mark.slow
def test_the_dancer_raises_both_hands_overhead_and_waves_never(read_video: Callable[[str], Reading]) -> None:
    readings = read_video("tfjs_pose_1.mp4")
    assert {person for person, _ in readings[6:]} == {"p1"}
    assert share(readings[6:31], "raised_hands", "0") >= 0.9
    assert share(readings[45:71], "raised_hands", "2") >= 0.9
    assert share(readings[84:], "hand_velocity", "waving") == 0  # hands come down to the face
    assert share(readings[6:], "gaze", "gaze") >= 0.85
    assert share(readings[6:], "approaching", "static") >= 0.8  # dancing in place


@pytest.mark.slow
def test_no_wave_without_a_raised_hand_on_any_clip(read_video: Callable[[str], Reading]) -> None:
    for name in [f"intel_asl_{sign}.mkv" for sign in ASL] + ["tfjs_pose_1.mp4"]:
        for _, observation in read_video(name):
            assert not (
                observation.get("hand_velocity") == "waving" and observation.get("raised_hands") == "0"
            )


def test_arms_level_with_the_shoulders_are_not_raised(shared_data: Path, model: Path) -> None:
    source = open_source(f"video:{shared_data / 'video' / 'tfjs_pose.jpg'}", pose_model=model)
    try:
        frame = source.read(0.0)
    finally:
        source.close()
    assert frame is not None and len(frame.skeletons) == 1
    features = PersonFeatures(PerceptionConfig()).update(0.0, frame.skeletons[0].keypoints)
    assert features.raised_hands == 0


def test_an_empty_scene_reads_as_nobody(tmp_path: Path, model: Path) -> None:
    import cv2

    empty = tmp_path / "empty.png"
    cv2.imwrite(str(empty), np.full((480, 640, 3), 200, np.uint8))
    source = open_source(f"video:{empty}", pose_model=model)
    try:
        frame = source.read(0.0)
    finally:
        source.close()
    assert frame is not None and frame.skeletons == ()
    assert Perception().update(frame) == ()


@pytest.mark.parametrize("max_people", [1, 2])
def test_the_camera_tracks_at_most_the_people_asked_for(
    shared_data: Path, model: Path, tmp_path: Path, max_people: int
) -> None:
    """Two people side by side (the photo and its mirror image), recorded with --max-people and seen
    by a runtime opened with it."""
    import cv2

    photo = cv2.imread(str(shared_data / "video" / "tfjs_pose.jpg"))
    two = tmp_path / "two.png"
    cv2.imwrite(str(two), np.hstack([photo, photo[:, ::-1]]))
    recording = tmp_path / "two.jsonl"
    with pytest.raises(SystemExit) as done:
        main(
            [
                "record",
                f"video:{two}",
                "-o",
                str(recording),
                "--pose-model",
                str(model),
                "--max-people",
                f"{max_people}",
            ]
        )
    assert done.value.code == 0
    (frame,) = read_recording(recording)
    assert len(frame.skeletons) == max_people
    runtime = open_runtime("minion", f"video:{two}", pose_model=model, max_people=max_people)  # as `run` does
    try:
        seen = runtime.source.read(0.0)
    finally:
        runtime.source.close()
    assert seen is not None and len(seen.skeletons) == max_people


def test_max_people_below_one_is_refused(run_cli: CliRunner, shared_data: Path, model: Path) -> None:
    video = shared_data / "video" / "tfjs_pose.jpg"
    code, _, err = run_cli(["observe", f"video:{video}", "--pose-model", str(model), "--max-people", "0"])
    assert code != 0 and "--max-people" in err
    with pytest.raises(InputError, match="max people must be at least 1, got 0"):
        open_source(f"video:{video}", pose_model=model, max_people=0)


@pytest.mark.slow
def test_run_on_a_video_end_to_end(shared_data: Path, model: Path, tmp_path: Path) -> None:
    log = tmp_path / "events.jsonl"
    video = shared_data / "video" / "tfjs_pose_1.mp4"
    with pytest.raises(SystemExit) as done:
        main(
            [
                "run",
                "-p",
                "minion",
                "--source",
                f"video:{video}",
                "--pose-model",
                str(model),
                "--log",
                str(log),
            ]
        )
    assert done.value.code == 0
    events = [json.loads(line) for line in log.read_text().splitlines()]
    frames = [e for e in events if e["kind"] == "frame"]
    assert len(frames) >= 10  # on the wall clock: a busy machine skips frames to stay in time
    assert any("raised_hands=2" in p["observation"] for e in frames for p in e["people"])
    assert any(e["kind"] == "decision" for e in events)


@pytest.mark.slow
def test_a_recorded_video_replays_to_the_same_observations(
    shared_data: Path, model: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    recording = tmp_path / "asl.jsonl"
    video = f"video:{shared_data / 'video' / 'intel_asl_no.mkv'}"
    for argv in (["record", video, "-o", str(recording)], ["observe", video, "--json"]):
        with pytest.raises(SystemExit):
            main([*argv, "--pose-model", str(model)])

    def observations(out: str) -> list[list[tuple[str, str]]]:
        frames = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
        return [[(p["id"], p["observation"]) for p in f["people"]] for f in frames]

    live = observations(capsys.readouterr().out)
    with pytest.raises(SystemExit):
        main(["observe", f"replay:{recording}", "--json"])
    assert observations(capsys.readouterr().out) == live and len(live) > 50


def test_a_live_capture_hands_over_the_newest_frame_and_counts_the_dropped(shared_data: Path) -> None:
    import cv2

    from masquerade.perception.sources.newest import Newest

    video = str(shared_data / "video" / "intel_asl_thanks.mkv")  # decodes far faster than 30 fps
    expected = cv2.VideoCapture(video)
    frames = []
    while (frame := expected.read())[0]:
        frames.append(frame[1])
    capture = cv2.VideoCapture(video)

    def grab() -> np.ndarray:
        ok, frame = capture.read()
        if not ok:
            raise EOFError("the capture ended")
        return frame

    latest = Newest(grab, name="capture")
    taken = []
    with pytest.raises(EOFError):  # the end comes once every frame before it was handed over
        while (frame := latest.take(timeout=5.0)) is not None:
            taken.append(frame)
    assert latest.close()
    assert np.array_equal(taken[-1], frames[-1])  # the newest frame is always the one handed over
    assert latest.produced == len(frames) and latest.taken == len(taken)
    assert latest.dropped == len(frames) - len(taken)  # whatever came between two takes: counted


def test_a_video_that_does_not_open_says_why_in_one_line(
    shared_data: Path, model: Path, tmp_path: Path
) -> None:
    """FFmpeg says why on the process's stderr ("moov atom not found"), a line of its own before the
    error; it now comes in the error's one line."""
    cut = tmp_path / "cut.mp4"  # an MP4 cut short: its index (the moov atom) is at the end
    import cv2

    capture = cv2.VideoCapture(str(shared_data / "video" / "tfjs_pose_1.mp4"))
    writer = cv2.VideoWriter(str(tmp_path / "whole.mp4"), cv2.VideoWriter_fourcc(*"mp4v"), 30, (64, 64))
    for _ in range(30):
        ok, frame = capture.read()
        assert ok
        writer.write(cv2.resize(frame, (64, 64)))
    writer.release()
    cut.write_bytes((tmp_path / "whole.mp4").read_bytes()[:2000])
    cli = [sys.executable, "-c", "from masquerade.cli import main; main()"]
    done = subprocess.run(
        [*cli, "observe", f"video:{cut}", "--pose-model", str(model)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    lines = done.stderr.strip().splitlines()
    assert done.returncode != 0 and len(lines) == 1, done.stderr
    assert str(cut) in lines[0] and "cannot open it (" in lines[0]
