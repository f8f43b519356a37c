"""The one body type of perception: named keypoints in the robot base frame.

Every converter (ZED, MediaPipe, COCO, BVH, recordings, the simulator) produces `Skeleton`s in
ROS REP-103 (x forward, y left, z up), metres, from the robot base: the robot's body frame, whose
x is the body's front whichever way its URDF's base frame faces (`RobotModel.to_body`). A keypoint
the source did not see is absent from the mapping, never NaN: `Skeleton.from_points` drops
non-finite values.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from types import MappingProxyType

Point = tuple[float, float, float]

KEYPOINTS = (
    "nose",
    "left_eye",
    "right_eye",
    "left_ear",
    "right_ear",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "left_wrist",
    "right_wrist",
    "left_hip",
    "right_hip",
    "neck",
    "pelvis",
    "left_hand",
    "right_hand",
)
"""The keypoint names of DESIGN.md; converters map their layouts onto these.

`left_hand`/`right_hand` (where the fingers are) extend DESIGN.md's list: a wave often turns the hand
about a still wrist, so the hand shows it when the wrist does not. Sources without hands omit them.
"""

# Where a person "is" for tracking and heading: the first of these that the source gives.
_ANCHORS = (("pelvis",), ("left_hip", "right_hip"), ("neck",), ("left_shoulder", "right_shoulder"), ("nose",))


def mean_point(points: list[Point]) -> Point:
    n = len(points)
    return (sum(p[0] for p in points) / n, sum(p[1] for p in points) / n, sum(p[2] for p in points) / n)


@dataclass(frozen=True, slots=True)
class Skeleton:
    """One person's keypoints (robot base frame, metres); `id` is the source's track id, if it has one."""

    id: str | None
    keypoints: Mapping[str, Point]

    @classmethod
    def from_points(cls, id: str | None, points: Iterable[tuple[str, Iterable[float]]]) -> Skeleton:
        """Build from (name, xyz) pairs, dropping any point that is not three finite numbers."""
        kept: dict[str, Point] = {}
        isfinite = math.isfinite
        for name, xyz in points:
            values = tuple(map(float, xyz))
            if len(values) == 3 and isfinite(values[0]) and isfinite(values[1]) and isfinite(values[2]):
                kept[name] = values
        return cls(id, MappingProxyType(kept))

    def anchor(self) -> Point | None:
        """The point that stands for the whole person: pelvis, hip centre, neck, shoulder centre or nose."""
        kp = self.keypoints
        pelvis = kp.get("pelvis")
        if pelvis is not None:
            return pelvis
        for names in _ANCHORS[1:]:
            if all(name in kp for name in names):
                return mean_point([kp[name] for name in names])
        return mean_point(list(kp.values())) if kp else None

    def as_json(self) -> dict[str, object]:
        """The person object of the JSONL recording format."""
        return {"id": self.id, "keypoints": {name: list(p) for name, p in self.keypoints.items()}}


@dataclass(frozen=True, slots=True)
class Frame:
    """Everyone a source saw at time `t` (seconds on the source's clock)."""

    t: float
    skeletons: tuple[Skeleton, ...]
