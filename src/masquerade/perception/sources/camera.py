"""`camera:N` and `video:FILE`: OpenCV frames through MediaPipe's Pose Landmarker (Tasks API).

Up to `max_people` people per frame, in VIDEO running mode, where MediaPipe tracks each pose from
frame to frame and runs its person detector only while it tracks fewer than `max_people`: one
person costs about half as much with `max_people` 1 as with 2 or more (the README's figures), so
a set-up that serves one visitor at a time says so. A webcam has no depth, so each body is
placed at the depth its metric size implies (see `formats.mediapipe`), through the camera's
intrinsics: the robot config's `camera.horizontal_fov` when it gives one, else a guess said once.
A live capture (a camera, a video pipe `video:FIFO`, a network stream `video:rtsp://…`) is read on
its own thread (`Newest`) and the newest frame is processed first: frames that arrived while the
last one was processed are dropped, counted, and reported at close, so the robot reacts to now,
never to a queue.
"""

from __future__ import annotations

import logging
import math
import os
import re
from contextlib import nullcontext
from pathlib import Path
from typing import Any

import numpy as np

from masquerade.errors import SourceError
from masquerade.io import InputError
from masquerade.perception.formats.camera import CameraPose, Intrinsics
from masquerade.perception.formats.mediapipe import from_world_landmarks, plausible
from masquerade.perception.native_logs import captured_native_stderr, quiet_native_logs
from masquerade.perception.pose_model import find_pose_model
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import DEFAULT_MAX_PEOPLE, require
from masquerade.perception.sources.newest import Newest

log = logging.getLogger("masquerade")

GUESSED_FOV = math.radians(60)  # a typical webcam's horizontal field of view
FFMPEG_CONTEXT = re.compile(r"^\[[^\]]* @ 0x[0-9a-f]+\] ")  # "[tcp @ 0x5592cbc8e6c0] " before FFmpeg's line
NETWORK_SCHEMES = ("rtsp", "rtsps", "rtmp", "http", "https", "udp", "tcp", "srt")  # what FFmpeg streams


def is_network_stream(spec: str) -> bool:
    """Whether `spec` is a stream's URL (`rtsp://camera.local/live`), not a file name."""
    scheme, separator, _ = spec.partition("://")
    return bool(separator) and scheme.lower() in NETWORK_SCHEMES


class PoseLandmarker:
    """MediaPipe's Pose Landmarker in video mode: RGB image + time → per person (image, world) landmarks.

    MediaPipe's native start-up lines (loading, first frame, closing) are kept quiet, errors aside."""

    def __init__(self, pose_model: Path | str | None, max_people: int = DEFAULT_MAX_PEOPLE) -> None:
        if max_people < 1:
            raise InputError(f"max people must be at least 1, got {max_people}")
        mp = require("mediapipe", "camera")
        vision = mp.tasks.vision
        options = vision.PoseLandmarkerOptions(
            base_options=mp.tasks.BaseOptions(model_asset_path=str(find_pose_model(pose_model))),
            running_mode=vision.RunningMode.VIDEO,
            num_poses=max_people,
        )
        self._mp = mp
        with quiet_native_logs():
            self._landmarker = vision.PoseLandmarker.create_from_options(options)
        self._last_ms = -1

    def detect(self, rgb: np.ndarray, t: float) -> list[tuple[Any, Any]]:
        first = self._last_ms < 0
        stamp = max(int(t * 1000), self._last_ms + 1)  # MediaPipe needs increasing time stamps
        self._last_ms = stamp
        image = self._mp.Image(image_format=self._mp.ImageFormat.SRGB, data=np.ascontiguousarray(rgb))
        with quiet_native_logs() if first else nullcontext():  # the graph warns once, at its first run
            result = self._landmarker.detect_for_video(image, stamp)
        return list(zip(result.pose_landmarks, result.pose_world_landmarks, strict=True))

    def close(self) -> None:
        with quiet_native_logs():
            self._landmarker.close()


