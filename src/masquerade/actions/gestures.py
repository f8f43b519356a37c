"""The 13 motions in body terms, solved for any robot by inverse kinematics.

Each motion is described once, as keyframes of where the hands go, where the head looks and how far
the torso leans, and when. Hand targets are relative to the robot's own body: `forward` and `up` in
arm lengths from the shoulder (or from the chest's front level with it, or from the head), `across`
in half shoulder widths from the body's midline towards the hand's own side (1: in line with its
shoulder, 0: on the midline, below 0: across it). The gaze is (down, left) in radians from the
head's rest orientation, in the base frame; the lean turns the torso forward from its rest. `main`
is the right hand when the robot has one, `other` the opposite hand; a robot with one arm makes the
main hand's part of every motion.

`actions.gesture_ik` solves them for a robot.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from masquerade.actions.robot import RobotModel
from masquerade.actions.urdf import AT_ONE_PLACE

Anchor = Literal["shoulder", "chest", "head"]
PERSON_CHEST = 0.15  # arm lengths: how far a person's chest reaches ahead of the shoulder joints
ARM_JOINTS = 4  # joints IK moves in an arm without an elbow (`shoulder_to_elbow`): shoulder (3), one more
ELBOW_PLACES = (0.25, 0.75)  # shares of the way from the shoulder to the hand an elbow may lie at
ACROSS = 0.5  # most cosine between an elbow's axis and the arm


@dataclass(frozen=True)
class Hand:
    """Where a hand goes (see the module docstring for the units)."""

    forward: float
    across: float
    up: float
    anchor: Anchor = "shoulder"


@dataclass(frozen=True)
class Key:
    """One keyframe: `None` keeps the previous target, `REST` releases it (the joints go back to rest)."""

    t: float
    main: Hand | Literal["rest"] | None = None
    other: Hand | Literal["rest"] | None = None
    gaze: tuple[float, float] | Literal["rest"] | None = None
    lean: float | Literal["rest"] | None = None
    rest: bool = False  # the whole robot at its rest pose


@dataclass(frozen=True)
class Gesture:
    name: str
    keys: tuple[Key, ...]
    loop_duration: float | None = None  # loops only: when the motion is back at its first keyframe
    description: str = ""


REST = "rest"


def _swings(t0: float, period: float, count: int, hand: str, a: Hand, b: Hand, **extra: Any) -> list[Key]:
    """`count` half-swings of one hand between two targets, one every `period` s from t0."""
    targets: list[dict[str, Any]] = [{hand: a, **extra}, {hand: b, **extra}]
    return [Key(t0 + i * period, **targets[i % 2]) for i in range(count)]


def _both(t: float, hand: Hand, **extra: Any) -> Key:
    """A keyframe sending both hands to mirrored targets."""
    return Key(t, main=hand, other=hand, **extra)


GESTURES: tuple[Gesture, ...] = (
    Gesture(
        "small_bow",
        (Key(0.0, rest=True), Key(1.0, lean=0.35, gaze=(0.65, 0.0)), Key(1.6), Key(2.7, rest=True)),
        description="the torso bends forward, the eyes drop, a breath at the bottom, upright again",
    ),
    Gesture(
        "wave_hand_big",
        (
            Key(0.0, rest=True),
            Key(1.2, main=Hand(0.15, 1.3, 0.85), gaze=(-0.1, 0.0)),
            *_swings(1.7, 0.5, 6, "main", Hand(0.15, 2.0, 0.75), Hand(0.15, 0.6, 0.85)),
            Key(5.0, rest=True),
        ),
        description="the main hand shoots up high and swings wide, side to side",
    ),
    Gesture(
        "wave_hand_small",
        (
            Key(0.0, rest=True),
            Key(1.0, main=Hand(0.4, 0.9, 0.05), gaze=(0.1, 0.0)),
            *_swings(1.45, 0.45, 5, "main", Hand(0.4, 1.35, 0.1), Hand(0.4, 0.5, 0.05)),
            Key(4.3, rest=True),
        ),
        description="the main hand comes up in front of the chest and sways side to side",
    ),
    Gesture(
        "push_away",
        (
            Key(0.0, rest=True),
            _both(0.9, Hand(0.8, 0.75, 0.0), lean=-0.1),
            _both(1.4, Hand(0.45, 0.75, -0.05)),
            _both(1.9, Hand(0.85, 0.75, 0.0)),
            Key(2.6),
            Key(3.8, rest=True),
        ),
        description="both palms push forward twice, the body leaning back",
    ),
    Gesture(
        "cross_arms",
        (
            Key(0.0, rest=True),
            Key(
                1.2,
                main=Hand(0.2, -0.2, -0.3, "chest"),
                other=Hand(0.15, -0.2, -0.5, "chest"),
                gaze=(-0.15, 0.0),
            ),
            Key(3.5),
            Key(4.8, rest=True),
        ),
        # the chin up, not the head turned aside: a robot whose head turns only with its waist would
        # turn its chest away from the folded arms
        description="the forearms fold across the chest, one above the other, the chin up",
    ),
    Gesture(
        "hide_away",
        (
            Key(0.0, rest=True),
            _both(1.0, Hand(0.35, 0.4, -0.05, "head"), lean=-0.15, gaze=(0.2, 0.35)),
            Key(2.0),
            Key(2.4, main=Hand(0.35, 1.0, -0.05, "head")),
            Key(2.9, main=Hand(0.35, 0.4, -0.05, "head")),
            Key(3.6),
            Key(4.6, rest=True),
        ),
        description="lean back, turn the head away and cover the face with both hands, peek once",
    ),
    Gesture(
        "cry",
        (
            Key(0.0, rest=True),
            _both(1.0, Hand(0.35, 0.35, -0.2, "head"), lean=0.12, gaze=(0.4, 0.0)),
            *(
                _both(1.4 + 0.3 * i, Hand(0.35, 0.35, -0.2 + (0.05 if i % 2 == 0 else 0.0), "head"))
                for i in range(6)
            ),
            Key(4.2, rest=True),
        ),
        description="both hands come up to the face, the head drops, the shoulders shake",
    ),
    Gesture(
        "look_around",
        (
            Key(0.0, rest=True),
            Key(1.6, gaze=(0.0, 0.6)),
            Key(2.4, gaze=(-0.15, 0.45)),
            Key(4.2, gaze=(0.1, -0.6)),
            Key(5.6, gaze=(0.0, 0.0)),
        ),
        loop_duration=6.4,
        description="the head sweeps the room from side to side, with a glance up and down",
    ),
    Gesture(
        "read_book",
        (
            _both(0.0, Hand(0.45, 0.4, -0.3), gaze=(0.55, 0.12)),
            Key(1.8, gaze=(0.6, -0.12)),
            Key(2.4, gaze=(0.55, 0.12)),
            Key(4.2, gaze=(0.6, -0.12)),
        ),
        loop_duration=4.8,
        description="an imaginary book held in both hands in front, the eyes down following the lines",
    ),
    Gesture(
        "attract_closer",
        (
            Key(0.0, rest=True),
            *_swings(1.0, 0.55, 5, "main", Hand(0.75, 0.8, 0.0), Hand(0.3, 0.8, 0.15)),
            Key(4.4, rest=True),
        ),
        description="the main hand reaches toward the person and curls back, to and fro: come here",
    ),
    Gesture(
        "teasing",
        (
            Key(0.0, rest=True),
            _both(1.0, Hand(0.05, 1.05, 0.1, "head")),
            *(
                _both(
                    1.4 + 0.35 * i,
                    Hand(0.05 + (0.12 if i % 2 == 0 else 0.0), 1.05, 0.1, "head"),
                    gaze=(0.0, 0.15 if i % 2 == 0 else -0.15),
                )
                for i in range(6)
            ),
            Key(4.6, rest=True),
        ),
        description="the hands go up beside the head like donkey ears and wiggle, the head bobs",
    ),
    Gesture(
        "yawn",
        (
            Key(0.0, rest=True),
            _both(1.5, Hand(0.1, 1.2, 0.9), gaze=(-0.35, 0.0), lean=-0.05),
            Key(3.0),
            Key(4.8, rest=True),
        ),
        description="both arms stretch high overhead, the head tips back, then they sag",
    ),
    Gesture(
        "standstill",
        (Key(0.0, rest=True), Key(1.5, lean=0.015), Key(3.0, lean=0.0)),
        loop_duration=3.5,
        description="standing calm: only breathing, the chest rising a little",
    ),
)


def gesture(name: str) -> Gesture | None:
    return next((g for g in GESTURES if g.name == name), None)


@dataclass(frozen=True)
class Body:
    """The robot's body measured at its rest pose, in its front frame (the base frame turned by the
    config's `front`, so x is where the body faces): what the targets scale by."""

    shoulders: Mapping[Any, np.ndarray]  # by side
    arm_length: float
    shoulder_width: float
    midline: float  # y of the body's midline
    head: np.ndarray
    chest: float  # m: how far the torso's front reaches ahead of the shoulders, at least a person's
    front: np.ndarray  # 3×3: front frame → base frame


