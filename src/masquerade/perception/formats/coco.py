"""COCO-17 keypoints (pixels, from any 2D detector) with depth → `Skeleton` in the robot base frame."""

from __future__ import annotations

import numpy as np

from masquerade.perception.formats.camera import CameraPose, Intrinsics
from masquerade.perception.skeleton import Skeleton

COCO_17 = (
    "nose", "left_eye", "right_eye", "left_ear", "right_ear", "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hip", "right_hip",
    "left_knee", "right_knee", "left_ankle", "right_ankle",
)  # fmt: skip


def from_coco(
    keypoints: np.ndarray,
    intrinsics: Intrinsics,
    *,
    depth: np.ndarray | float,
    camera: CameraPose | None = None,
    depth_scale: float = 1.0,
    person_id: str | None = None,
    min_score: float = 0.3,
) -> Skeleton:
    """(17, 2|3) pixel keypoints (x, y[, score]) and a depth: one value, one per keypoint, or an
    aligned depth image (`depth_scale` m per unit, e.g. 0.001 for millimetres)."""
    points = np.asarray(keypoints, dtype=float)
    if points.shape[0] != len(COCO_17):
        raise ValueError(f"COCO has {len(COCO_17)} keypoints, got {points.shape[0]}")
    u, v = points[:, 0], points[:, 1]
    score = points[:, 2] if points.shape[1] > 2 else np.ones(len(points))
    depth_array = np.asarray(depth, dtype=float)
    if depth_array.ndim == 2:
        inside = np.isfinite(u) & np.isfinite(v) & (u >= 0) & (v >= 0)
        inside &= (u < depth_array.shape[1]) & (v < depth_array.shape[0])
        z = np.zeros(len(points))
        z[inside] = depth_array[v[inside].astype(int), u[inside].astype(int)]
    else:
        z = np.broadcast_to(depth_array, (len(points),)).astype(float)
    z = z * depth_scale
    keep = (score >= min_score) & (z > 0) & np.isfinite(z)
    base = (camera or CameraPose()).optical_to_base(intrinsics.back_project(u, v, z))
    pairs = [(name, base[i]) for i, name in enumerate(COCO_17[:13]) if keep[i]]
    for name, (a, b) in (("pelvis", (11, 12)), ("neck", (5, 6))):
        if keep[a] and keep[b]:
            pairs.append((name, (base[a] + base[b]) / 2))
    return Skeleton.from_points(person_id, pairs)
