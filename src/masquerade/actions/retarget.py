"""Retargeting human motion capture (BVH) onto any robot's joints.

A joint mapping, solved in closed form: the person's chest frame comes from the skeleton itself
(up from hips to neck, left from right to left shoulder), so any BVH axes and units work. The
chest's forward lean and turn give the waist pitch and yaw; the head's rotation in the chest frame
gives pan and tilt; each arm's upper-arm and forearm directions in the chest frame give the
shoulder pitch, roll, yaw and elbow of a spherical shoulder with a hinge elbow (the default robot's
arm), choosing of the two shoulder solutions the one inside the limits and nearest the last frame.
This closed form is exact for that arm, so it needs no iterative IK and cannot fail to converge.
The result is low-pass filtered, thinned to keyframes, clamped inside the joint limits, time-scaled
to the velocity, acceleration and jerk limits, and any arm that touches the body is lifted clear.

The closed form needs the default robot's joints (names and sign conventions, see its URDF); any
other robot is retargeted through the gestures' IK instead (`actions.capture`: where the hands, the
gaze and the lean go, in body terms, solved by pink like the hand-described motions). Both work on
the default robot (its bow and wave checks pass either way, at similar time scales), but the closed
form stays there: it copies the person's whole arm pose in the chest frame exactly, where the IK only
places the hands in the base frame (on the Bandai Namco bow the IK's hands are a median 21-26 cm
from the closed form's, the bowing arms hanging from the rest shoulders rather than the leaning chest).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy.signal import butter, filtfilt

from masquerade.actions.clips import Clip
from masquerade.actions.library import Repair, lift_arms_clear
from masquerade.actions.robot import RobotModel
from masquerade.bvh import BvhClip, read_bvh
from masquerade.io import InputError

# BVH joint names of the skeletons we know, by role.
ALIASES = {
    "hips": ("Hips", "hip", "pelvis", "Pelvis"),
    "neck": ("Neck", "neck", "Neck1"),
    "head": ("Head", "head"),
    "left_upper_arm": ("UpperArm_L", "LeftArm", "LeftUpArm", "lShldr", "upperarm_l"),
    "left_forearm": ("LowerArm_L", "LeftForeArm", "LeftLowArm", "lForeArm", "lowerarm_l"),
    "left_hand": ("Hand_L", "LeftHand", "lHand", "hand_l"),
    "right_upper_arm": ("UpperArm_R", "RightArm", "RightUpArm", "rShldr", "upperarm_r"),
    "right_forearm": ("LowerArm_R", "RightForeArm", "RightLowArm", "rForeArm", "lowerarm_r"),
    "right_hand": ("Hand_R", "RightHand", "rHand", "hand_r"),
}
CUTOFF_HZ = 2.0  # human gestures live below this; mocap jitter above it
KEYFRAME_RATE = 5.0  # keyframes per second kept from the filtered motion
LIMIT_MARGIN = 0.05  # rad kept free inside every joint limit (the curve between keyframes may bulge)
ARM_JOINTS = ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow")
ARMS = tuple(f"{side}_{joint}" for side in ("left", "right") for joint in ARM_JOINTS)
CLOSED_FORM_JOINTS = ("waist_pitch", "waist_yaw", "head_pan", "head_tilt", *ARMS)
TWIST_FADE = (0.3, 0.8)  # rad of elbow bend: below, the upper-arm twist is ill-defined and fades to 0


def _unit(vectors: np.ndarray) -> np.ndarray:
    return vectors / np.linalg.norm(vectors, axis=-1, keepdims=True)


def role_indices(joint_names: tuple[str, ...], path: Path) -> dict[str, int]:
    found = {}
    for role, names in ALIASES.items():
        match = next((joint_names.index(n) for n in names if n in joint_names), None)
        if match is None:
            raise InputError(
                f"{path}: no joint for the {role.replace('_', ' ')} (looked for {', '.join(names)})"
            )
        found[role] = match
    return found


def chest_frames(positions: np.ndarray, roles: dict[str, int]) -> np.ndarray:
    """(F, 3, 3) rotations whose columns are the person's forward, left and up in file axes."""
    up = _unit(positions[:, roles["neck"]] - positions[:, roles["hips"]])
    left = positions[:, roles["left_upper_arm"]] - positions[:, roles["right_upper_arm"]]
    left = _unit(left - np.sum(left * up, axis=1, keepdims=True) * up)
    forward = np.cross(left, up)
    return np.stack([forward, left, up], axis=2)


def keyframes_of(values: np.ndarray, rate: float) -> tuple[np.ndarray, np.ndarray]:
    """The frames kept as keyframes (indices, the last one included) and the (F, N) per-frame values
    there, low-pass filtered."""
    frames = len(values)
    b, a = butter(2, CUTOFF_HZ / (rate / 2))
    smooth = filtfilt(b, a, values, axis=0) if frames > 3 * max(len(a), len(b)) else values
    step = max(1, round(rate / KEYFRAME_RATE))
    keep = np.unique(np.r_[np.arange(0, frames, step), frames - 1])
    return keep, smooth[keep]


