"""The action library: every clip in 7 waist-yaw variants, each checked and, where needed, repaired.

The paper (§III-F) turns the robot toward the person by offsetting the waist yaw of every motion
by θ_w = -π/3 + π·i/9, i = 0..6, with collision handling, giving 13 × 7 = 91 motions; at run time
the person's heading picks the nearest variant. Here each variant is checked against the joint
limits (a yaw that would leave them is clamped) and for self-collision with the URDF collision
geometry (an arm that touches the body is lifted away from it over the touching stretch).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from masquerade.actions.clips import Clip, load_clips
from masquerade.actions.robot import RobotModel, load_robot
from masquerade.io import InputError

YAW_OFFSETS = tuple(-math.pi / 3 + math.pi * i / 9 for i in range(7))
COLLISION_RATE = 25.0  # Hz: self-collision samples along a clip
REPAIR_STEP = 0.05  # rad added to a repair joint per attempt
REPAIR_MAX = 1.0  # rad: give up lifting an arm beyond this
REPAIR_PAD = 0.5  # s: the lift starts and ends this long around the touching stretch


@dataclass(frozen=True, slots=True)
class Repair:
    """What was changed in one variant to keep it inside the limits and free of self-collision."""

    motion: str
    yaw_index: int  # the variant; -1 for a clip being made (retargeting)
    kind: str  # "yaw_clamped" | "arm_lifted" | "unrepaired"
    detail: str


def sampled_collisions(
    robot: RobotModel, clip: Clip, rate: float = COLLISION_RATE
) -> list[tuple[float, str, str]]:
    """(clip time, link, link) for every sample where two links are closer than the margin."""
    times = clip.sample_times(rate)
    positions = clip.sample(times)[0]
    return [
        (float(t), a, b) for t, q in zip(times, positions, strict=True) for a, b, _ in robot.collisions(q)
    ]


def _yaw_variant(robot: RobotModel, clip: Clip, index: int, offset: float) -> tuple[Clip, list[Repair]]:
    column = robot.waist_yaw_index
    yaw = clip.sample(clip.sample_times())[0][:, column]
    low, high = robot.lower[column] - yaw.min(), robot.upper[column] - yaw.max()
    applied = min(max(offset, low), high)
    repairs = []
    if applied != offset:
        repairs.append(
            Repair(
                clip.name,
                index,
                "yaw_clamped",
                f"waist yaw offset {offset:+.3f} rad clamped to {applied:+.3f}",
            )
        )
    offsets = np.zeros(len(robot.joints))
    offsets[column] = applied
    return clip.shifted(offsets), repairs


def lift_arms_clear(robot: RobotModel, clip: Clip, index: int) -> tuple[Clip, list[Repair]]:
    """Raise each arm's repair joint over the keyframes around its collisions until none is left."""
    repairs: list[Repair] = []
    touching = sampled_collisions(robot, clip)
    for joint in robot.repair_joints:
        links = robot.links_below(joint)
        column = robot.joint_names.index(joint)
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
        for step in range(1, int(REPAIR_MAX / REPAIR_STEP) + 1):
            keyframes = clip.keyframes.copy()
            keyframes[rows, column] = np.minimum(
                keyframes[rows, column] + step * REPAIR_STEP, robot.upper[column]
            )
            candidate = clip.refit(keyframes, robot)
            remaining = sampled_collisions(robot, candidate)
            if not any(a in links or b in links for _, a, b in remaining):
                lift = step * REPAIR_STEP
                detail = f"{joint} +{lift:.2f} rad on keyframes {lo}..{hi} ({first:.2f}-{last:.2f} s)"
                repairs.append(Repair(clip.name, index, "arm_lifted", detail))
                clip, touching = candidate, remaining
                break
        else:
            repairs.append(
                Repair(clip.name, index, "unrepaired", f"{joint}: still touching at {hits[0]:.2f} s")
            )
    return clip, repairs


class ActionLibrary:
    """Clips by motion name and their yaw variants, ready to play."""

    def __init__(self, robot: RobotModel, clips: dict[str, Clip], yaw_offsets: Sequence[float] = YAW_OFFSETS):
        self.robot = robot
        self.clips = dict(clips)
        self.yaw_offsets = tuple(yaw_offsets)
        self.variants: dict[tuple[str, int], Clip] = {}
        repairs: list[Repair] = []
        for name, clip in self.clips.items():
            for index, offset in enumerate(self.yaw_offsets):
                variant, changes = _yaw_variant(robot, clip, index, offset)
                variant, lifted = lift_arms_clear(robot, variant, index)
                self.variants[name, index] = variant
                repairs += changes + lifted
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
        """The yaw variant closest to a heading (rad, base frame, 0 = straight ahead, + = left)."""
        wrapped = math.atan2(math.sin(heading), math.cos(heading))
        return min(range(len(self.yaw_offsets)), key=lambda i: abs(self.yaw_offsets[i] - wrapped))


def load_library(
    robot: RobotModel | str | Path = "default",
    folder: Path | None = None,
    motion_names: Sequence[str] | None = None,
) -> ActionLibrary:
    """The library of a robot from its clip folder; every motion in `motion_names` (default: the
    default vocabulary's) must have a clip."""
    model = robot if isinstance(robot, RobotModel) else load_robot(robot)
    clips = load_clips(model, folder)
    if motion_names is None:
        from masquerade.vocabulary import default_vocabulary

        motion_names = default_vocabulary().motion_names
    missing = [name for name in motion_names if name not in clips]
    if missing:
        raise InputError(f"robot {model.name}: no clip for {', '.join(missing)}")
    return ActionLibrary(
        model, {name: clips[name] for name in (*motion_names, *sorted(set(clips) - set(motion_names)))}
    )
