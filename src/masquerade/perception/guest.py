"""A person as the behaviour engine sees them: the output of perception for one frame."""

from __future__ import annotations

from dataclasses import dataclass

from masquerade.vocabulary import Observation


@dataclass(frozen=True, slots=True)
class Guest:
    """One tracked person at one instant.

    `curiosity` is the raw Φ(p) of equation (5), habituation included; turn-taking refines it.
    `heading` is atan2(y, x) of the person in the robot base frame (REP-103: 0 straight ahead,
    positive to the robot's left), the direction the robot turns its waist to face them.
    """

    id: str
    observation: Observation
    curiosity: float
    heading: float
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
