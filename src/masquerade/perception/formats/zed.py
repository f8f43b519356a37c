"""ZED SDK body tracking (BODY_18, BODY_34, BODY_38) → `Skeleton` in the robot base frame.

Keypoint orders are those of the SDK's `BODY_18_PARTS`, `BODY_34_PARTS` and `BODY_38_PARTS`. The
SDK reports points in the coordinate system and unit chosen in `InitParameters`; both are given here,
together with the camera's pose on the robot, so any set-up lands in REP-103 metres.
"""

from __future__ import annotations

import numpy as np

from masquerade.perception.formats.camera import CameraPose
from masquerade.perception.skeleton import KEYPOINTS, Skeleton

BODY_18 = (
    "nose", "neck", "right_shoulder", "right_elbow", "right_wrist", "left_shoulder", "left_elbow", "left_wrist",
    "right_hip", "right_knee", "right_ankle", "left_hip", "left_knee", "left_ankle",
    "right_eye", "left_eye", "right_ear", "left_ear",
)  # fmt: skip
BODY_34 = (
    "pelvis", "naval_spine", "chest_spine", "neck", "left_clavicle", "left_shoulder", "left_elbow", "left_wrist",
    "left_hand", "left_handtip", "left_thumb", "right_clavicle", "right_shoulder", "right_elbow", "right_wrist",
    "right_hand", "right_handtip", "right_thumb", "left_hip", "left_knee", "left_ankle", "left_foot",
    "right_hip", "right_knee", "right_ankle", "right_foot", "head", "nose", "left_eye", "left_ear",
    "right_eye", "right_ear", "left_heel", "right_heel",
)  # fmt: skip
BODY_38 = (
    "pelvis", "spine_1", "spine_2", "spine_3", "neck", "nose", "left_eye", "right_eye", "left_ear", "right_ear",
    "left_clavicle", "right_clavicle", "left_shoulder", "right_shoulder", "left_elbow", "right_elbow",
    "left_wrist", "right_wrist", "left_hip", "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle",
    "left_big_toe", "right_big_toe", "left_small_toe", "right_small_toe", "left_heel", "right_heel",
    "left_hand_thumb_4", "right_hand_thumb_4", "left_hand_index_1", "right_hand_index_1",
    "left_hand_middle_4", "right_hand_middle_4", "left_hand_pinky_1", "right_hand_pinky_1",
)  # fmt: skip
BODY_FORMATS = {"BODY_18": BODY_18, "BODY_34": BODY_34, "BODY_38": BODY_38}

# sl.COORDINATE_SYSTEM → rotation into a REP-103 camera link (x forward, y left, z up).
COORDINATE_SYSTEMS = {
    "IMAGE": np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]]),  # x right, y down, z forward
    "LEFT_HANDED_Y_UP": np.array([[0, 0, 1], [-1, 0, 0], [0, 1, 0]]),  # x right, y up, z forward
    "RIGHT_HANDED_Y_UP": np.array([[0, 0, -1], [-1, 0, 0], [0, 1, 0]]),  # x right, y up, z backward
    "RIGHT_HANDED_Z_UP": np.array([[0, 1, 0], [-1, 0, 0], [0, 0, 1]]),  # x right, y forward, z up
    "LEFT_HANDED_Z_UP": np.array([[1, 0, 0], [0, -1, 0], [0, 0, 1]]),  # x forward, y right, z up
    "RIGHT_HANDED_Z_UP_X_FWD": np.eye(3),  # x forward, y left, z up (ROS)
}
# Renamed to ours: the fingertips stand for `left_hand` / `right_hand` (BODY_34's hand centre steps aside).
_RENAMES = {
    "left_hand": "left_hand_centre",
    "right_hand": "right_hand_centre",
    "left_handtip": "left_hand",
    "right_handtip": "right_hand",
    "left_hand_middle_4": "left_hand",
    "right_hand_middle_4": "right_hand",
}
UNITS = {"MILLIMETER": 0.001, "CENTIMETER": 0.01, "METER": 1.0, "INCH": 0.0254, "FOOT": 0.3048}


def from_zed(
    keypoints: np.ndarray,
    body_format: str = "BODY_38",
    *,
    coordinate_system: str = "RIGHT_HANDED_Y_UP",
    unit: str = "METER",
    camera: CameraPose | None = None,
    person_id: str | None = None,
    confidences: np.ndarray | None = None,
    min_confidence: float = 0.0,
) -> Skeleton:
    """One body's `keypoint` array (N, 3) in the camera's frame → robot base frame.

    The ZED marks unseen keypoints with NaN; they are left out, as are those below `min_confidence`
    (the SDK's keypoint_confidence, 0-100) when `confidences` is given.
    """
    if body_format not in BODY_FORMATS:
        raise ValueError(f"unknown ZED body format {body_format!r}; one of {', '.join(BODY_FORMATS)}")
    if coordinate_system not in COORDINATE_SYSTEMS:
        raise ValueError(
            f"unknown coordinate system {coordinate_system!r}; one of {', '.join(COORDINATE_SYSTEMS)}"
        )
    names = BODY_FORMATS[body_format]
    points = np.asarray(keypoints, dtype=float).reshape(-1, 3)
    if len(points) != len(names):
        raise ValueError(f"{body_format} has {len(names)} keypoints, got {len(points)}")
    link = points * UNITS[unit] @ COORDINATE_SYSTEMS[coordinate_system].T
    base = (camera or CameraPose()).link_to_base(link)
    keep = np.ones(len(names), bool) if confidences is None else np.asarray(confidences) >= min_confidence
    index = {_RENAMES.get(name, name): i for i, name in enumerate(names)}
    pairs = [(name, base[index[name]]) for name in KEYPOINTS if name in index and keep[index[name]]]
    if "pelvis" not in index and keep[index["left_hip"]] and keep[index["right_hip"]]:
        pairs.append(("pelvis", (base[index["left_hip"]] + base[index["right_hip"]]) / 2))
    return Skeleton.from_points(person_id, pairs)
