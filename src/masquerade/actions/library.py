"""The action library: every clip in 7 heading variants, each checked and, where needed, repaired.

The paper (§III-F) turns the robot toward the person by offsetting the waist yaw of every motion
by θ_w = -π/3 + π·i/9, i = 0..6, with collision handling, giving 13 × 7 = 91 motions; at run time
the person's heading picks the nearest variant. Here the offset goes to the robot's heading joint
(a waist yaw, the mobile base's yaw or the head's pan). Each variant is checked against the joint
limits (an offset that would leave them is clamped) and for self-collision with the URDF collision
geometry (an arm that touches the body is turned away from it over the touching stretch; the
motion's first and last poses, where transitions meet it, only where the ways to them stay clear).
Where no turn clears it, the clip is held to ways clear of the body between its keyframes (the
straight way, else one the sampling planner finds round the body); a variant still touching is
never played.

A motion comes from the file its robot config's `motion_overrides` names (a clip or a BVH to
retarget), else from the robot's own clip file when it has one (the default robot's are hand-keyed),
else it is solved for the robot by inverse kinematics from its body-term description
(`actions.gestures`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from masquerade.actions.clips import Clip, load_clips, override_clips
from masquerade.actions.robot import RobotModel, load_robot
from masquerade.actions.way_planner import plan_way
from masquerade.io import InputError

YAW_OFFSETS = tuple(-math.pi / 3 + math.pi * i / 9 for i in range(7))
YAW_LIMIT_MARGIN = 1e-3  # rad: a clamped heading offset keeps this far inside the joint's limits
VARIANT_SHARES = (1.0, 0.75, 0.5, 0.25, 0.0)  # of a heading offset, tried in turn while a variant touches
COLLISION_RATE = 25.0  # Hz: self-collision samples along a clip
REPAIR_LIFTS = (0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.65, 0.8, 1.0)  # rad tried in turn on a repair joint
REPAIR_PAD = 0.5  # s: the lift starts and ends this long around the touching stretch
WAY_CHECKS = 10  # points checked on the straight way from one keyframe's pose to the next
# a clip's curve between two keyframes keeps each joint between their values (PCHIP is monotone), so
# keyframes put on the straight way between two keep it near that way: halved this often, at most, and
# no shorter than this (rad)
STRAIGHTENINGS = 4
STRAIGHT_SPACING = 0.1


@dataclass(frozen=True, slots=True)
class Repair:
    """What was changed in one variant to keep it inside the limits and free of self-collision."""

    motion: str
    yaw_index: int  # the variant; -1 for a clip being made (retargeted, solved by IK)
    kind: str  # "yaw_clamped" | "yaw_reduced" | "arm_lifted" | "way_routed" | "unrepaired"
    detail: str


def sampled_collisions(
    robot: RobotModel, clip: Clip, rate: float = COLLISION_RATE, within: tuple[float, float] | None = None
) -> list[tuple[float, str, str]]:
    """(clip time, link, link) for every sample (`within` a stretch of clip time) where two links
    are closer than the margin."""
    times, positions = _samples(clip, rate, within)
    return [
        (float(t), a, b) for t, q in zip(times, positions, strict=True) for a, b, _ in robot.collisions(q)
    ]


def _samples(clip: Clip, rate: float, within: tuple[float, float] | None) -> tuple[np.ndarray, np.ndarray]:
    """The clip's collision sample times (`within` a stretch of clip time) and joint positions."""
    times = clip.sample_times(rate)
    if within is not None:
        times = times[(times >= within[0]) & (times <= within[1])]
    return times, clip.sample(times)[0]


