"""MediaPipe's native start-up lines stay off the terminal; errors and everything else get through."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from masquerade.perception.native_logs import SHOW_ALL, quiet_native_logs

CLI = [sys.executable, "-c", "from masquerade.cli import main; main()"]
NATIVE = (
    b"INFO: [environment.cc:36] Creating LiteRT environment with options\n"
    b"WARNING: [model_load.cc:462] Sparsity tensors may not yet be fully supported.\n"
    b"W0000 00:00:1797457565.160836    3985 landmark_projection_calculator.cc:81] Using NORM_RECT\n"
    b"I1216 21:45:00.123456   42 graph.cc:12] graph started\n"
)
KEPT = (
    b"ERROR: [model_load.cc:10] Failed to load the model.\n"
    b"E1216 21:45:00.123456   42 calculator_graph.cc:9] the graph failed\n"
    b"a line of the program's own\n"
)


def test_native_info_and_warning_lines_are_dropped_and_the_rest_written_on(
    capfd: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(SHOW_ALL, raising=False)
    with quiet_native_logs():
        os.write(2, NATIVE + KEPT)  # written by "native code", straight to fd 2
    assert capfd.readouterr().err.encode() == KEPT


def test_lines_written_before_a_failure_still_reach_stderr(
    capfd: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv(SHOW_ALL, raising=False)
    with pytest.raises(RuntimeError), quiet_native_logs():
        os.write(2, NATIVE + KEPT)
        raise RuntimeError("the model does not load")
    assert capfd.readouterr().err.encode() == KEPT


def test_the_user_may_see_every_native_line(
    capfd: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv(SHOW_ALL, "1")
    with quiet_native_logs():
        os.write(2, NATIVE)
    assert capfd.readouterr().err.encode() == NATIVE


@pytest.mark.slow
def test_observe_on_a_video_starts_with_a_short_stderr(shared_data: Path) -> None:
    pytest.importorskip("mediapipe", reason="the camera extra (opencv, mediapipe) is not installed")
    model = shared_data / "mediapipe" / "pose_landmarker_full.task"
    video = shared_data / "video" / "intel_asl_yes.mkv"
    env = {key: value for key, value in os.environ.items() if key != SHOW_ALL}
    done = subprocess.run(
        [*CLI, "observe", f"video:{video}", "--pose-model", str(model), "--seconds", "0.5"],
        capture_output=True,
        text=True,
        env=env,
        check=False,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1, lines  # only the field-of-view guess, said once
    assert "guessing a 60° horizontal field of view" in lines[0]
    assert len(done.stdout.splitlines()) == 15  # 0.5 s at 30 fps: the frames were read