def arm_chain(robot: RobotModel, hand: str) -> list[str]:
    """The moved joints from the torso (or the root) down to a hand link, top first."""
    parent_joint = {j.child: j for j in robot.urdf.robot.joints}
    chain = []
    link = hand
    while link in parent_joint and link != robot.torso:
        joint = parent_joint[link]
        if joint.name in robot.joint_names and joint.name != robot.heading_joint:
            chain.append(joint.name)
        link = joint.parent
    return chain[::-1]


def _arm_points(robot: RobotModel) -> tuple[dict[Any, list[np.ndarray]], int]:
    """Each arm's joint places down to its hand at rest, in the front frame, and where the two arms
    part (their shoulders)."""
    front = rotation(0.0, robot.config.front)

    def at(link: str) -> np.ndarray:
        return front.T @ robot.link_pose(robot.rest_pose, link)[:3, 3]

    arms = {}
    for side, hand in robot.hands.items():
        chain = arm_chain(robot, hand)
        if chain:
            arms[side] = [*(at(robot.urdf.joint_map[j].child) for j in chain), at(hand)]
    return arms, _parting(list(arms.values()))


def shoulder_to_elbow(robot: RobotModel, hand: str) -> list[str]:
    """The arm joints IK moves to place a hand, top first, down to the elbow; the joints below are the
    wrist. The elbow is the revolute joint turning about an axis across the arm (from the shoulder to
    the hand at rest) nearest half way down it: counting joints fails where a clavicle or a girdle
    comes first (ARMAR-6 and ARMAR-4 had no elbow among their first four) or an upper-arm roll lies
    half way down (Centauro's). An arm with no such joint (a telescoping one) moves its first
    ARM_JOINTS."""
    chain = arm_chain(robot, hand)
    arms, parted = _arm_points(robot)
    points = next((arms[s] for s, link in robot.hands.items() if link == hand and s in arms), [])
    if len(points) < parted + 2:
        return chain[:ARM_JOINTS]
    front = rotation(0.0, robot.config.front)
    down = np.concatenate([[0.0], np.cumsum([np.linalg.norm(b - a) for a, b in itertools.pairwise(points)])])
    down = (down - down[parted]) / max(float(down[-1] - down[parted]), 1e-9)  # 0 at the shoulder, 1: hand
    arm = points[-1] - points[parted]  # an elbow's axis is across it, an upper-arm roll's along it

    def across(index: int) -> bool:
        joint = robot.urdf.joint_map[chain[index]]
        axis = front.T @ robot.link_pose(robot.rest_pose, joint.child)[:3, :3] @ np.asarray(joint.axis, float)
        turns = joint.type in ("revolute", "continuous")
        return turns and abs(float(axis @ arm)) < ACROSS * float(np.linalg.norm(arm))

    # (how far from half way down, index) of each joint that may be the elbow
    elbows = [
        (abs(down[index] - 0.5), index)
        for index in range(parted + 1, len(chain))
        if ELBOW_PLACES[0] <= down[index] <= ELBOW_PLACES[1] and across(index)
    ]
    return chain[: min(elbows)[1] + 1] if elbows else chain[:ARM_JOINTS]


