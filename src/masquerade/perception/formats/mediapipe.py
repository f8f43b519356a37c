"""MediaPipe Pose (33 landmarks) → `Skeleton` in the robot base frame.

Two ways to 3D, because a plain webcam has no depth:

- `from_world_landmarks`: MediaPipe's world landmarks are metric but centred on the hips. The hip
  centre is put on the camera ray through its image position, at a given depth, else where the
  feet meet the floor (the lowest seen foot point's ray hits z = 0 of the base frame: steady while
  the arms move), else at the depth where the body's metric size matches its size in pixels
  (pinhole: depth = f · metres / pixels; it jumps as the shoulders move, so it comes last).
- `from_image_landmarks`: image landmarks and a depth image aligned with the colour image
  (RealSense-style); each landmark is back-projected from its pixel's depth.

Landmarks with low visibility, outside the image or without depth are left out. `plausible` turns
away detections that are no person: MediaPipe finds bodies in furniture (a table's X-shaped foot, with
presence near 1), but not with a seen head and shoulders of a person's size within reach.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from masquerade.perception.formats.camera import OPTICAL_TO_LINK, CameraPose, Intrinsics
from masquerade.perception.skeleton import Skeleton

LANDMARKS = (
    "nose",
    "left_eye_inner",
    "left_eye",
    "left_eye_outer",
    "right_eye_inner",
    "right_eye",
    "right_eye_outer",
    "left_ear",
    "right_ear",
    "mouth_left",
    "mouth_right",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "left_wrist",
    "right_wrist",
    "left_pinky",
    "right_pinky",
    "left_index",
    "right_index",
    "left_thumb",
    "right_thumb",
    "left_hip",
    "right_hip",
    "left_knee",
    "right_knee",
    "left_ankle",
    "right_ankle",
    "left_heel",
    "right_heel",
    "left_foot_index",
    "right_foot_index",
)
"""MediaPipe Pose landmark order (PoseLandmark enum)."""

_OURS = {name: LANDMARKS.index(name) for name in (
    "nose", "left_eye", "right_eye", "left_ear", "right_ear", "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hip", "right_hip",
)}  # fmt: skip
_LEFT_HIP, _RIGHT_HIP = LANDMARKS.index("left_hip"), LANDMARKS.index("right_hip")
_LEFT_SHOULDER, _RIGHT_SHOULDER = LANDMARKS.index("left_shoulder"), LANDMARKS.index("right_shoulder")
# Segments whose metric length against their pixel length gives the depth: shoulders, hips, torso sides.
_SIZE_SEGMENTS = ((11, 12), (23, 24), (11, 23), (12, 24))

Landmarks = Sequence[Mapping[str, float]] | np.ndarray


def as_array(landmarks: Landmarks) -> np.ndarray:
    """(33, 4) x, y, z, visibility from MediaPipe's landmark objects, dicts or an array."""
    if isinstance(landmarks, np.ndarray):
        array = np.asarray(landmarks, dtype=float)
    else:
        array = np.array(
            [
                [_field(p, "x"), _field(p, "y"), _field(p, "z"), _field(p, "visibility", 1.0)]
                for p in landmarks
            ]
        )
    if array.shape[0] != len(LANDMARKS):
        raise ValueError(f"MediaPipe Pose has {len(LANDMARKS)} landmarks, got {array.shape[0]}")
    if array.shape[1] == 3:
        array = np.hstack([array, np.ones((len(array), 1))])
    return array


def _field(point: object, name: str, default: float | None = None) -> float:
    value = point.get(name, default) if isinstance(point, Mapping) else getattr(point, name, default)
    return float("nan") if value is None else float(value)


def _skeleton(
    optical: np.ndarray, visible: np.ndarray, camera: CameraPose, person_id: str | None
) -> Skeleton:
    base = camera.optical_to_base(optical)
    points = [(name, base[i]) for name, i in _OURS.items() if visible[i]]
    pairs = (
        ("pelvis", (_LEFT_HIP, _RIGHT_HIP)),
        ("neck", (_LEFT_SHOULDER, _RIGHT_SHOULDER)),
        ("left_hand", (LANDMARKS.index("left_index"), LANDMARKS.index("left_pinky"))),
        ("right_hand", (LANDMARKS.index("right_index"), LANDMARKS.index("right_pinky"))),
    )
    for name, (a, b) in pairs:
        if visible[a] and visible[b]:
            points.append((name, (base[a] + base[b]) / 2))
    return Skeleton.from_points(person_id, points)


_FEET = tuple(LANDMARKS.index(n) for n in ("left_heel", "right_heel", "left_foot_index", "right_foot_index"))


