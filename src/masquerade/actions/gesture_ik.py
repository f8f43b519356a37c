"""The body-term gestures (`actions.gestures`) solved for one robot by inverse kinematics.

pink (differential IK on pinocchio: weighted frame and posture tasks in a small QP inside the joint
limits) takes each keyframe's targets from the keyframe before's pose, so the robot's own arm length,
joint axes and limits decide how the motion looks on it. A pose that touches the body is solved again
with the elbows out and the hands moved away from the body; a way between keyframes that touches it
passes a pose in front, else follows a way OMPL's sampling planner finds round the body
(`way_planner`); where the clip's curve strays from a clear straight way into the body, keyframes put
on that way hold it there; the library then checks and repairs the clip as it does every clip.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace
from typing import Any, Literal

import numpy as np

from masquerade.actions.clips import Clip
from masquerade.actions.gestures import (
    REST,
    Gesture,
    Hand,
    arm_chain,
    hand_roles,
    hand_target,
    measure_body,
    rotation,
    shoulder_to_elbow,
)
from masquerade.actions.library import Repair, clear_way, follow_clear_ways
from masquerade.actions.robot import RobotModel
from masquerade.actions.way_planner import plan_way
from masquerade.errors import require_extra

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
CLEARING_MOVES = tuple(itertools.product((0.0, 0.05, 0.1, 0.15, 0.2, 0.3), (0.0, 0.3, 0.6, 0.9)))
# halvings of the share of a gaze or lean the head can take without touching the body (to 1/16)
SOFTENING_STEPS = 4
VIA_FORWARD = 0.3  # arm lengths ahead of the targets: where hands pass when the straight way touches
HAND_COST, GAZE_COST, LEAN_COST, POSTURE_COST = 1.0, 0.3, 0.5, 1e-2
# pink's Levenberg-Marquardt scale on the hand tasks, damping by the squared miss: towards a target
# out of reach (NAO's face, its arm folded at the elbow's limit) undamped Gauss-Newton steps swing the
# shoulder from limit to limit and stop far off; damped, the hand settles as near as the arm allows
HAND_DAMPING = 1.0
ELBOWS_OUT = 0.6  # rad on each arm's repair joint in the posture a touching pose is solved again with
Elbows = Literal["out", "in front"] | None
ELBOW_COST = 0.1  # weak: the hand still goes where it is sent

# where a touching pose's elbows are drawn: in front of the shoulder, out to its side and down, so the
# forearm comes across the chest or up to the face in front of the body, not through it
ELBOW_IN_FRONT = Hand(0.3, 1.3, -0.35)


def _softened(targets: dict[str, Any], share: float) -> dict[str, Any]:
    """The targets with the gaze and the lean taken `share` of the way."""
    found = dict(targets)
    if isinstance(gaze := targets.get("gaze"), tuple):
        found["gaze"] = (gaze[0] * share, gaze[1] * share)
    if isinstance(lean := targets.get("lean"), float):
        found["lean"] = lean * share
    return found


def _moved(targets: dict[str, Any], forward: float, out: float, height: float = 0.0) -> dict[str, Any]:
    """The targets with each hand moved `forward` (arm lengths) and `out` to its side (half shoulder
    widths); hands reaching across the midline part in height instead, the higher up and the lower
    down by `out` × `height` (arm lengths per half shoulder width), and stay crossed: a robot whose
    hands are thick for its reach (NAO's are a fifth of an arm length) folds its arms further apart."""
    crossing = [value.up for value in targets.values() if isinstance(value, Hand) and not _spreads(value)]
    middle = sum(crossing) / 2 if len(crossing) == 2 else None

    def part(hand: Hand) -> Hand:
        if _spreads(hand):
            return replace(hand, forward=hand.forward + forward, across=hand.across + out)
        up = hand.up if middle is None else hand.up + math.copysign(out * height, hand.up - middle)
        return replace(hand, forward=hand.forward + forward, up=up)

    return {name: part(value) if isinstance(value, Hand) else value for name, value in targets.items()}


def _spreads(hand: Hand) -> bool:
    """Whether a touching hand may move out to its side: not when it reaches across the midline."""
    return hand.across >= 0.0


def _own_model(pinocchio: Any, model: Any, locked: list[int], rest: np.ndarray) -> Any:
    """A copy of the model to narrow, with the held joints locked at the rest.

    A joint named as a link (NAO's ankles) gives two frames of one name; pinocchio's reduction and
    pink's frame lookups then refuse the name, so in the copy the joint's frame is renamed.
    """
    model = pinocchio.Model(model)
    names = [frame.name for frame in model.frames]
    for index, frame in enumerate(model.frames):
        if frame.type != pinocchio.FrameType.BODY and names.count(frame.name) > 1:
            frame.name += "/joint"
            model.frames[index] = frame
    return pinocchio.buildReducedModel(model, locked, rest) if locked else model


class GestureSolver:
    """Solves gestures for one robot with pink; the heading joint stays at 0 when it turns the base."""

    def __init__(self, robot: RobotModel, restarts: int = RESTARTS) -> None:
        self.pinocchio = require_extra("pinocchio", "robot", "inverse kinematics")
        self.pink = require_extra("pink", "robot", "inverse kinematics")
        self.robot = robot
        self.body = measure_body(robot)
        self.held: list[Repair] = []  # keyframes taken only part of the way, or held, by a contact
        pinocchio = self.pinocchio
        model = robot._pinocchio[1]
        full_rest = robot._configuration(robot.rest_pose)
        # the base does not turn for a gesture, and the wrists keep their rest: the shoulder and the
        # elbow place the hand, as a person's do, and a wrist bent by IK would fold into the forearm
        held = {robot.heading_joint} if robot.heading_by == "base" else set()
        for hand in robot.hands.values():
            held.update(arm_chain(robot, hand)[len(shoulder_to_elbow(robot, hand)) :])
        self.names = [n for n in robot.joint_names if n not in held]
        locked = [model.getJointId(n) for n in robot.joint_names if n in held]
        self.model = _own_model(pinocchio, model, locked, full_rest)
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
        # solved inside the first limit margin (or the rest, where that is nearer a limit), so that
        # keeping the keyframes inside it does not move a pose found clear into the body
        margin, share = LIMIT_MARGINS[0]
        room = np.minimum(margin, (robot.upper - robot.lower) * share)[self.columns]
        rest = robot.rest_pose[self.columns]
        lower, upper = self.model.lowerPositionLimit.copy(), self.model.upperPositionLimit.copy()
        lower[self.index_q] = np.minimum(robot.lower[self.columns] + room, rest)
        upper[self.index_q] = np.maximum(robot.upper[self.columns] - room, rest)
        self.model.lowerPositionLimit, self.model.upperPositionLimit = lower, upper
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
        neck = arm_chain(robot, robot.head)
        self.head_links = robot.links_below(neck[0]) if neck else frozenset()
        # the link at each elbow (the first joint of the forearm), drawn in front where turning the
        # arms out is not enough (forearms across the chest)
        self.elbows = {}
        for side, hand in robot.hands.items():
            if arm := shoulder_to_elbow(robot, hand):
                self.elbows[side] = robot.urdf.joint_map[arm[-1]].child
        # seeded, the same for every solve: the library comes out the same each time it is built
        rng = np.random.default_rng(0)
        lower, upper = (
            self.model.lowerPositionLimit[self.index_q],
            self.model.upperPositionLimit[self.index_q],
        )
        self.restarts = []
        for _ in range(restarts):
            start = self.rest_q.copy()
            start[self.index_q] = rng.uniform(lower, upper)
            self.restarts.append(start)

    def _tasks(self, targets: dict[str, Any], elbows: Elbows = None) -> list[Any]:
        """The IK tasks for the targets, with the elbows as they are (None), turned out by the posture
        ("out"), or also drawn in front ("in front")."""
        tasks = self.pink.tasks
        pinocchio = self.pinocchio
        posture = tasks.PostureTask(cost=POSTURE_COST)
        posture.set_target(self.rest_q if elbows is None else self.elbows_out)
        found = [posture]
        for role, side in hand_roles(self.robot).items():
            hand = targets.get(role)
            if not isinstance(hand, Hand):
                continue
            task = tasks.FrameTask(
                self.robot.hands[side], position_cost=HAND_COST, orientation_cost=0.0, lm_damping=HAND_DAMPING
            )
            task.set_target(pinocchio.SE3(np.eye(3), hand_target(self.body, side, hand)))
            found.append(task)
            if elbows == "in front" and side in self.elbows:
                task = tasks.FrameTask(self.elbows[side], position_cost=ELBOW_COST, orientation_cost=0.0)
                task.set_target(pinocchio.SE3(np.eye(3), hand_target(self.body, side, ELBOW_IN_FRONT)))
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
        return front @ rotation(down, left) @ front.T

    def _descend(self, tasks: list[Any], start: np.ndarray) -> np.ndarray:
        # from inside the limits IK keeps to (a rest at a limit is nearer than the margin)
        start = np.clip(start, self.model.lowerPositionLimit, self.model.upperPositionLimit)
        configuration = self.pink.Configuration(self.model, self.model.createData(), start)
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
            for role, side in hand_roles(self.robot).items()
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

    def _head_contacts(self, q: np.ndarray) -> list[tuple[str, str]]:
        return [(a, b) for a, b, _ in self.robot.collisions(self.full(q)) if {a, b} & self.head_links]

    def _softest(
        self, targets: dict[str, Any], start: np.ndarray
    ) -> tuple[dict[str, Any], np.ndarray, float]:
        """The largest share of the gaze and lean the head takes clear of the body, by bisection (a
        smaller bow is clear where a larger one is), with its targets and pose; share 0 where none is."""
        low, high, found = 0.0, 1.0, None
        for _ in range(SOFTENING_STEPS):
            share = (low + high) / 2
            softened = _softened(targets, share)
            q = self.solve_pose(softened, start)
            if self._head_contacts(q):
                high = share
            else:
                low, found = share, (softened, q)
        if found is None:
            softened = _softened(targets, 0.0)
            found = (softened, self.solve_pose(softened, start))
        return *found, low

    def solve_clear(
        self,
        targets: dict[str, Any],
        start: np.ndarray,
        tried_first: Move = NO_MOVE,
        elbows: tuple[Elbows, ...] = ("out", "in front"),
        notes: list[tuple[str, str]] | None = None,
    ) -> tuple[np.ndarray, Move]:
        """`solve_pose`, with a gaze the head cannot take (bowed into the chest) taken part of the way;
        then, while the pose or the straight way to it from `start` touches the body (a hand in the
        face, a forearm in the chest, the hands in each other), solved again with the elbows turned
        out, then also drawn in front, and the hands' targets moved away from the body (forward, out
        to their side): `tried_first` (the move the keyframe before needed, so that a shaking motion
        shakes about one pose), then the nearest moves first, each from the first pose (near, and
        quick to reach), as near the moved targets as the first is to its own. The first pose clear
        all the way, else the first clear pose; else all of that again without the gaze, the head
        going with the torso (a gaze softened to nothing still holds the head level, and its neck
        turns against the torso's reach: Alex's head pressed into its torso as its waist turned for
        the wave); else `start` held (when it is clear: a keyframe the body cannot take is left
        out), else the last; and its move. `notes` gets (kind, detail) for a softened gaze and a
        held keyframe, with the links that touched: a user can then tell a real contact from a
        cover modelled over a joint (a pair for allowed_collisions)."""
        notes = [] if notes is None else notes
        q = first = self.solve_pose(targets, start)
        if head := self._head_contacts(q):
            targets, q, share = self._softest(targets, start)
            first = q
            notes.append(
                ("gaze_softened", f"gaze and lean taken {share:.0%} of the way ({' touches '.join(head[0])})")
            )
        if not any(isinstance(value, Hand) for value in targets.values()):
            return q, NO_MOVE  # no hand to move: arms that touch are the library's to turn away
        clear: tuple[np.ndarray, Move] | None = None
        if not self.robot.collisions(self.full(q)):
            if self._clear_way(start, q):
                return q, NO_MOVE
            clear = (q, NO_MOVE)
        reaches = self._miss(targets, first) + REACHED * self.body.arm_length
        half_width = self.body.shoulder_width / 2
        # hands spread apart, or crossed hands part in height; a lone hand across the body's midline
        # only comes forward (moved out, an arm across the chest would no longer cross it)
        hands = [value for value in targets.values() if isinstance(value, Hand)]
        parting = len(hands) == 2 or any(_spreads(hand) for hand in hands)
        height = half_width / self.body.arm_length
        moves = sorted(
            (m for m in CLEARING_MOVES if parting or m[1] == 0.0),
            key=lambda m: math.hypot(m[0] * self.body.arm_length, m[1] * half_width),
        )
        for way in elbows:
            for move in dict.fromkeys([tried_first, *moves]):
                moved = _moved(targets, *move, height)
                q = self._descend(self._tasks(moved, way), first)
                miss = self._miss(moved, q)
                if miss > reaches and miss > (self._miss(moved, first) + reaches) / 2:
                    # stuck on the way: neither as near the moved targets as the first pose is to its
                    # own, nor half way from the first pose to them (where they lie out of reach,
                    # as NAO's folded arms' do, every move leaves the hands further from them)
                    continue
                if not self.robot.collisions(self.full(q)):
                    if self._clear_way(start, q):
                        return q, move
                    clear = clear or (q, move)
            if clear is not None:
                return clear
        touching = self.robot.collisions(self.full(first))
        why = " touches ".join(touching[0][:2]) if touching else "the way there touches the body"
        if "gaze" in targets:
            notes.append(("gaze_dropped", f"no pose found clear with the gaze held ({why})"))
            without = {name: value for name, value in targets.items() if name != "gaze"}
            return self.solve_clear(without, start, tried_first, elbows, notes)
        if not self.robot.collisions(self.full(start)):
            notes.append(("keyframe_held", f"held at the pose before: no pose found clear ({why})"))
            return start, tried_first
        return q, move

    def _vias(self, targets: dict[str, Any], start: np.ndarray, end: np.ndarray) -> list[np.ndarray]:
        """The poses to pass on the way from `start` to `end` when the straight way touches the body,
        clear with clear ways between: a pose with the hands' targets moved forward (the hands come
        round the body), else one hand there first (an arm folds over the other), else the hands that
        cross the midline on their own side (arms lifted before they fold: Pepper's hands, swung
        straight across from beside its hips, ran into its legs); else the poses of a way the sampling
        planner finds (`way_planner`); else none."""
        hands = [name for name, value in targets.items() if isinstance(value, Hand)]
        if not hands or self._clear_way(start, end):
            return []
        tries = [(_moved(targets, VIA_FORWARD, 0.0), (start + end) / 2)]
        if len(hands) == 2:
            tries += [({n: v for n, v in targets.items() if n != later}, start) for later in reversed(hands)]
        if not all(_spreads(targets[name]) for name in hands):
            own_side = {
                n: replace(v, across=max(v.across, 1.0)) if n in hands else v for n, v in targets.items()
            }
            tries.append((own_side, start))
        for passing, begin in tries:
            via = self._descend(self._tasks(passing, "in front"), begin)
            if (
                not self.robot.collisions(self.full(via))
                and self._clear_way(start, via)
                and self._clear_way(via, end)
            ):
                return [via]
        if self.robot.collisions(self.full(start)) or self.robot.collisions(self.full(end)):
            return []  # a way from or to a touching pose: the library turns the arms away
        index = self.index_q
        planned = plan_way(
            lambda moved: not self.robot.collisions(self.full(self._at(moved))),
            start[index],
            end[index],
            self.model.lowerPositionLimit[index],
            self.model.upperPositionLimit[index],
        )
        return [] if planned is None else [self._at(moved) for moved in planned]

    def _at(self, moved: np.ndarray) -> np.ndarray:
        """Reduced joint positions with the moved joints at `moved` (in `names` order)."""
        q = self.rest_q.copy()
        q[self.index_q] = moved
        return q

    def _clear_way(self, a: np.ndarray, b: np.ndarray) -> bool:
        """Whether the straight way between two reduced poses keeps clear of the body (sampled)."""
        return clear_way(self.robot, self.full(a), self.full(b))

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
            previous, passing = q, targets  # the way back to rest passes the pose left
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
                passing = targets
                known = tuple(sorted(targets.items()))
                if known in solved:
                    q = solved[known]
                elif targets != before or not times:
                    notes: list[tuple[str, str]] = []
                    q, move = self.solve_clear(targets, q, move, notes=notes)  # else a hold: the same pose
                    solved[known] = q
                    self.held += [
                        Repair(gesture.name, -1, kind, f"the keyframe at {key.t:.2f} s: {detail}")
                        for kind, detail in dict(notes).items()  # the last of each kind
                    ]
            vias = self._vias(passing, previous, q) if times else []
            if vias:  # passed evenly on the way there: the hands come round, not through
                left = times[-1]
                for count, via in enumerate(vias, 1):
                    rows.append(self.full(via))
                    times.append(left + (key.t - left) * count / (len(vias) + 1))
                    at_rest.append(False)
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
                clip = Clip.fit(gesture.name, np.array(times), inside, robot, loop=loop, source=source)
            except ValueError as error:
                failure = error
                continue
            return follow_clear_ways(robot, clip)[0]
        raise ValueError(f"{gesture.name} on robot {robot.name}: {failure}")
