"""Cameras: where one sits on the robot, and its pinhole intrinsics, shared by the image converters."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

# Optical frame (x right, y down, z out of the lens) → a REP-103 camera link (x forward, y left, z up).
OPTICAL_TO_LINK = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


@dataclass(frozen=True, slots=True)
class CameraPose:
    """The camera link's pose in the robot base frame (the body frame: x the body's front):
    position (m) and roll, pitch, yaw (rad)."""

    position: tuple[float, float, float] = (0.0, 0.0, 1.2)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def rotation(self) -> np.ndarray:
        """Camera link → base rotation (extrinsic x-y-z, the URDF convention)."""
        return Rotation.from_euler("xyz", self.rpy).as_matrix()

    def optical_to_base(self, points: np.ndarray) -> np.ndarray:
        """(N, 3) points in the optical frame → the robot base frame."""
        return np.asarray(points) @ (self.rotation @ OPTICAL_TO_LINK).T + np.asarray(self.position)

    def link_to_base(self, points: np.ndarray) -> np.ndarray:
        """(N, 3) points in the REP-103 camera link frame → the robot base frame."""
        return np.asarray(points) @ self.rotation.T + np.asarray(self.position)


@dataclass(frozen=True, slots=True)
class Intrinsics:
    """Pinhole intrinsics in pixels."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    @classmethod
    def from_fov(cls, width: int, height: int, horizontal_fov: float) -> Intrinsics:
        """Square pixels and a centred principal point, from the horizontal field of view (rad)."""
        f = width / 2 / np.tan(horizontal_fov / 2)
        return cls(f, f, width / 2, height / 2, width, height)

    def back_project(
        self, u: np.ndarray | float, v: np.ndarray | float, depth: np.ndarray | float
    ) -> np.ndarray:
        """Pixels (u right, v down) at depth (m along the optical axis) → (N, 3) optical-frame points."""
        depth = np.asarray(depth, dtype=float)
        return np.stack([(u - self.cx) / self.fx * depth, (v - self.cy) / self.fy * depth, depth], axis=-1)