def measure_body(robot: RobotModel) -> Body:
    """Shoulders (the first arm joint of each arm, or where two arms part), arm length (the joints'
    spacing down to the hand), shoulder width and the midline (the head's y; a one-armed robot
    mirrors its shoulder there)."""
    front = rotation(0.0, robot.config.front)
    head = front.T @ robot.head_centre()
    arms, parted = _arm_points(robot)
    shoulders, lengths = {}, []
    for side, points in arms.items():
        shoulders[side] = points[parted]
        lengths.append(sum(float(np.linalg.norm(b - a)) for a, b in itertools.pairwise(points[parted:])))
    if not shoulders:
        raise ValueError(f"robot {robot.name}: no arm joints between the torso and the hands")
    midline = float(head[1])
    if len(shoulders) == 2:
        width = float(abs(shoulders["left"][1] - shoulders["right"][1]))
    else:
        width = 2 * abs(float(next(iter(shoulders.values()))[1]) - midline)
    arm = float(np.mean(lengths))
    return Body(shoulders, arm, max(width, 0.25 * arm), midline, head, _chest(robot, shoulders, arm), front)


def _parting(arms: list[list[np.ndarray]]) -> int:
    """Where two arms' joints part: 0, unless they start at one place (a shoulder girdle turning both
    arms about the spine, as ARMAR-4's does), whose shared joints belong to the body, not the arm."""
    if len(arms) < 2:
        return 0
    shared = 0
    while (
        shared < min(map(len, arms)) - 1 and np.linalg.norm(arms[0][shared] - arms[1][shared]) < AT_ONE_PLACE
    ):
        shared += 1
    return shared


