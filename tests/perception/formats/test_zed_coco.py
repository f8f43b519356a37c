from __future__ import annotations

import math

import numpy as np
import pytest

from masquerade.perception.formats.camera import CameraPose, Intrinsics
from masquerade.perception.formats.coco import COCO_17, from_coco
from masquerade.perception.formats.zed import BODY_FORMATS, from_zed


def test_body_formats_have_the_sdk_sizes_and_anchors() -> None:
    assert [len(BODY_FORMATS[f]) for f in ("BODY_18", "BODY_34", "BODY_38")] == [18, 34, 38]
    assert BODY_FORMATS["BODY_18"][:2] == ("nose", "neck")
    assert BODY_FORMATS["BODY_34"][27] == "nose" and BODY_FORMATS["BODY_38"][5] == "nose"


@pytest.mark.parametrize(
    ("system", "to_system"),
    [
        ("RIGHT_HANDED_Y_UP", lambda x, y, z: (-y, z, -x)),  # x right, y up, z back
        ("IMAGE", lambda x, y, z: (-y, -z, x)),
        ("RIGHT_HANDED_Z_UP", lambda x, y, z: (-y, x, z)),
        ("LEFT_HANDED_Z_UP", lambda x, y, z: (x, -y, z)),
        ("RIGHT_HANDED_Z_UP_X_FWD", lambda x, y, z: (x, y, z)),
    ],
)
def test_coordinate_systems_and_camera_pose_give_rep103(system: str, to_system) -> None:
    # A nose 2 m ahead, 0.5 m to the left and 0.3 m above a camera mounted at 1.2 m, pitched 0.
    names = BODY_FORMATS["BODY_34"]
    points = np.full((34, 3), np.nan)
    points[names.index("nose")] = to_system(2.0, 0.5, 0.3)
    points[names.index("left_hip")] = to_system(2.0, 0.6, -0.6)
    skeleton = from_zed(points * 1000, "BODY_34", coordinate_system=system, unit="MILLIMETER")
    assert skeleton.keypoints["nose"] == pytest.approx((2.0, 0.5, 1.5))
    assert set(skeleton.keypoints) == {"nose", "left_hip"}  # NaN keypoints are absent


def test_camera_yaw_turns_the_person() -> None:
    names = BODY_FORMATS["BODY_18"]
    points = np.full((18, 3), np.nan)
    points[names.index("nose")] = (2.0, 0.0, 0.0)
    camera = CameraPose(position=(0.1, 0.0, 1.0), rpy=(0.0, 0.0, math.pi / 2))
    skeleton = from_zed(points, "BODY_18", coordinate_system="RIGHT_HANDED_Z_UP_X_FWD", camera=camera)
    assert skeleton.keypoints["nose"] == pytest.approx((0.1, 2.0, 1.0))


def test_coco_with_depth_image_and_scores() -> None:
    k = Intrinsics(500, 500, 320, 240, 640, 480)
    keypoints = np.zeros((17, 3))
    keypoints[:, :2] = (320, 240)
    keypoints[:, 2] = 0.9
    keypoints[COCO_17.index("nose")] = (320, 140, 0.9)
    keypoints[COCO_17.index("left_knee")] = (320, 300, 0.1)
    depth = np.full((480, 640), 2000, dtype=np.uint16)
    skeleton = from_coco(keypoints, k, depth=depth, depth_scale=0.001)
    nose = skeleton.keypoints["nose"]
    assert nose == pytest.approx((2.0, 0.0, 1.2 + 100 / 500 * 2.0))
    assert "pelvis" in skeleton.keypoints and "left_knee" not in skeleton.keypoints