def _yaw_variant(robot: RobotModel, clip: Clip, index: int, offset: float) -> tuple[Clip, list[Repair]]:
    column = robot.heading_index
    yaw = clip.sample(clip.sample_times())[0][:, column]
    # the peaks between the samples may reach a little further than the samples
    low = robot.lower[column] + YAW_LIMIT_MARGIN - yaw.min()
    high = robot.upper[column] - YAW_LIMIT_MARGIN - yaw.max()
    applied = min(max(offset, low), high)
    repairs = []
    if applied != offset:
        repairs.append(
            Repair(
                clip.name,
                index,
                "yaw_clamped",
                f"{robot.heading_joint} offset {offset:+.3f} rad clamped to {applied:+.3f}",
            )
        )
    offsets = np.zeros(len(robot.joints))
    offsets[column] = applied
    return clip.shifted(offsets), repairs


def _lift(
    robot: RobotModel, clip: Clip, column: int, links: frozenset[str], rows: np.ndarray, sign: float
) -> tuple[float, Clip] | None:
    """The smallest turn of one repair joint, by `sign`, over the keyframes `rows` that leaves none of
    `links` touching (the turn and the clip), or None."""
    lo, hi = int(rows.min()), int(rows.max())
    before = clip.keyframes
    for lift in REPAIR_LIFTS:
        keyframes = clip.keyframes.copy()
        keyframes[rows, column] = np.clip(
            keyframes[rows, column] + sign * lift, robot.lower[column], robot.upper[column]
        )
        if np.array_equal(keyframes, before):  # at the joint's limit: turning further changes nothing
            return None
        before = keyframes
        try:
            candidate = clip.refit(keyframes, robot)
        except ValueError:  # turned this far, the curve between keyframes leaves the limits
            return None
        # the moved keyframes change the curve up to two keyframes on (through the velocities and
        # accelerations at their neighbours): check that stretch
        last_row = len(candidate.times) - 1
        changed = (float(candidate.times[max(lo - 2, 0)]), float(candidate.times[min(hi + 2, last_row)]))
        if not _touches(robot, candidate, links, within=None if clip.loop else changed):
            return sign * lift, candidate
    return None


def _touches(
    robot: RobotModel, clip: Clip, links: frozenset[str], within: tuple[float, float] | None
) -> bool:
    """Whether any of `links` touches at a collision sample `within` a stretch of clip time: asked
    sample by sample, as most lifts tried still touch and need not be sampled to the end."""
    positions = _samples(clip, COLLISION_RATE, within)[1]
    return any(a in links or b in links for q in positions for a, b, _ in robot.collisions(q))


def _first_lift(
    robot: RobotModel, clip: Clip, links: frozenset[str], rows: np.ndarray, ways: list[tuple[str, float]]
) -> tuple[str, float, Clip] | None:
    """The first of `ways` (joint, sign) whose lift over the keyframes `rows` clears `links`: the
    joint, its turn and the lifted clip."""
    for turned, way in ways:
        lifted = _lift(robot, clip, robot.joint_names.index(turned), links, rows, way)
        if lifted is not None:
            return turned, *lifted
    return None


def _meets_its_ends(robot: RobotModel, clip: Clip, lifted: Clip) -> bool:
    """Whether the ways from the clip's first keyframe to the lifted one, and from the lifted last
    keyframe to the clip's, keep clear of the body (as the player plans them)."""
    from masquerade.actions.transitions import TransitionPlanner, route_collisions

    planner = TransitionPlanner(robot)
    still = np.zeros(len(robot.joints))
    ends = ((clip.keyframes[0], lifted.keyframes[0]), (lifted.keyframes[-1], clip.keyframes[-1]))
    return not any(
        route_collisions(robot, planner.plan((a, still, still), (b, still, still)))
        for a, b in ends
        if not np.array_equal(a, b)
    )


def arm_joints_besides(robot: RobotModel, joint: str) -> list[str]:
    """The shoulder and elbow joints of the arm a repair joint turns, but that one: tried in turn
    when turning it cannot clear a touch (a forearm turned into the hips with the waist)."""
    from masquerade.actions.gestures import shoulder_to_elbow

    below = robot.links_below(joint)
    for hand in robot.hands.values():
        if hand in below:
            return [j for j in shoulder_to_elbow(robot, hand) if j != joint]
    return []