def _chest(robot: RobotModel, shoulders: Mapping[Any, np.ndarray], arm: float) -> float:
    """How far ahead of the shoulders the torso's front reaches (m): the collision shapes at rest of
    the torso and the links fixed to it, at least a person's (Talos's and TIAGo's reach less far).
    Forearms folded across a deep chest (Pepper's reaches 0.46 arm lengths ahead of its shoulders)
    must come further forward."""
    ahead = float(np.mean([s[0] for s in shoulders.values()]))
    chest = PERSON_CHEST * arm
    if robot.torso is not None:
        torso, front = robot.rigid_links(robot.torso), rotation(0.0, robot.config.front)
        for link, corners in robot.shape_corners(robot.rest_pose):
            if link in torso:
                chest = max(chest, float((corners @ front)[:, 0].max()) - ahead)
    return chest


def hand_roles(robot: RobotModel) -> dict[str, Literal["left", "right"]]:
    """Which side plays the main and the other hand."""
    main: Literal["left", "right"] = "right" if "right" in robot.hands else "left"
    roles = {"main": main}
    other: Literal["left", "right"] = "left" if main == "right" else "right"
    if other in robot.hands:
        roles["other"] = other
    return roles


def hand_target(body: Body, side: str, hand: Hand) -> np.ndarray:
    """A hand target in the base frame."""
    sign = 1.0 if side == "left" else -1.0
    origin = body.head if hand.anchor == "head" else body.shoulders[side]
    ahead = body.chest if hand.anchor == "chest" else 0.0
    return body.front @ np.array(
        [
            origin[0] + ahead + hand.forward * body.arm_length,
            body.midline + sign * hand.across * body.shoulder_width / 2,
            origin[2] + hand.up * body.arm_length,
        ]
    )


def rotation(down: float, left: float) -> np.ndarray:
    cy, sy, cp, sp = np.cos(left), np.sin(left), np.cos(down), np.sin(down)
    yaw = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    pitch = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    return yaw @ pitch