def floor_depth(
    image: np.ndarray, world: np.ndarray, intrinsics: Intrinsics, camera: CameraPose, min_visibility: float
) -> float | None:
    """Depth (m) of the hip centre from where the lowest seen foot point meets the floor; None when no
    foot is seen in the image or its ray does not point down to the floor (a camera's own horizon)."""
    seen = [
        i for i in _FEET if image[i, 3] >= min_visibility and 0 <= image[i, 0] <= 1 and 0 <= image[i, 1] <= 1
    ]
    if not seen:
        return None
    foot = max(seen, key=lambda i: image[i, 1])  # the lowest in the image stands on the floor
    u, v = image[foot, 0] * intrinsics.width, image[foot, 1] * intrinsics.height
    ray = camera.rotation @ OPTICAL_TO_LINK @ intrinsics.back_project(u, v, 1.0)  # optical depth 1
    if ray[2] > -0.05:  # within 3° of the horizon: the floor point is too far or behind
        return None
    depth = -camera.position[2] / ray[2]
    return float(depth - world[foot, 2])  # world landmarks: optical axes, origin at the hip centre


def body_depth(image: np.ndarray, world: np.ndarray, intrinsics: Intrinsics) -> float | None:
    """Depth (m) of the body from its metric size against its size in pixels; None when unmeasurable."""
    f = (intrinsics.fx + intrinsics.fy) / 2
    pixels = image[:, :2] * (intrinsics.width, intrinsics.height)
    ratios = []
    for a, b in _SIZE_SEGMENTS:
        metres = np.linalg.norm(world[a, :2] - world[b, :2])
        length = np.linalg.norm(pixels[a] - pixels[b])
        if length > 1.0 and metres > 0.05:
            ratios.append(f * metres / length)
    return float(np.median(ratios)) if ratios else None


_HEAD_AND_SHOULDERS = (LANDMARKS.index("nose"), _LEFT_SHOULDER, _RIGHT_SHOULDER)


def plausible(
    image_landmarks: Landmarks,
    world_landmarks: Landmarks,
    intrinsics: Intrinsics,
    *,
    min_visibility: float = 0.5,
    min_presence: float = 0.5,
    max_depth: float = 8.0,
) -> bool:
    """A person: nose and shoulders seen and present, inside the image, at a size no farther than
    `max_depth` (m) implies (farther, no gesture can be read and MediaPipe's ghosts live there)."""
    image, world = as_array(image_landmarks), as_array(world_landmarks)
    for i in _HEAD_AND_SHOULDERS:
        presence = (
            1.0 if isinstance(image_landmarks, np.ndarray) else _field(image_landmarks[i], "presence", 1.0)
        )
        inside = 0.0 <= image[i, 0] <= 1.0 and 0.0 <= image[i, 1] <= 1.0
        if not (inside and image[i, 3] >= min_visibility and presence >= min_presence):
            return False
    depth = body_depth(image, world, intrinsics)
    return depth is not None and depth <= max_depth


def from_world_landmarks(
    world_landmarks: Landmarks,
    image_landmarks: Landmarks,
    intrinsics: Intrinsics,
    *,
    camera: CameraPose | None = None,
    depth: float | None = None,
    person_id: str | None = None,
    min_visibility: float = 0.5,
) -> Skeleton:
    """World landmarks placed at `depth` (m), or at the depth the body's size implies when None."""
    world, image = as_array(world_landmarks), as_array(image_landmarks)
    visible = (world[:, 3] >= min_visibility) & np.isfinite(world[:, :3]).all(axis=1)
    camera = camera or CameraPose()
    if depth is None:
        depth = floor_depth(image, world, intrinsics, camera, min_visibility)
    if depth is None:
        depth = body_depth(image, world, intrinsics)
    hips = image[[_LEFT_HIP, _RIGHT_HIP], :2].mean(axis=0) * (intrinsics.width, intrinsics.height)
    if depth is None or not np.isfinite(depth) or depth <= 0 or not np.isfinite(hips).all():
        return Skeleton(person_id, {})
    # MediaPipe's world frame has the optical frame's axes (x right, y down, z away) at the hip centre.
    hip_centre = intrinsics.back_project(hips[0], hips[1], depth)
    return _skeleton(hip_centre + world[:, :3], visible, camera, person_id)


def from_image_landmarks(
    image_landmarks: Landmarks,
    depth_image: np.ndarray,
    intrinsics: Intrinsics,
    *,
    camera: CameraPose | None = None,
    depth_scale: float = 0.001,
    person_id: str | None = None,
    min_visibility: float = 0.5,
) -> Skeleton:
    """Image landmarks back-projected through an aligned depth image (`depth_scale` m per unit)."""
    image = as_array(image_landmarks)
    u = image[:, 0] * intrinsics.width
    v = image[:, 1] * intrinsics.height
    inside = np.isfinite(u) & np.isfinite(v) & (u >= 0) & (v >= 0)
    inside &= (u < depth_image.shape[1]) & (v < depth_image.shape[0])
    depth = np.zeros(len(image))
    rows, columns = v[inside].astype(int), u[inside].astype(int)
    depth[inside] = depth_image[rows, columns].astype(float) * depth_scale
    visible = inside & (image[:, 3] >= min_visibility) & (depth > 0) & np.isfinite(depth)
    return _skeleton(intrinsics.back_project(u, v, depth), visible, camera or CameraPose(), person_id)
