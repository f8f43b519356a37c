"""BVH clips placed as skeletons in the robot base frame: our keypoints found among a rig's joints.

The file format itself is read by `masquerade.bvh`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from masquerade.bvh import BvhClip
from masquerade.io import InputError
from masquerade.perception.skeleton import KEYPOINTS, Frame, Skeleton

# Our keypoints → BVH joint names to look for, first match wins; compared without case, separators
# and namespace prefixes (mixamorig:LeftArm). Covers the Bandai Namco, Mixamo, CMU and Daz rigs.
JOINT_NAMES: dict[str, tuple[str, ...]] = {
    "pelvis": ("Hips", "Pelvis", "Hip"),
    "neck": ("Neck", "Neck1"),
    "head": ("Head",),
    "nose": ("Nose",),
    "left_eye": ("LeftEye", "Eye_L"),
    "right_eye": ("RightEye", "Eye_R"),
    "left_shoulder": ("UpperArm_L", "LeftArm", "LeftUpArm", "lShldr"),
    "right_shoulder": ("UpperArm_R", "RightArm", "RightUpArm", "rShldr"),
    "left_elbow": ("LowerArm_L", "LeftForeArm", "LeftLowArm", "lForeArm"),
    "right_elbow": ("LowerArm_R", "RightForeArm", "RightLowArm", "rForeArm"),
    "left_wrist": ("Hand_L", "LeftHand", "lHand"),
    "right_wrist": ("Hand_R", "RightHand", "rHand"),
    "left_hip": ("UpperLeg_L", "LeftUpLeg", "LeftHip", "lThigh"),
    "right_hip": ("UpperLeg_R", "RightUpLeg", "RightHip", "rThigh"),
}

# Face points the rig lacks, in metres from the head joint in the head's (forward, left, up) axes:
# a typical adult face, eyes 3 cm above the head joint and the nose tip 2 cm in front of them.
FACE_GEOMETRY: dict[str, tuple[float, float, float]] = {
    "nose": (0.11, 0.0, -0.02),
    "left_eye": (0.09, 0.032, 0.03),
    "right_eye": (0.09, -0.032, 0.03),
    "left_ear": (0.0, 0.075, 0.01),
    "right_ear": (0.0, -0.075, 0.01),
}


# Where the fingers are, along the hand bone from the wrist (m): rigs end the hand anywhere.
HAND_LENGTH = 0.18


def _normal_name(name: str) -> str:
    return "".join(ch for ch in name.rpartition(":")[2].lower() if ch.isalnum())


def joint_map(clip: BvhClip, names: Mapping[str, str] | None = None) -> dict[str, int]:
    """Our keypoint (and 'head') → joint index; `names` overrides the table with exact joint names."""
    by_normal = {_normal_name(n): j for j, n in enumerate(clip.joint_names)}
    found: dict[str, int] = {}
    for keypoint, candidates in JOINT_NAMES.items():
        for candidate in candidates:
            if _normal_name(candidate) in by_normal:
                found[keypoint] = by_normal[_normal_name(candidate)]
                break
    for keypoint, joint in (names or {}).items():
        if keypoint not in JOINT_NAMES:
            raise InputError(f"{clip.path}: cannot map {keypoint!r}; keypoints are {', '.join(JOINT_NAMES)}")
        found[keypoint] = clip.index(joint)
    return found


def place_bvh(
    clip: BvhClip,
    *,
    distance: float = 2.0,
    heading: float = 0.0,
    facing: float = 0.0,
    person_id: str | None = None,
    names: Mapping[str, str] | None = None,
    scale: float = 0.01,
    up: str = "y",
) -> tuple[Frame, ...]:
    """The clip as skeleton frames in the robot base frame (t from 0 at the clip's frame time).

    The performer's floor point at frame 0 is put `distance` metres from the robot in direction
    `heading` (rad, REP-103: 0 ahead, positive left), turned to face the robot, then turned `facing`
    radians further (π/2: they show the robot their right side). Their forward direction is taken
    from the shoulders at frame 0 and the file's `up` axis; `scale` converts file units to metres.
    Nose, eyes and ears missing from the rig come from the head joint's orientation, assuming the
    face looks forward at frame 0.
    """
    joints = joint_map(clip, names)
    positions = clip.world_positions()
    upward = np.zeros(3)
    upward["xyz".index(up)] = 1.0
    left_joint, right_joint = joints.get("left_shoulder"), joints.get("right_shoulder")
    if left_joint is None or right_joint is None:
        left_joint, right_joint = joints.get("left_hip"), joints.get("right_hip")
    if left_joint is None or right_joint is None or "pelvis" not in joints:
        raise InputError(f"{clip.path}: needs a pelvis and left/right shoulders or hips to place the body")
    left = positions[0, left_joint] - positions[0, right_joint]
    left -= upward * (left @ upward)
    left /= np.linalg.norm(left)
    forward = np.cross(left, upward)
    to_body = np.stack([forward, left, upward])  # file axes → the performer's (forward, left, up)
    origin = positions[0, joints["pelvis"]] - upward * (positions[0, joints["pelvis"]] @ upward)

    yaw = heading + math.pi + facing
    cos, sin = math.cos(yaw), math.sin(yaw)
    to_robot = np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]]) @ to_body
    offset = np.array([distance * math.cos(heading), distance * math.sin(heading), 0.0])

    points = {k: positions[:, j] for k, j in joints.items() if k in KEYPOINTS}
    if "head" in joints:
        head = joints["head"]
        rotations = clip.world_rotations()[:, head]  # (F, 3, 3)
        # The face's axes in the head joint's own frame, from frame 0.
        local = rotations[0].T @ np.stack([forward, left, upward]).T  # columns: forward, left, up
        face_axes = rotations @ local  # (F, 3, 3), columns in file axes
        for name, geometry in FACE_GEOMETRY.items():
            if name not in points:
                points[name] = positions[:, head] + face_axes @ (np.asarray(geometry) / scale)
    rotations_all = clip.world_rotations()
    for side in ("left", "right"):
        wrist = joints.get(f"{side}_wrist")
        if wrist is None or f"{side}_hand" in points:
            continue
        children = [j for j, parent in enumerate(clip.parents) if parent == wrist]
        bone = clip.offsets[children[0]] if children else clip.end_sites[wrist]
        if bone is None or not np.linalg.norm(bone) > 0:
            continue
        along = np.asarray(bone) / np.linalg.norm(bone) * (HAND_LENGTH / scale)
        points[f"{side}_hand"] = positions[:, wrist] + rotations_all[:, wrist] @ along
    names_out = list(points)
    stacked = np.stack([points[n] for n in names_out], axis=1)  # (F, K, 3)
    placed = ((stacked - origin) * scale) @ to_robot.T + offset
    return tuple(
        Frame(i * clip.frame_time, (Skeleton.from_points(person_id, zip(names_out, placed[i], strict=True)),))
        for i in range(clip.n_frames)
    )
