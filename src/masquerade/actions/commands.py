"""What the action library sends to a robot driver."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class JointCommand:
    """Joint positions (rad), velocities (rad/s) and accelerations (rad/s²) at time t (s)."""

    t: float
    names: tuple[str, ...]
    positions: tuple[float, ...]
    velocities: tuple[float, ...]
    accelerations: tuple[float, ...]


@dataclass(frozen=True, slots=True)
class FaceCommand:
    """The facial expression to show from time t on: the vocabulary name and its emoji."""

    t: float
    face: str
    emoji: str


@dataclass(frozen=True, slots=True)
class JointSpec:
    """One actuated joint and its limits: position (rad), velocity, acceleration and jerk (per second)."""

    name: str
    lower: float
    upper: float
    max_velocity: float
    max_acceleration: float
    max_jerk: float
