"""`realsense`: an Intel RealSense's colour through MediaPipe, each landmark lifted by the aligned depth
(metric depth, and the camera's own intrinsics: nothing is guessed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from masquerade.perception.formats.camera import CameraPose, Intrinsics
from masquerade.perception.formats.mediapipe import from_image_landmarks, plausible
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import DEFAULT_MAX_PEOPLE, require
from masquerade.perception.sources.camera import PoseLandmarker


class RealSenseSource:
    """Live colour + depth (aligned to colour) at 640×480, 30 fps."""

    duration: float | None = None
    blocking = True  # `wait_for_frames` waits on the camera (up to 5 s), then the pose model runs

    def __init__(
        self,
        *,
        pose_model: Path | str | None = None,
        camera: CameraPose | None = None,
        max_people: int = DEFAULT_MAX_PEOPLE,
    ) -> None:
        rs = require("pyrealsense2", "realsense")
        self.frame_rate = 30.0
        self._pipeline = rs.pipeline()
        config = rs.config()
        config.enable_stream(rs.stream.color, 640, 480, rs.format.rgb8, 30)
        config.enable_stream(rs.stream.depth, 640, 480, rs.format.z16, 30)
        profile = self._pipeline.start(config)
        self._depth_scale = profile.get_device().first_depth_sensor().get_depth_scale()
        self._align = rs.align(rs.stream.color)
        color = profile.get_stream(rs.stream.color).as_video_stream_profile().get_intrinsics()
        self.intrinsics = Intrinsics(color.fx, color.fy, color.ppx, color.ppy, color.width, color.height)
        self._camera = camera or CameraPose()
        self._landmarker = PoseLandmarker(pose_model, max_people)

    def read(self, t: float) -> Frame | None:
        frames = self._align.process(self._pipeline.wait_for_frames())
        color, depth = frames.get_color_frame(), frames.get_depth_frame()
        if not color or not depth:
            return None
        rgb, depth_image = np.asanyarray(color.get_data()), np.asanyarray(depth.get_data())
        skeletons = tuple(
            from_image_landmarks(
                image, depth_image, self.intrinsics, camera=self._camera, depth_scale=self._depth_scale
            )
            for image, world in self._landmarker.detect(rgb, t)
            if plausible(image, world, self.intrinsics)
        )
        return Frame(t, tuple(s for s in skeletons if s.keypoints))

    def close(self) -> None:
        self._pipeline.stop()
        self._landmarker.close()


def open_realsense(
    argument: str,
    *,
    pose_model: Path | str | None = None,
    camera: CameraPose | None = None,
    max_people: int = DEFAULT_MAX_PEOPLE,
    **_: object,
) -> RealSenseSource:
    return RealSenseSource(pose_model=pose_model, camera=camera, max_people=max_people)
