"""Synthetic but realistic runtime events for the viewer tests: a session, a person, the robot moving."""

from __future__ import annotations

import math
from pathlib import Path

from masquerade.events import (
    DecisionEvent,
    FaceEvent,
    FrameEvent,
    JointsEvent,
    PersonFrame,
    SessionStart,
)

HERE = Path(__file__).resolve().parent
ROBOT_URDF = HERE / "robot.urdf"
WAVING = "raised_hands=1;distance=close;gaze=gaze;hand_velocity=waving;approaching=static"
PASSING = "raised_hands=0;distance=far;gaze=no_gaze;hand_velocity=not_waving;approaching=static"
DATABASE = {
    "format": "masquerade.behavior/1",
    "persona": {"name": "Test", "description": "a test persona"},
    "states": [
        {"name": "read_book", "motion": "read_book", "face": "reading_book"},
        {"name": "greet", "motion": "wave_hand_big", "face": "smile"},
        {"name": "grumble", "motion": "cross_arms", "face": "angry"},
    ],
    "initial_state": "read_book",
    "transitions": {
        "read_book": {WAVING: "greet", PASSING: "read_book", "nobody": "read_book"},
        "greet": {WAVING: {"greet": 0.6, "grumble": 0.4}, PASSING: "read_book", "nobody": "read_book"},
        "grumble": {WAVING: "grumble", PASSING: "read_book", "nobody": "read_book"},
    },
}
JOINTS = ("head_yaw", "left_shoulder_pitch", "right_shoulder_pitch")


def session_start(t: float = 0.0, urdf: Path = ROBOT_URDF) -> SessionStart:
    return SessionStart(t=t, persona="Test", robot_urdf=str(urdf), source="sim:test", database=DATABASE)


def standing_person(
    person: str = "7", x: float = 1.6, y: float = 0.3, wave_phase: float | None = None
) -> dict[str, tuple[float, float, float]]:
    """Keypoints of an adult facing the robot (robot base frame); a wave lifts and swings the left wrist."""
    side = 0.19
    points = {
        "nose": (x - 0.1, y, 1.62),
        "left_eye": (x - 0.08, y - 0.035, 1.66),
        "right_eye": (x - 0.08, y + 0.035, 1.66),
        "left_ear": (x, y - 0.075, 1.64),
        "right_ear": (x, y + 0.075, 1.64),
        "neck": (x, y, 1.48),
        "left_shoulder": (x, y - side, 1.42),
        "right_shoulder": (x, y + side, 1.42),
        "left_elbow": (x, y - side - 0.05, 1.15),
        "right_elbow": (x, y + side + 0.05, 1.15),
        "left_wrist": (x - 0.05, y - side - 0.05, 0.9),
        "right_wrist": (x - 0.05, y + side + 0.05, 0.9),
        "left_hip": (x, y - 0.13, 0.95),
        "right_hip": (x, y + 0.13, 0.95),
        "pelvis": (x, y, 0.95),
    }
    if wave_phase is not None:
        points["left_elbow"] = (x - 0.05, y - side - 0.2, 1.45)
        points["left_wrist"] = (x - 0.1, y - side - 0.2 + 0.12 * math.sin(wave_phase), 1.75)
    return points


def frame(t: float, waving: bool, person: str = "7") -> FrameEvent:
    keypoints = standing_person(person, wave_phase=t * 8.0 if waving else None)
    curiosity = 0.8 if waving else 0.2
    who = PersonFrame(
        id=person,
        keypoints=keypoints,
        observation=WAVING if waving else PASSING,
        curiosity=curiosity,
        refined_curiosity=curiosity * 0.9,
        heading=math.atan2(keypoints["neck"][1], keypoints["neck"][0]),
    )
    return FrameEvent(t=t, people=(who,), person_of_interest=person)


def decision(t: float, previous: str, state: str, motion: str, face: str) -> DecisionEvent:
    return DecisionEvent(
        t=t,
        previous_state=previous,
        state=state,
        motion=motion,
        face=face,
        trigger="observation_change",
        person="7",
        observation=WAVING,
        reason=f"person 7 waves from close by: {previous} → {state}",
        heading=0.18,
    )


def joints(t: float, lift: float) -> JointsEvent:
    return JointsEvent(t=t, names=JOINTS, positions=(0.18, -lift, -0.2))


def face(t: float, name: str) -> FaceEvent:
    return FaceEvent(t=t, face=name, emoji="")
