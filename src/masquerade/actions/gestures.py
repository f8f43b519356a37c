"""The 13 motions in body terms, solved for any robot by inverse kinematics.

Each motion is described once, as keyframes of where the hands go, where the head looks and how far
the torso leans, and when. Hand targets are relative to the robot's own body: `forward` and `up` in
arm lengths from the shoulder (or the head), `across` in half shoulder widths from the body's midline
towards the hand's own side (1: in line with its shoulder, 0: on the midline, below 0: across it).
The gaze is (down, left) in radians from the head's rest orientation, in the base frame; the lean
turns the torso forward from its rest. `main` is the right hand when the robot has one, `other` the
opposite hand; a robot with one arm makes the main hand's part of every motion.

`solve_gesture` turns the keyframes into joint positions with pink (differential IK on pinocchio:
weighted frame and posture tasks in a small QP inside the joint limits), from each keyframe's
solution to the next, so the robot's own arm length, joint axes and limits decide how the motion
looks on it; the library then checks and repairs it as it does every clip.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np

from masquerade.actions.clips import Clip
from masquerade.actions.robot import RobotModel
from masquerade.errors import require_extra

Anchor = Literal["shoulder", "head"]
ARM_JOINTS = 4  # joints from the shoulder that IK moves: shoulder (3) and elbow; the rest are the wrist
IK_STEP = 0.1  # s of the differential IK's time step: with unit gain, one Gauss-Newton step
IK_ITERATIONS = 60
IK_TOLERANCE = 1e-4  # rad (or m) of the largest joint change when a keyframe is solved
# rad kept free inside the joint limits (at most a share of the range), tried in turn until the curve
# between keyframes (which may bulge past them) stays inside
LIMIT_MARGINS = ((0.05, 0.1), (0.1, 0.1), (0.2, 0.15), (0.3, 0.2), (0.5, 0.25), (1.0, 0.3))
REACHED = 0.05  # arm lengths: a hand this close to its target has reached it
RESTARTS = 6  # seeded starts tried when differential IK stops short of a target (a local minimum)
# a touching hand target moves forward (arm lengths) and out to its side (half shoulder widths), the
# nearest moves first: hands before the face spread apart, an arm across the chest comes forward
Move = tuple[float, float]  # (forward, out): how far a touching pose's hand targets were moved
NO_MOVE: Move = (0.0, 0.0)
ELBOWS_OUT = 0.6  # rad on each arm's repair joint in the posture a touching pose is solved again with
CLEARING_MOVES = tuple(itertools.product((0.0, 0.05, 0.1, 0.15, 0.2, 0.3), (0.0, 0.3, 0.6, 0.9)))
WAY_CHECKS = 4  # points checked on the straight way from one keyframe's pose to the next
HAND_COST, GAZE_COST, LEAN_COST, POSTURE_COST = 1.0, 0.3, 0.5, 1e-2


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
            Key(1.2, main=Hand(0.35, -0.2, -0.3), other=Hand(0.3, -0.2, -0.5), gaze=(-0.1, 0.35)),
            Key(3.5),
            Key(4.8, rest=True),
        ),
        description="the forearms fold across the chest, one above the other, the head turns aside",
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
            _both(1.0, Hand(0.35, 0.35, -0.1, "head"), lean=0.12, gaze=(0.4, 0.0)),
            *(
                _both(1.4 + 0.3 * i, Hand(0.35, 0.35, -0.1 + (0.05 if i % 2 == 0 else 0.0), "head"))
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


def measure_body(robot: RobotModel) -> Body:
    """Shoulders (the first arm joint of each arm), arm length (the joints' spacing down to the hand),
    shoulder width and the midline (the head's y; a one-armed robot mirrors its shoulder there)."""
    rest = robot.rest_pose
    front = _rotation(0.0, robot.config.front)

    def at(link: str) -> np.ndarray:
        return front.T @ robot.link_pose(rest, link)[:3, 3]

    head = front.T @ robot.head_centre()
    shoulders, lengths = {}, []
    for side, hand in robot.hands.items():
        chain = arm_chain(robot, hand)
        if not chain:
            continue
        points = [at(robot.urdf.joint_map[j].child) for j in chain]
        points.append(at(hand))
        shoulders[side] = points[0]
        lengths.append(sum(float(np.linalg.norm(b - a)) for a, b in itertools.pairwise(points)))
    if not shoulders:
        raise ValueError(f"robot {robot.name}: no arm joints between the torso and the hands")
    midline = float(head[1])
    if len(shoulders) == 2:
        width = float(abs(shoulders["left"][1] - shoulders["right"][1]))
    else:
        width = 2 * abs(float(next(iter(shoulders.values()))[1]) - midline)
    arm = float(np.mean(lengths))
    return Body(shoulders, arm, max(width, 0.25 * arm), midline, head, front)


def _sides(robot: RobotModel) -> dict[str, Literal["left", "right"]]:
    """Which side plays the main and the other hand."""
    main: Literal["left", "right"] = "right" if "right" in robot.hands else "left"
    roles = {"main": main}
    other: Literal["left", "right"] = "left" if main == "right" else "right"
    if other in robot.hands:
        roles["other"] = other
    return roles


def _spreads(hand: Hand) -> bool:
    """Whether a touching hand may move out to its side: not when it reaches across the midline."""
    return hand.across >= 0.0


def hand_target(body: Body, side: str, hand: Hand) -> np.ndarray:
    """A hand target in the base frame."""
    sign = 1.0 if side == "left" else -1.0
    origin = body.shoulders[side] if hand.anchor == "shoulder" else body.head
    return body.front @ np.array(
        [
            origin[0] + hand.forward * body.arm_length,
            body.midline + sign * hand.across * body.shoulder_width / 2,
            origin[2] + hand.up * body.arm_length,
        ]
    )


def _rotation(down: float, left: float) -> np.ndarray:
    cy, sy, cp, sp = np.cos(left), np.sin(left), np.cos(down), np.sin(down)
    yaw = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    pitch = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    return yaw @ pitch


class GestureSolver:
    """Solves gestures for one robot with pink; the heading joint stays at 0 when it turns the base."""

    def __init__(self, robot: RobotModel, restarts: int = RESTARTS) -> None:
        self.pinocchio = require_extra("pinocchio", "robot", "inverse kinematics")
        self.pink = require_extra("pink", "robot", "inverse kinematics")
        self.robot = robot
        self.body = measure_body(robot)
        pinocchio = self.pinocchio
        model = robot._pinocchio[1]
        full_rest = robot._configuration(robot.rest_pose)
        # the base does not turn for a gesture, and the wrists keep their rest: the shoulder and the
        # elbow place the hand, as a person's do, and a wrist bent by IK would fold into the forearm
        held = {robot.heading_joint} if robot.heading_by == "base" else set()
        for hand in robot.hands.values():
            held.update(arm_chain(robot, hand)[ARM_JOINTS:])
        self.names = [n for n in robot.joint_names if n not in held]
        locked = [model.getJointId(n) for n in robot.joint_names if n in held]
        self.model = pinocchio.buildReducedModel(model, locked, full_rest) if locked else model
        self.index_q = np.array([self.model.joints[self.model.getJointId(n)].idx_q for n in self.names])
        self.columns = np.array([robot.joint_names.index(n) for n in self.names])
        self.rest_q = pinocchio.neutral(self.model)
        self.rest_q[self.index_q] = robot.rest_pose[self.columns]
        configuration = self.pink.Configuration(self.model, self.model.createData(), self.rest_q)
        self.rest_rotation = {
            link: configuration.get_transform_frame_to_world(link).rotation.copy()
            for link in (robot.head, robot.torso)
            if link is not None
        }
        self.limits = [self.pink.limits.ConfigurationLimit(self.model, config_limit_gain=0.6)]
        # the rest with each arm turned away from the body by its repair joint: as a posture target, it
        # sends the elbows out where the hands come to the face or the chest
        self.elbows_out = self.rest_q.copy()
        for joint, sign in robot.repair_joints.items():
            if joint in self.names:
                index = self.index_q[self.names.index(joint)]
                column = robot.joint_names.index(joint)
                self.elbows_out[index] = np.clip(
                    self.rest_q[index] + sign * ELBOWS_OUT, robot.lower[column], robot.upper[column]
                )
        # seeded, the same for every solve: the library comes out the same each time it is built
        rng = np.random.default_rng(0)
        lower, upper = robot.lower[self.columns], robot.upper[self.columns]
        self.restarts = []
        for _ in range(restarts):
            start = self.rest_q.copy()
            start[self.index_q] = rng.uniform(lower, upper)
            self.restarts.append(start)

    def _tasks(self, targets: dict[str, Any], posture_target: np.ndarray | None = None) -> list[Any]:
        tasks = self.pink.tasks
        pinocchio = self.pinocchio
        posture = tasks.PostureTask(cost=POSTURE_COST)
        posture.set_target(self.rest_q if posture_target is None else posture_target)
        found = [posture]
        for role, side in _sides(self.robot).items():
            hand = targets.get(role)
            if isinstance(hand, Hand):
                task = tasks.FrameTask(self.robot.hands[side], position_cost=HAND_COST, orientation_cost=0.0)
                task.set_target(pinocchio.SE3(np.eye(3), hand_target(self.body, side, hand)))
                found.append(task)
        gaze, lean = targets.get("gaze"), targets.get("lean")
        if isinstance(gaze, tuple):
            task = tasks.FrameTask(self.robot.head, position_cost=0.0, orientation_cost=GAZE_COST)
            rotation = self._turn(*gaze) @ self.rest_rotation[self.robot.head]
            task.set_target(pinocchio.SE3(rotation, np.zeros(3)))
            found.append(task)
        if isinstance(lean, float) and self.robot.torso is not None:
            task = tasks.FrameTask(self.robot.torso, position_cost=0.0, orientation_cost=LEAN_COST)
            rotation = self._turn(lean, 0.0) @ self.rest_rotation[self.robot.torso]
            task.set_target(pinocchio.SE3(rotation, np.zeros(3)))
            found.append(task)
        return found

    def _turn(self, down: float, left: float) -> np.ndarray:
        """A rotation in the base frame that turns the body's front down and to its left."""
        front = self.body.front
        return front @ _rotation(down, left) @ front.T

    def _descend(self, tasks: list[Any], start: np.ndarray) -> np.ndarray:
        configuration = self.pink.Configuration(self.model, self.model.createData(), start.copy())
        for _ in range(IK_ITERATIONS):
            velocity = self.pink.solve_ik(configuration, tasks, IK_STEP, solver="daqp", limits=self.limits)
            configuration.integrate_inplace(velocity, IK_STEP)
            if np.max(np.abs(velocity)) * IK_STEP < IK_TOLERANCE:
                break
        return np.asarray(configuration.q)

    def _miss(self, targets: dict[str, Any], q: np.ndarray) -> float:
        """How far the hands are from their targets (m, summed)."""
        full = self.full(q)
        return sum(
            float(
                np.linalg.norm(
                    self.robot.link_pose(full, self.robot.hands[side])[:3, 3]
                    - hand_target(self.body, side, hand)
                )
            )
            for role, side in _sides(self.robot).items()
            if isinstance(hand := targets.get(role), Hand)
        )

    def solve_pose(self, targets: dict[str, Any], start: np.ndarray) -> np.ndarray:
        """Reduced joint positions reaching the targets as well as the joints allow, from `start`. When
        the descent stops short (an elbow held at its limit on the way), seeded other starts are tried
        too: the pose nearest to `start` of those coming closest."""
        tasks = self._tasks(targets)
        reached = REACHED * self.body.arm_length
        q = self._descend(tasks, start)
        if self._miss(targets, q) <= reached:
            return q
        found = [q, *(self._descend(tasks, other) for other in self.restarts)]
        misses = [self._miss(targets, c) for c in found]
        closest = max(min(misses), reached)
        return min(
            (c for c, miss in zip(found, misses, strict=True) if miss <= closest),
            key=lambda c: float(np.linalg.norm(c - start)),
        )

    def full(self, q: np.ndarray) -> np.ndarray:
        """The robot's joint vector for reduced IK positions."""
        row = self.robot.rest_pose.copy()
        row[self.columns] = q[self.index_q]
        return row

    def solve_clear(
        self, targets: dict[str, Any], start: np.ndarray, tried_first: Move = NO_MOVE
    ) -> tuple[np.ndarray, Move]:
        """`solve_pose`, then, while the pose or the straight way to it from `start` touches the body
        (a hand in the face, a forearm in the chest, the hands in each other), solved again with the
        elbows sent out and the hands' targets moved away from the body (forward, out to their side):
        `tried_first` (the move the keyframe before needed, so that a shaking motion shakes about one
        pose), then the nearest moves first, each from the first pose (near, and quick to reach). The
        first pose clear all the way, else the first clear pose, else `start` held (when it is clear:
        a keyframe the body cannot take is left out), else the last; and its move."""
        q = first = self.solve_pose(targets, start)
        if not any(isinstance(value, Hand) for value in targets.values()):
            return q, NO_MOVE  # nothing to move
        half_width = self.body.shoulder_width / 2
        # hands spread apart, but a hand across the body's midline only comes forward (moved out, an
        # arm across the chest would no longer cross it)
        spreading = any(isinstance(value, Hand) and _spreads(value) for value in targets.values())
        moves = sorted(
            (m for m in CLEARING_MOVES if spreading or m[1] == 0.0),
            key=lambda m: math.hypot(m[0] * self.body.arm_length, m[1] * half_width),
        )
        clear: tuple[np.ndarray, Move] | None = None
        move = NO_MOVE
        for move in dict.fromkeys([NO_MOVE, tried_first, *moves]):
            if move != NO_MOVE:
                forward, out = move
                moved = {
                    name: replace(
                        value,
                        forward=value.forward + forward,
                        across=value.across + (out if _spreads(value) else 0.0),
                    )
                    if isinstance(value, Hand)
                    else value
                    for name, value in targets.items()
                }
                q = self._descend(self._tasks(moved, self.elbows_out), first)
            if not self.robot.collisions(self.full(q)):
                if self._clear_way(start, q):
                    return q, move
                clear = clear or (q, move)
        if clear is None and not self.robot.collisions(self.full(start)):
            return start, tried_first
        return clear or (q, move)

    def _clear_way(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight way between two reduced poses keeps clear of the body (sampled)."""
        return not any(
            self.robot.collisions(self.full(a + (b - a) * share))
            for share in np.linspace(0.0, 1.0, WAY_CHECKS + 2)[1:-1]
        )

    def solve(self, gesture: Gesture) -> Clip:
        """The gesture as a clip of this robot: IK keyframes, kept inside the limits, time-scaled."""
        robot = self.robot
        targets: dict[str, Any] = {}
        q = self.rest_q.copy()
        move = NO_MOVE
        solved: dict[tuple[Any, ...], np.ndarray] = {}  # the same targets, the same pose: a shake swings
        rows: list[np.ndarray] = []
        times: list[float] = []
        at_rest: list[bool] = []
        for key in gesture.keys:
            if key.rest:
                targets = {}
                q, move = self.rest_q.copy(), NO_MOVE
            else:
                before = dict(targets)
                for name in ("main", "other", "gaze", "lean"):
                    value = getattr(key, name)
                    if value == REST:
                        targets.pop(name, None)
                    elif value is not None:
                        targets[name] = value
                known = tuple(sorted(targets.items()))
                if known in solved:
                    q = solved[known]
                elif targets != before or not times:
                    q, move = self.solve_clear(targets, q, move)  # else a hold: exactly the same pose
                    solved[known] = q
            rows.append(self.full(q))
            times.append(key.t)
            at_rest.append(key.rest)
        loop = gesture.loop_duration is not None
        if gesture.loop_duration is not None:
            times.append(gesture.loop_duration)
            rows.append(rows[0])
            at_rest.append(at_rest[0])
        keyframes = np.array(rows)
        source = "solved by IK from its body-term description"
        for margin, share in LIMIT_MARGINS:
            room = np.minimum(margin, (robot.upper - robot.lower) * share)
            inside = np.clip(keyframes, robot.lower + room, robot.upper - room)
            inside[at_rest] = keyframes[at_rest]  # the rest pose as configured, even at a limit
            try:
                return Clip.fit(gesture.name, np.array(times), inside, robot, loop=loop, source=source)
            except ValueError as error:
                failure = error
        raise ValueError(f"{gesture.name} on robot {robot.name}: {failure}")
