"""`camera:N` and `video:FILE`: OpenCV frames through MediaPipe's Pose Landmarker (Tasks API).

Several people per frame (`num_poses`). A webcam has no depth, so each body is placed at the depth its
metric size implies (see `formats.mediapipe`). The `.task` model comes from `--pose-model`, or is
downloaded once into the user's cache; offline, the error says where to put it.
"""

from __future__ import annotations

import math
import os
import urllib.request
from pathlib import Path
from typing import Any

import numpy as np

from masquerade.io import InputError
from masquerade.perception.formats.camera import CameraPose, Intrinsics
from masquerade.perception.formats.mediapipe import from_world_landmarks
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import require

MODEL_URL = (
    "https://storage.googleapis.com/mediapipe-models/pose_landmarker/pose_landmarker_full/float16/latest/"
    "pose_landmarker_full.task"
)


def pose_model_path(pose_model: Path | str | None) -> Path:
    """The given model, or the cached download (fetched on first use)."""
    if pose_model is not None:
        path = Path(pose_model)
        if not path.is_file():
            raise InputError(f"{path}: no such pose model (a MediaPipe .task file)")
        return path
    cache = (
        Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
        / "masquerade"
        / "pose_landmarker_full.task"
    )
    if not cache.is_file():
        cache.parent.mkdir(parents=True, exist_ok=True)
        partial = cache.with_suffix(".part")
        try:
            urllib.request.urlretrieve(MODEL_URL, partial)
        except OSError as error:
            raise InputError(
                f"cannot download the MediaPipe pose model ({error}); download {MODEL_URL} "
                f"to {cache} or pass --pose-model FILE.task"
            ) from None
        partial.replace(cache)
    return cache


class PoseLandmarker:
    """MediaPipe's Pose Landmarker in video mode: RGB image + time → per person (image, world) landmarks."""

    def __init__(self, pose_model: Path | str | None, num_poses: int = 4) -> None:
        mp = require("mediapipe", "camera")
        vision = mp.tasks.vision
        options = vision.PoseLandmarkerOptions(
            base_options=mp.tasks.BaseOptions(model_asset_path=str(pose_model_path(pose_model))),
            running_mode=vision.RunningMode.VIDEO,
            num_poses=num_poses,
        )
        self._mp = mp
        self._landmarker = vision.PoseLandmarker.create_from_options(options)
        self._last_ms = -1

    def detect(self, rgb: np.ndarray, t: float) -> list[tuple[Any, Any]]:
        stamp = max(int(t * 1000), self._last_ms + 1)  # MediaPipe needs increasing time stamps
        self._last_ms = stamp
        image = self._mp.Image(image_format=self._mp.ImageFormat.SRGB, data=np.ascontiguousarray(rgb))
        result = self._landmarker.detect_for_video(image, stamp)
        return list(zip(result.pose_landmarks, result.pose_world_landmarks, strict=True))

    def close(self) -> None:
        self._landmarker.close()


class OpenCvSource:
    """Frames from a webcam (live: `duration` None) or a video file, turned into skeletons."""

    def __init__(
        self,
        device: int | str,
        *,
        pose_model: Path | str | None = None,
        camera: CameraPose | None = None,
        horizontal_fov: float = math.radians(60),
        num_poses: int = 4,
    ) -> None:
        self._cv2 = require("cv2", "camera")
        self._capture = self._cv2.VideoCapture(device)
        if not self._capture.isOpened():
            raise InputError(f"cannot open {'camera' if isinstance(device, int) else 'video'} {device}")
        self._live = isinstance(device, int)
        fps = self._capture.get(self._cv2.CAP_PROP_FPS)
        self.frame_rate = float(fps) if fps and fps > 0 else 30.0
        count = self._capture.get(self._cv2.CAP_PROP_FRAME_COUNT)
        self.duration: float | None = None if self._live else float(count) / self.frame_rate
        width = int(self._capture.get(self._cv2.CAP_PROP_FRAME_WIDTH))
        height = int(self._capture.get(self._cv2.CAP_PROP_FRAME_HEIGHT))
        self._intrinsics = Intrinsics.from_fov(width, height, horizontal_fov)
        self._camera = camera or CameraPose()
        self._landmarker = PoseLandmarker(pose_model, num_poses)
        self._index = -1  # last video frame read

    def read(self, t: float) -> Frame | None:
        if not self._live:
            wanted = math.floor(t * self.frame_rate + 1e-9)
            if wanted <= self._index:
                return None
            while self._index < wanted - 1 and self._capture.grab():
                self._index += 1
        ok, bgr = self._capture.read()
        if not ok:
            return None
        self._index += 1
        rgb = self._cv2.cvtColor(bgr, self._cv2.COLOR_BGR2RGB)
        skeletons = tuple(
            from_world_landmarks(world, image, self._intrinsics, camera=self._camera)
            for image, world in self._landmarker.detect(rgb, t)
        )
        return Frame(t, tuple(s for s in skeletons if s.keypoints))

    def close(self) -> None:
        self._capture.release()
        self._landmarker.close()


def open_camera(argument: str, **options: Any) -> OpenCvSource:
    try:
        device = int(argument or 0)
    except ValueError:
        raise InputError(f"camera:{argument}: expected a camera number, e.g. camera:0") from None
    return OpenCvSource(device, **options)


def open_video(argument: str, **options: Any) -> OpenCvSource:
    if not argument or not Path(argument).is_file():
        raise InputError(f"video:{argument}: no such video file")
    return OpenCvSource(argument, **options)