def lift_arms_clear(robot: RobotModel, clip: Clip, index: int) -> tuple[Clip, list[Repair]]:
    """Turn each arm's repair joint away from the body over the keyframes around its collisions until
    none is left: the configured way first, then the other (a hand that dips into the base on its
    way up clears by turning the other way), then the arm's other shoulder and elbow joints."""
    repairs: list[Repair] = []
    touching = sampled_collisions(robot, clip)
    for joint, sign in robot.repair_joints.items():
        links = robot.links_below(joint)
        hits = [t for t, a, b in touching if a in links or b in links]
        if not hits:
            continue
        first, last = min(hits) - REPAIR_PAD, max(hits) + REPAIR_PAD
        # the keyframes bracketing the touching stretch, so every touching segment moves
        lo = max(int(np.searchsorted(clip.times, first, "right")) - 1, 0)
        hi = min(int(np.searchsorted(clip.times, last, "left")), len(clip.times) - 1)
        rows = np.arange(lo, hi + 1)
        if clip.loop and (lo == 0 or hi == len(clip.times) - 1):
            rows = np.union1d(rows, [0, len(clip.times) - 1])  # a loop's last keyframe is its first
        ways = [(joint, sign), (joint, -sign)]
        ways += [(other, way) for other in arm_joints_besides(robot, joint) for way in (1.0, -1.0)]
        repaired = _first_lift(robot, clip, links, rows, ways)
        # a motion's ends are where transitions meet it: lifted so far that the way back to where they
        # were touches (ARMAR-6's, turned out 1 rad, could not get back to rest past its platform),
        # the keyframes between are lifted instead where that clears the touch
        between = rows[(rows > 0) & (rows < len(clip.times) - 1)]
        if (
            repaired is not None
            and 0 < len(between) < len(rows)
            and not _meets_its_ends(robot, clip, repaired[2])
        ):
            inner = _first_lift(robot, clip, links, between, ways)
            if inner is not None:
                repaired, lo, hi = inner, int(between.min()), int(between.max())
        if repaired is None:
            repairs.append(
                Repair(clip.name, index, "unrepaired", f"{joint}: still touching at {hits[0]:.2f} s")
            )
            continue
        turned, turn, clip = repaired
        touching = sampled_collisions(robot, clip)
        detail = f"{turned} {turn:+.2f} rad on keyframes {lo}..{hi} ({first:.2f}-{last:.2f} s)"
        repairs.append(Repair(clip.name, index, "arm_lifted", detail))
    arms = frozenset().union(*map(robot.links_below, robot.repair_joints))
    beside = next(((t, a, b) for t, a, b in touching if a not in arms and b not in arms), None)
    if beside is not None:  # no arm's repair joint moves either link: a head bowed onto the chest
        t, a, b = beside
        repairs.append(Repair(clip.name, index, "unrepaired", f"{a} touches {b} at {t:.2f} s"))
    return clip, repairs