def _rx(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def arm_angles(upper: np.ndarray, fore: np.ndarray, lower: np.ndarray, high: np.ndarray) -> np.ndarray:
    """(F, 4) shoulder pitch, roll, yaw and elbow for a left arm from unit upper-arm and forearm
    directions (F, 3) in the chest frame. The arm hangs along -z at zero; pitch turns about -y
    (forward), roll about x (out), yaw about the upper arm (out), the elbow about -y (bend)."""
    angles = np.zeros((len(upper), 4))
    previous = np.zeros(4)
    for f, (u, d) in enumerate(zip(upper, fore, strict=True)):
        roll = math.asin(max(-1.0, min(1.0, u[1])))
        pitch = math.atan2(u[0], -u[2])
        elbow = math.acos(max(-1.0, min(1.0, float(u @ d))))
        # a nearly straight arm hardly shows its twist: fade it out rather than follow the noise
        weight = min(max((elbow - TWIST_FADE[0]) / (TWIST_FADE[1] - TWIST_FADE[0]), 0.0), 1.0)
        candidates = []
        for p, r in ((pitch, roll), (pitch + math.pi, math.pi - roll), (pitch - math.pi, math.pi - roll)):
            local = (_ry(-p) @ _rx(r)).T @ d
            solution = np.array([p, r, weight * math.atan2(local[1], local[0]), elbow])
            # distance outside the limits first, then distance to the last frame
            outside = float(np.sum(np.maximum(0.0, lower - solution) + np.maximum(0.0, solution - high)))
            candidates.append((outside, float(np.sum(np.abs(solution - previous))), solution))
        previous = np.clip(min(candidates, key=lambda c: c[:2])[2], lower, high)
        angles[f] = previous
    return angles


def retarget_bvh(path: Path, robot: RobotModel, name: str) -> tuple[Clip, list[Repair]]:
    """A clip for `robot` from a BVH file, and the collision repairs it needed: in closed form on a
    robot with the default robot's joints, by the gestures' IK (`actions.capture`) on any other."""
    from masquerade.actions.capture import retarget_by_ik  # which builds on this module's skeleton

    path = Path(path)
    bvh = read_bvh(path)
    roles = role_indices(bvh.joint_names, path)
    if len(bvh.motion) < 2:
        raise InputError(f"{path}: one frame of motion, a pose: a clip is made from two frames or more")
    if set(CLOSED_FORM_JOINTS) <= set(robot.joint_names):
        clip = closed_form(bvh, roles, path, robot, name)
    else:
        clip = retarget_by_ik(bvh, path, robot, name)
    return lift_arms_clear(robot, clip, index=-1)


def closed_form(bvh: BvhClip, roles: dict[str, int], path: Path, robot: RobotModel, name: str) -> Clip:
    """The joint mapping of the module docstring, for a robot with the default robot's joints."""
    positions = bvh.world_positions()
    chest = chest_frames(positions, roles)
    start = chest[0]
    names = robot.joint_names
    frames = np.tile(robot.rest_pose, (bvh.n_frames, 1))

    def put(joint: str, values: np.ndarray) -> None:
        frames[:, names.index(joint)] = values

    # waist: the chest's up and forward in the person's starting frame, relative to the first frame
    up = np.einsum("ij,fi->fj", start, chest[:, :, 2])
    forward = np.einsum("ij,fi->fj", start, chest[:, :, 0])
    lean = np.arctan2(up[:, 0], up[:, 2])
    put("waist_pitch", lean - lean[0])
    turn = np.unwrap(np.arctan2(forward[:, 1], forward[:, 0]))
    put("waist_yaw", turn - turn[0])
    # head: its rotation in the chest frame since the first frame, read off its forward axis
    head = bvh.world_rotations()[:, roles["head"]]
    in_chest = np.einsum("fji,fjk->fik", chest, head)
    change = np.einsum("fij,kj->fik", in_chest, in_chest[0])
    facing = change[:, :, 0]
    put("head_pan", np.arctan2(facing[:, 1], facing[:, 0]))
    put("head_tilt", np.arctan2(-facing[:, 2], np.hypot(facing[:, 0], facing[:, 1])))
    # arms, the right one mirrored onto the left's conventions
    for side, mirror in (("left", 1.0), ("right", -1.0)):
        joints = [joint for joint in ARMS if joint.startswith(side)]
        shoulder, elbow, wrist = (
            positions[:, roles[f"{side}_{part}"]] for part in ("upper_arm", "forearm", "hand")
        )
        upper = np.einsum("fji,fj->fi", chest, _unit(elbow - shoulder))
        fore = np.einsum("fji,fj->fi", chest, _unit(wrist - elbow))
        upper[:, 1] *= mirror
        fore[:, 1] *= mirror
        columns = [names.index(j) for j in joints]
        angles = arm_angles(upper, fore, robot.lower[columns], robot.upper[columns])
        for column, values in zip(columns, angles.T, strict=True):
            frames[:, column] = values

    keep, rows = keyframes_of(frames, bvh.frame_rate)
    keyframes = np.clip(rows, robot.lower + LIMIT_MARGIN, robot.upper - LIMIT_MARGIN)
    source = f"retargeted from {path.name}"
    return Clip.fit(name, keep * bvh.frame_time, keyframes, robot, loop=False, source=source)