class OpenCvSource:
    """Frames from a webcam, a video pipe or a network stream (live: `duration` None) or a video
    file, turned into skeletons."""

    blocking = True  # a capture waits on the device or the pipe, and the pose model takes 20–35 ms a frame

    def __init__(
        self,
        device: int | str,
        *,
        pose_model: Path | str | None = None,
        camera: CameraPose | None = None,
        horizontal_fov: float | None = None,
        max_people: int = DEFAULT_MAX_PEOPLE,
    ) -> None:
        self._cv2 = require("cv2", "camera")
        self.name = f"camera:{device}" if isinstance(device, int) else f"video:{device}"
        # FFmpeg says why a stream does not open on stderr ("[tcp @ 0x…] Connection … refused"): in
        # the one error message instead
        with captured_native_stderr() as said:
            self._capture = self._cv2.VideoCapture(device)
        if not self._capture.isOpened():
            why = "; ".join(
                FFMPEG_CONTEXT.sub("", line.decode(errors="replace")).strip() for line in said if line.strip()
            )
            raise InputError(f"{self.name}: cannot open it" + (f" ({why})" if why else ""))
        if said:
            os.write(2, b"".join(said))
        self._live = isinstance(device, int) or is_network_stream(device) or Path(device).is_fifo()
        fps = self._capture.get(self._cv2.CAP_PROP_FPS)
        self.frame_rate = float(fps) if fps and fps > 0 else 30.0
        count = self._capture.get(self._cv2.CAP_PROP_FRAME_COUNT)
        self.duration: float | None = None if self._live else max(float(count), 1.0) / self.frame_rate
        width = int(self._capture.get(self._cv2.CAP_PROP_FRAME_WIDTH))
        height = int(self._capture.get(self._cv2.CAP_PROP_FRAME_HEIGHT))
        if horizontal_fov is None:
            horizontal_fov = GUESSED_FOV
            log.warning(
                "%s: no camera intrinsics; guessing a %.0f° horizontal field of view "
                "(set camera.horizontal_fov in the robot config)",
                self.name,
                math.degrees(horizontal_fov),
            )
        self.intrinsics = Intrinsics.from_fov(width, height, horizontal_fov)
        self._camera = camera or CameraPose()
        self._landmarker = PoseLandmarker(pose_model, max_people)
        self._latest = Newest(self._capture_frame, name=self.name) if self._live else None
        self._index = -1  # last video frame read

    def read(self, t: float) -> Frame | None:
        bgr = self._live_frame() if self._latest is not None else self._video_frame(t)
        if bgr is None:
            return None
        rgb = self._cv2.cvtColor(bgr, self._cv2.COLOR_BGR2RGB)
        skeletons = tuple(
            from_world_landmarks(world, image, self.intrinsics, camera=self._camera)
            for image, world in self._landmarker.detect(rgb, t)
            if plausible(image, world, self.intrinsics)
        )
        return Frame(t, tuple(s for s in skeletons if s.keypoints))

    def _capture_frame(self) -> np.ndarray:
        ok, bgr = self._capture.read()
        if not ok:
            raise SourceError("no more frames: the capture ended")
        return bgr

    def _live_frame(self) -> np.ndarray | None:
        assert self._latest is not None
        return self._latest.take(timeout=1.0)

    def _video_frame(self, t: float) -> np.ndarray | None:
        """The frame showing time t: frames the loop had no time for are skipped, none is read twice."""
        wanted = math.floor(t * self.frame_rate + 1e-9)
        if wanted <= self._index:
            return None
        while self._index < wanted - 1 and self._capture.grab():
            self._index += 1
        ok, bgr = self._capture.read()
        if not ok:
            return None
        self._index += 1
        return bgr

    def close(self) -> None:
        if self._latest is not None:
            if not self._latest.close():
                log.warning("%s: the capture is still blocked; left to the process's exit", self.name)
                self._landmarker.close()
                return
            if self._latest.dropped:
                log.warning(
                    "%s: %d of %d frames dropped (processing was slower than the camera)",
                    self.name,
                    self._latest.dropped,
                    self._latest.produced,
                )
        self._capture.release()
        self._landmarker.close()


def open_camera(
    argument: str,
    *,
    pose_model: Path | str | None = None,
    camera: CameraPose | None = None,
    horizontal_fov: float | None = None,
    max_people: int = DEFAULT_MAX_PEOPLE,
    **_: object,
) -> OpenCvSource:
    try:
        device = int(argument or 0)
    except ValueError:
        raise InputError(f"camera:{argument}: expected a camera number, e.g. camera:0") from None
    return OpenCvSource(
        device, pose_model=pose_model, camera=camera, horizontal_fov=horizontal_fov, max_people=max_people
    )


def open_video(
    argument: str,
    *,
    pose_model: Path | str | None = None,
    camera: CameraPose | None = None,
    horizontal_fov: float | None = None,
    max_people: int = DEFAULT_MAX_PEOPLE,
    **_: object,
) -> OpenCvSource:
    """A video file (or a still image): frames at the file's rate, each shown at its own time; or,
    read live like a camera, a named pipe an encoder writes (e.g. y4m) or a network stream's URL."""
    path = Path(argument)
    if not argument or not (is_network_stream(argument) or path.is_file() or path.is_fifo()):
        raise InputError(f"video:{argument}: no such video file, pipe or stream URL")
    return OpenCvSource(
        argument, pose_model=pose_model, camera=camera, horizontal_fov=horizontal_fov, max_people=max_people
    )