def follow_clear_ways(robot: RobotModel, clip: Clip, plan: bool = False) -> tuple[Clip, list[float]]:
    """The clip held to ways clear of the body between its keyframes wherever its curve between two
    touches the body, and the clip times where it was: where the straight way between them is clear,
    a keyframe is put half way along it, again and again (the curve bends away from the straight way
    by how each joint speeds up and slows down: Movo's upper arm, swinging from rest to its face,
    met its pan-tilt base); with `plan`, where it is not and both keyframes are clear, the poses of
    a way round the body the sampling planner finds (`way_planner`) are put between them. Halved, not
    filled with keyframes: each short stretch between them must slow down for its jerk, and a dozen
    of them tripled Movo's motion."""
    # the joints the planner may move: not a base turned for the heading, which turns the whole body
    free = np.ones(len(robot.joints), dtype=bool)
    if robot.heading_by == "base":
        free[robot.heading_index] = False
    routed: list[float] = []
    for _ in range(STRAIGHTENINGS):
        touching = sampled_collisions(robot, clip)
        last = len(clip.times) - 2  # a touch at the clip's end is on its last stretch
        spans = sorted({min(int(np.searchsorted(clip.times, t, "right")) - 1, last) for t, _, _ in touching})
        keyframes, authored = list(clip.keyframes), list(clip.authored)
        for span in reversed(spans):
            a, b = clip.keyframes[span], clip.keyframes[span + 1]
            start, end = clip.authored[span], clip.authored[span + 1]
            if np.linalg.norm(b - a) > STRAIGHT_SPACING and clear_way(robot, a, b):
                passed = [(a + b) / 2]
            elif (
                plan
                and np.array_equal(a[~free], b[~free])
                and not (robot.collisions(a) or robot.collisions(b))
            ):

                def at(moved: np.ndarray, a: np.ndarray = a) -> np.ndarray:
                    q = a.copy()
                    q[free] = moved
                    return q

                lower, upper = robot.lower[free], robot.upper[free]
                found = plan_way(
                    lambda moved: not robot.collisions(at(moved)), a[free], b[free], lower, upper
                )
                passed = [] if found is None else [at(moved) for moved in found]
            else:
                passed = []
            shares = np.arange(1, len(passed) + 1) / (len(passed) + 1)
            keyframes[span + 1 : span + 1] = passed
            authored[span + 1 : span + 1] = list(start + (end - start) * shares)
            routed += [float(clip.times[span])] if passed else []
        if len(keyframes) == len(clip.keyframes):
            break
        try:
            clip = Clip.fit(clip.name, np.array(authored), np.array(keyframes), robot, clip.loop, clip.source)
        except ValueError:  # a curve that leaves the limits: repaired as it was
            break
    return clip, routed


def clear_way(robot: RobotModel, a: np.ndarray, b: np.ndarray) -> bool:
    """Whether the straight way between two joint vectors keeps clear of the body (sampled)."""
    return not any(
        robot.collisions(a + (b - a) * share) for share in np.linspace(0.0, 1.0, WAY_CHECKS + 2)[1:-1]
    )


def _clear_variant(robot: RobotModel, clip: Clip, index: int, offset: float) -> tuple[Clip, list[Repair]]:
    """The clip turned by `offset`, its arms lifted clear; turned less far where it still touches
    (a head that faces people, turned far and bowed, meets the chest: the OpenLoong's); where that
    leaves it touching, turned as far as asked and held to ways round the body (`follow_clear_ways`),
    then its arms lifted clear."""
    offsets = list(dict.fromkeys(offset * share for share in VARIANT_SHARES))  # straight ahead: one
    for tried in offsets:
        variant, changes = _yaw_variant(robot, clip, index, tried)
        variant, lifted = lift_arms_clear(robot, variant, index)
        unrepaired = [r for r in lifted if r.kind == "unrepaired"]
        if not unrepaired or tried == offsets[-1]:
            break
        touched = unrepaired[0].detail
    if unrepaired:
        turned, turning = _yaw_variant(robot, clip, index, offset)
        routed, at = follow_clear_ways(robot, turned, plan=True)
        if at:
            routed, routed_lifts = lift_arms_clear(robot, routed, index)
            if not any(r.kind == "unrepaired" for r in routed_lifts):
                where = ", ".join(f"{t:.2f}" for t in sorted(set(at)))
                held = Repair(
                    clip.name, index, "way_routed", f"held to ways clear of the body from {where} s"
                )
                return routed, [*turning, held, *routed_lifts]
    if tried != offset:
        detail = f"{robot.heading_joint} offset {offset:+.3f} rad reduced to {tried:+.3f} ({touched})"
        changes.append(Repair(clip.name, index, "yaw_reduced", detail))
    return variant, changes + lifted


