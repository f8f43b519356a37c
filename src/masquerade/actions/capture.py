"""Motion capture (BVH) as a gesture in body terms, solved for any robot by the gestures' IK.

The person's skeleton is read in the units `actions.gestures` describes its motions in, measured on
the person: each hand relative to its shoulder (forward and up in the person's arm lengths, across in
half their shoulder widths from their midline), the head's gaze and the chest's lean, all in the
person's own base frame (their chest frame in the first frame, which stands for the rest pose) and
relative to their pelvis, so stepping or swaying on the spot does not move the hands. Low-pass
filtered and thinned to keyframes as the closed-form retargeting does, these become a `Gesture` that
`GestureSolver` solves like the hand-described motions: each robot's own arm length, joint axes and
limits decide how the captured motion looks on it, and the IK, the time scaling and the collision
clearing are the ones every IK motion gets.

A hand hanging at the person's side goes to the robot's own rest, not to where the person's hangs:
the robot's rest is inside its limits and clear of its body, where a hand hanging straight down at the
person's shoulder width may be inside the robot's base (TIAGo's). As the hand rises from hanging the
target blends, by height, into the person's hand position, which it reaches an arm length up.

The person's right hand plays the gesture's main hand and the left the other, so a two-armed robot
moves its arms as the person does; a one-armed robot plays the hand that moves more.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from masquerade.actions.clips import Clip
from masquerade.actions.gesture_ik import GestureSolver
from masquerade.actions.gestures import Body, Gesture, Hand, Key, measure_body
from masquerade.actions.retarget import chest_frames, keyframes_of, role_indices
from masquerade.actions.robot import RobotModel
from masquerade.bvh import BvhClip

HANG_TO_RAISED = 1.0  # arm lengths a hand rises from hanging before it goes where the person's goes
REACH = 0.9  # arm lengths from the shoulder a hand target goes at most


def _in_units(
    points: np.ndarray, shoulder: np.ndarray, midline: float, arm_length: float, width: float, side: str
) -> np.ndarray:
    """(..., 3) hand positions (forward, left, up) as the gestures' forward, across and up."""
    sign = 1.0 if side == "left" else -1.0
    offset = points - shoulder
    return np.stack(
        [
            offset[..., 0] / arm_length,
            sign * (points[..., 1] - midline) / (width / 2),
            offset[..., 2] / arm_length,
        ],
        axis=-1,
    )


def body_terms(bvh: BvhClip, path: Path) -> dict[str, np.ndarray]:
    """Per frame, in the gestures' units: `left` and `right` hands (F, 3: forward, across, up), and
    the change since the first frame of the `gaze` (F, 2: down, left, rad) and the `lean` (F,: rad
    forward)."""
    roles = role_indices(bvh.joint_names, path)
    world = bvh.world_positions()
    chest = chest_frames(world, roles)
    base = chest[0]  # columns: the person's forward, left and up at the start, in file axes
    # relative to the pelvis (the person stepping on the spot is no gesture), in the base frame
    positions = (world - world[:, roles["hips"]][:, None] + world[0, roles["hips"]]) @ base
    at_start = {role: positions[0, index] for role, index in roles.items()}
    arm_length = np.mean(
        [
            np.linalg.norm(at_start[f"{side}_forearm"] - at_start[f"{side}_upper_arm"])
            + np.linalg.norm(at_start[f"{side}_hand"] - at_start[f"{side}_forearm"])
            for side in ("left", "right")
        ]
    )
    shoulders = {side: at_start[f"{side}_upper_arm"] for side in ("left", "right")}
    width = abs(shoulders["left"][1] - shoulders["right"][1])
    midline = (shoulders["left"][1] + shoulders["right"][1]) / 2
    terms = {
        side: _in_units(positions[:, roles[f"{side}_hand"]], shoulder, midline, arm_length, width, side)
        for side, shoulder in shoulders.items()
    }
    # the gaze: where the head's turn since the first frame points the person's first forward
    head = bvh.world_rotations()[:, roles["head"]]
    turned = np.einsum("fij,kj->fik", head, head[0])
    facing = np.einsum("fij,j->fi", turned, base[:, 0]) @ base
    down = np.arctan2(-facing[:, 2], np.hypot(facing[:, 0], facing[:, 1]))
    terms["gaze"] = np.stack([down, np.arctan2(facing[:, 1], facing[:, 0])], axis=1)
    up = chest[:, :, 2] @ base
    terms["lean"] = np.arctan2(up[:, 0], up[:, 2])
    return terms


