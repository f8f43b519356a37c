"""`zed`: a Stereolabs ZED camera's own body tracking (BODY_38, with track ids), through pyzed."""

from __future__ import annotations

from masquerade.io import InputError
from masquerade.perception.formats.camera import CameraPose
from masquerade.perception.formats.zed import from_zed
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import require


class ZedSource:
    """Live bodies from the ZED SDK, asked for in ROS axes and metres; `argument` may be an .svo file."""

    blocking = True  # `grab` waits on the camera and its body tracker

    def __init__(
        self, svo: str = "", *, camera: CameraPose | None = None, min_confidence: float = 40.0
    ) -> None:
        pyzed = require("pyzed.sl", "zed")
        self._sl = sl = pyzed
        init = sl.InitParameters()
        init.coordinate_system = sl.COORDINATE_SYSTEM.RIGHT_HANDED_Z_UP_X_FWD
        init.coordinate_units = sl.UNIT.METER
        init.depth_mode = sl.DEPTH_MODE.NEURAL
        if svo:
            init.set_from_svo_file(svo)
        self._zed = sl.Camera()
        if self._zed.open(init) != sl.ERROR_CODE.SUCCESS:
            raise InputError(f"cannot open the ZED camera{' file ' + svo if svo else ''}")
        self._zed.enable_positional_tracking(sl.PositionalTrackingParameters())
        body = sl.BodyTrackingParameters()
        body.enable_tracking = True
        body.body_format = sl.BODY_FORMAT.BODY_38
        self._zed.enable_body_tracking(body)
        self._runtime = sl.BodyTrackingRuntimeParameters()
        self._runtime.detection_confidence_threshold = min_confidence
        self._bodies = sl.Bodies()
        self._camera = camera or CameraPose()
        self.frame_rate = float(self._zed.get_camera_information().camera_configuration.fps)
        self.duration: float | None = None

    def read(self, t: float) -> Frame | None:
        if self._zed.grab() != self._sl.ERROR_CODE.SUCCESS:
            return None
        self._zed.retrieve_bodies(self._bodies, self._runtime)
        skeletons = tuple(
            from_zed(
                body.keypoint,
                "BODY_38",
                coordinate_system="RIGHT_HANDED_Z_UP_X_FWD",
                camera=self._camera,
                person_id=str(body.id),
                confidences=body.keypoint_confidence,
                min_confidence=1.0,
            )
            for body in self._bodies.body_list
        )
        return Frame(t, tuple(s for s in skeletons if s.keypoints))

    def close(self) -> None:
        self._zed.disable_body_tracking()
        self._zed.close()


def open_zed(
    argument: str, *, camera: CameraPose | None = None, min_confidence: float = 40.0, **_: object
) -> ZedSource:
    """`zed` (the live camera) or `zed:FILE.svo`; the ZED runs its own body tracker (no --pose-model)."""
    return ZedSource(argument, camera=camera, min_confidence=min_confidence)