class ActionLibrary:
    """Clips by motion name and their yaw variants, ready to play."""

    def __init__(
        self,
        robot: RobotModel,
        clips: dict[str, Clip],
        yaw_offsets: Sequence[float] = YAW_OFFSETS,
        made: Sequence[Repair] = (),
    ):
        """`made`: what was changed while the clips were made (solved, retargeted)."""
        self.robot = robot
        self.clips = dict(clips)
        self.yaw_offsets = tuple(yaw_offsets)
        self.variants: dict[tuple[str, int], Clip] = {}
        # the variants no repair cleared, with their first touch (clip time, link, link): never played
        self.touching: dict[tuple[str, int], tuple[float, str, str]] = {}
        repairs: list[Repair] = list(made)
        for name, clip in self.clips.items():
            for index, offset in enumerate(self.yaw_offsets):
                variant, changes = _clear_variant(robot, clip, index, offset)
                self.variants[name, index] = variant
                repairs += changes
                unrepaired = any(change.kind == "unrepaired" for change in changes)
                if unrepaired and (touches := sampled_collisions(robot, variant)):
                    self.touching[name, index] = touches[0]
        self.repairs = tuple(repairs)

    @property
    def motion_names(self) -> tuple[str, ...]:
        return tuple(self.clips)

    def clip(self, motion: str, yaw_index: int) -> Clip:
        """The variant to play; an unknown motion or yaw index is a ValueError naming the choices."""
        if motion not in self.clips:
            raise ValueError(f"unknown motion {motion!r}; one of: {', '.join(self.clips)}")
        if not 0 <= yaw_index < len(self.yaw_offsets):
            raise ValueError(f"yaw index {yaw_index} outside 0..{len(self.yaw_offsets) - 1}")
        return self.variants[motion, yaw_index]

    def nearest_variant(self, heading: float) -> int:
        """The yaw variant turning the body closest to a heading (rad, body frame: 0 = straight
        ahead of the body, + = its left); the offsets count the other way when the heading joint's
        positive direction turns the body right."""
        wrapped = math.atan2(math.sin(heading), math.cos(heading))
        turn = self.robot.heading_turn
        return min(range(len(self.yaw_offsets)), key=lambda i: abs(turn * self.yaw_offsets[i] - wrapped))


def load_library(
    robot: RobotModel | str | Path = "default",
    folder: Path | None = None,
    motion_names: Sequence[str] | None = None,
) -> ActionLibrary:
    """The library of a robot: its own clips, its config's `motion_overrides` over them, and the other
    motions of `motion_names` (default: the default vocabulary's) solved by IK from their body-term
    descriptions."""
    from masquerade.actions.gesture_ik import GestureSolver
    from masquerade.actions.gestures import gesture

    model = robot if isinstance(robot, RobotModel) else load_robot(robot)
    if motion_names is None:
        from masquerade.vocabulary import default_vocabulary

        motion_names = default_vocabulary().motion_names
    unknown_overrides = sorted(set(model.config.motion_overrides) - set(motion_names))
    if unknown_overrides:
        raise InputError(
            f"{model.config_path}: motion_overrides: {', '.join(unknown_overrides)} not a motion "
            f"(one of: {', '.join(motion_names)})"
        )
    clips = load_clips(model, folder) | override_clips(model)
    missing = [name for name in motion_names if name not in clips]
    unknown = [name for name in missing if gesture(name) is None]
    if unknown:
        raise InputError(f"robot {model.name}: no clip and no body-term description for {', '.join(unknown)}")
    made: list[Repair] = []
    if missing:
        solver = GestureSolver(model)
        for name in missing:
            described = gesture(name)
            assert described is not None
            try:
                clips[name] = solver.solve(described)
            except ValueError as error:
                raise InputError(str(error)) from None
        made = solver.held
    ordered = {name: clips[name] for name in (*motion_names, *sorted(set(clips) - set(motion_names)))}
    return ActionLibrary(model, ordered, made=made)