def rest_hands(robot: RobotModel, body: Body) -> dict[str, np.ndarray]:
    """Where each of the robot's hands is at its rest pose, in the gestures' units."""
    return {
        side: _in_units(
            body.front.T @ robot.link_pose(robot.rest_pose, robot.hands[side])[:3, 3],
            shoulder,
            body.midline,
            body.arm_length,
            body.shoulder_width,
            side,
        )
        for side, shoulder in body.shoulders.items()
    }


def hand_targets(person: np.ndarray, robot_rest: np.ndarray) -> np.ndarray:
    """(F, 3) targets for one robot hand from the person's (F, 3): a hanging hand hangs as the robot's
    does at rest, a raised one goes where the person's is, and in between they blend by height."""
    hanging = person[int(np.argmin(person[:, 2]))]
    raised = np.clip((person[:, 2] - hanging[2]) / HANG_TO_RAISED, 0.0, 1.0)[:, None]
    return person + (1.0 - raised) * (robot_rest - hanging)


def within_reach(targets: np.ndarray, body: Body, side: str) -> np.ndarray:
    """(F, 3) hand targets moved toward the robot's shoulder to at most `REACH` arm lengths from it:
    the person leaning while reaching out puts a hand further from where their shoulder was at rest
    than the robot's arm reaches, and the IK chasing an unreachable target swings the arm about."""
    sign = 1.0 if side == "left" else -1.0
    shoulder, half_width, length = body.shoulders[side], body.shoulder_width / 2, body.arm_length
    offsets = np.column_stack(
        [
            targets[:, 0] * length,
            body.midline + sign * targets[:, 1] * half_width - shoulder[1],
            targets[:, 2] * length,
        ]
    )
    distance = np.linalg.norm(offsets, axis=1, keepdims=True)
    offsets *= np.minimum(1.0, REACH * length / np.maximum(distance, 1e-9))
    return _in_units(offsets + shoulder, shoulder, body.midline, length, body.shoulder_width, side)


def captured_gesture(bvh: BvhClip, path: Path, robot: RobotModel, name: str) -> Gesture:
    """The capture as a gesture for this robot: a keyframe at each thinned frame, every target given."""
    terms = body_terms(bvh, path)
    body = measure_body(robot)
    rest = rest_hands(robot, body)
    sides = ["right", "left"]
    if len(rest) == 1 and np.ptp(terms["left"], axis=0).sum() > np.ptp(terms["right"], axis=0).sum():
        sides.reverse()
    # the robot's main hand is its right when it has one, as in the gestures
    robot_sides = sorted(rest, reverse=True)
    hands = [
        within_reach(hand_targets(terms[person], rest[own]), body, own)
        for person, own in zip(sides, robot_sides, strict=False)
    ]
    columns = np.column_stack([terms["gaze"], terms["lean"], *hands])
    keep, rows = keyframes_of(columns, bvh.frame_rate)

    def hand(values: np.ndarray) -> Hand | None:
        if len(values) == 0:
            return None
        forward, across, up = (float(v) for v in values)
        return Hand(forward, across, up)

    keys = tuple(
        Key(
            float(t),
            gaze=(float(row[0]), float(row[1])),
            lean=float(row[2]),
            main=hand(row[3:6]),
            other=hand(row[6:9]),
        )
        for t, row in zip(keep * bvh.frame_time, rows, strict=True)
    )
    return Gesture(name, keys, description=f"captured in {path.name}")


def retarget_by_ik(bvh: BvhClip, path: Path, robot: RobotModel, name: str) -> Clip:
    """The capture solved for any robot by the gestures' IK."""
    clip = GestureSolver(robot).solve(captured_gesture(bvh, path, robot, name))
    return dataclasses.replace(clip, source=f"retargeted from {path.name} by IK")
