"""`pose-model build`: the Pose Landmarker .task from a mediapipe wheel's two networks, offline."""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest

from masquerade.cli import main
from masquerade.io import InputError

pytest.importorskip("mediapipe", reason="the camera extra (mediapipe) is not installed")

from masquerade.perception import pose_model


@pytest.fixture
def wheel(shared_data: Path, tmp_path: Path) -> Path:
    """A wheel laid out as mediapipe 0.10.21's, holding the networks of the shared model."""
    task = zipfile.ZipFile(shared_data / "mediapipe" / "pose_landmarker_full.task")
    path = tmp_path / "mediapipe-0.10.21-cp311-cp311-manylinux_2_28_x86_64.whl"
    with zipfile.ZipFile(path, "w") as archive:
        for entry, (member, _, _) in pose_model.NETWORKS.items():
            archive.writestr(member, task.read(entry))
        archive.writestr("mediapipe/__init__.py", "")
    return path


def world_landmarks(model: Path, image: np.ndarray) -> np.ndarray:
    import mediapipe as mp

    vision = mp.tasks.vision
    options = vision.PoseLandmarkerOptions(base_options=mp.tasks.BaseOptions(model_asset_path=str(model)))
    with vision.PoseLandmarker.create_from_options(options) as landmarker:
        result = landmarker.detect(mp.Image(image_format=mp.ImageFormat.SRGB, data=image))
    return np.array([[p.x, p.y, p.z] for p in result.pose_world_landmarks[0]])


@pytest.mark.slow
def test_built_model_loads_and_gives_the_reference_landmarks(
    wheel: Path, shared_data: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import cv2

    output = tmp_path / "models" / "pose.task"
    with pytest.raises(SystemExit) as done:
        main(["pose-model", "build", "--from-wheel", str(wheel), "-o", str(output)])
    assert done.value.code == 0
    assert "pose model built and checked" in capsys.readouterr().out
    with zipfile.ZipFile(output) as task:
        entries = task.infolist()
        assert [e.filename for e in entries] == ["pose_detector.tflite", "pose_landmarks_detector.tflite"]
        for entry in entries:  # stored, each starting on a 64-byte boundary
            with task.open(entry) as data:
                data.read(1)
            offset = entry.header_offset + 30 + len(entry.filename.encode()) + len(entry.extra)
            assert entry.compress_type == zipfile.ZIP_STORED and offset % 64 == 0
    photo = cv2.cvtColor(cv2.imread(str(shared_data / "video" / "tfjs_pose.jpg")), cv2.COLOR_BGR2RGB)
    reference = world_landmarks(shared_data / "mediapipe" / "pose_landmarker_full.task", photo)
    assert np.abs(world_landmarks(output, photo) - reference).max() < 3e-4


def test_missing_model_names_the_build_command(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    with pytest.raises(InputError, match="masquerade pose-model build"):
        pose_model.find_pose_model(None)
    with pytest.raises(InputError, match="no such pose model"):
        pose_model.find_pose_model(tmp_path / "missing.task")
    assert pose_model.default_model_path() == tmp_path / "cache" / "masquerade" / pose_model.MODEL_NAME


def test_a_wheel_without_the_networks_is_one_clear_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    empty = tmp_path / "mediapipe-1.2.3-py3-none-any.whl"
    with zipfile.ZipFile(empty, "w") as archive:
        archive.writestr("mediapipe/__init__.py", "")
    with pytest.raises(SystemExit) as exit_:
        main(["pose-model", "build", "--from-wheel", str(empty), "-o", str(tmp_path / "out.task")])
    assert exit_.value.code == 1
    assert "pose_detection.tflite" in capsys.readouterr().err and not (tmp_path / "out.task").exists()
