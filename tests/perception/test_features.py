from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masquerade.perception.config import PerceptionConfig
from masquerade.perception.features import PersonFeatures, gaze_function, hysteresis
from masquerade.perception.skeleton import Point


def standing(x: float, y: float = 0.0, facing: float | None = None, right_wrist: Point | None = None) -> dict:
    """A person at (x, y), face toward `facing` (rad, default: toward the robot), arms down."""
    yaw = math.atan2(-y, -x) if facing is None else facing
    fx, fy = math.cos(yaw), math.sin(yaw)
    lx, ly = -fy, fx

    def at(forward: float, left: float, z: float) -> Point:
        return (x + forward * fx + left * lx, y + forward * fy + left * ly, z)

    return {
        "nose": at(0.10, 0, 1.58),
        "left_eye": at(0.08, 0.032, 1.62),
        "right_eye": at(0.08, -0.032, 1.62),
        "left_shoulder": at(0, 0.19, 1.42),
        "right_shoulder": at(0, -0.19, 1.42),
        "left_elbow": at(0, 0.22, 1.14),
        "right_elbow": at(0, -0.22, 1.14),
        "left_wrist": at(0, 0.22, 0.88),
        "right_wrist": right_wrist or at(0, -0.22, 0.88),
        "neck": at(0, 0, 1.45),
        "pelvis": at(0, 0, 0.95),
    }


def test_hysteresis_holds_inside_the_band() -> None:
    assert hysteresis(1.06, 1.0, 0.1, False) is True
    assert hysteresis(1.04, 1.0, 0.1, False) is False
    assert hysteresis(0.96, 1.0, 0.1, True) is True
    assert hysteresis(0.94, 1.0, 0.1, True) is False


def test_distance_does_not_flicker_at_the_threshold() -> None:
    person = PersonFeatures(PerceptionConfig(close_distance=1.5, distance_band=0.2))
    readings = [person.update(k / 30, standing(1.6 + 0.05 * (-1) ** k)).close for k in range(30)]
    assert len(set(readings)) == 1  # ±5 cm of jitter around t_d never changes the reading
    near = [person.update(1 + k / 30, standing(1.2)).close for k in range(30)]
    far = [person.update(2 + k / 30, standing(1.8)).close for k in range(30)]
    assert near[-1] and not far[-1]  # a real step across it does, once the depth filter follows


def test_gaze_is_measured_from_the_camera_not_the_base() -> None:
    face = standing(2.0)  # looks along -x, at the base
    nose, left, right = face["nose"], face["left_eye"], face["right_eye"]
    assert gaze_function(nose, left, right, (0.0, 0.0, 1.6)) > 0.8
    off_to_the_side = (0.0, 5.0, 1.6)  # a camera mounted far to the robot's left
    assert gaze_function(nose, left, right, off_to_the_side) < 0.5
    looking = PersonFeatures(PerceptionConfig(camera_position=(0.0, 0.0, 1.6))).update(0.0, face)
    aside = PersonFeatures(PerceptionConfig(camera_position=off_to_the_side)).update(0.0, face)
    assert looking.gaze and not aside.gaze


def test_turned_away_is_no_gaze() -> None:
    assert not PersonFeatures(PerceptionConfig()).update(0.0, standing(2.0, facing=math.pi / 2)).gaze
    assert not PersonFeatures(PerceptionConfig()).update(0.0, standing(2.0, facing=0.0)).gaze  # back turned


def test_a_raised_hand_moving_is_a_wave_and_a_still_one_is_not() -> None:
    waving, still = PersonFeatures(PerceptionConfig()), PersonFeatures(PerceptionConfig())
    for k in range(45):
        t = k / 30
        swing = 0.12 * math.sin(2 * math.pi * 2 * t)
        w = waving.update(t, standing(2.0, right_wrist=(2.0, -0.4 + swing, 1.7)))
        s = still.update(t, standing(2.0, right_wrist=(2.0, -0.4, 1.7)))
    assert w.raised_hands == 1 and w.waving
    assert s.raised_hands == 1 and not s.waving


def test_a_low_hand_moving_is_not_a_wave() -> None:
    person = PersonFeatures(PerceptionConfig())
    for k in range(45):
        t = k / 30
        swing = 0.3 * math.sin(2 * math.pi * t)  # arm swing of a walker, hand at the hip
        features = person.update(t, standing(2.0, right_wrist=(2.0 + swing, -0.22, 0.88)))
        assert features.raised_hands == 0 and not features.waving


def test_approach_and_leave_from_the_torso_track() -> None:
    person = PersonFeatures(PerceptionConfig())
    for k in range(60):
        features = person.update(k / 30, standing(4.0 - 1.0 * k / 30))
    assert features.approaching == "approach" and features.approach_velocity == pytest.approx(1.0, abs=0.05)
    for k in range(60, 120):
        features = person.update(k / 30, standing(2.0))
    assert features.approaching == "static"
    for k in range(120, 180):
        features = person.update(k / 30, standing(2.0 + 0.8 * (k - 120) / 30))
    assert features.approaching == "leave"


def test_missing_keypoints_keep_the_last_value_then_fall_back() -> None:
    config = PerceptionConfig(hold_seconds=1.0)
    person = PersonFeatures(config)
    for k in range(30):
        features = person.update(k / 30, standing(1.0, right_wrist=(1.0, -0.4, 1.7)))
    assert features.close and features.gaze and features.raised_hands == 1
    body_only = {"pelvis": (1.0, 0.0, 0.95)}
    held = person.update(1.5, body_only)  # no face, no hands for half a second: kept
    assert held.gaze and held.raised_hands == 1 and held.close
    fallen = person.update(2.2, body_only)  # more than hold_seconds: documented defaults
    assert not fallen.gaze and fallen.raised_hands == 0 and not fallen.waving and fallen.close
    empty = person.update(3.5, {})
    assert not empty.close and empty.approaching == "static" and math.isinf(empty.distance)


def test_raising_a_hand_in_one_quick_stroke_is_not_a_wave() -> None:
    person = PersonFeatures(PerceptionConfig())
    for k in range(60):
        t = k / 30
        u = min(1.0, t / 0.3)  # the wrist flies from the hip to over the head in 0.3 s, then stays
        wrist = (2.0, -0.22 - 0.2 * u, 0.88 + 0.82 * u)
        features = person.update(t, standing(2.0, right_wrist=wrist))
        assert not features.waving, t
    assert features.raised_hands == 1


def test_a_hand_is_raised_when_its_wrist_is_above_the_nose_as_in_the_paper() -> None:
    def raised(wrist_height: float, config: PerceptionConfig, previous: float | None = None) -> int:
        person = PersonFeatures(config)
        if previous is not None:
            person.update(0.0, standing(2.0, right_wrist=(2.0, -0.25, previous)))
        return person.update(0.1, standing(2.0, right_wrist=(2.0, -0.25, wrist_height))).raised_hands

    paper = PerceptionConfig()  # the nose is at 1.58 m
    assert raised(1.64, paper) == 1 and raised(1.50, paper) == 0  # above the nose; at the chin
    assert raised(1.57, paper, previous=1.70) == 1 and raised(1.59, paper, previous=1.30) == 0  # hysteresis
    assert raised(1.40, PerceptionConfig(raise_margin=0.3)) == 1  # a rule that counts the chest


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(0.6, 2.2), st.floats(-0.4, 0.4), st.floats(-0.3, 0.3)), min_size=2, max_size=60
    )
)
def test_waving_never_comes_without_a_raised_hand(moves: list[tuple[float, float, float]]) -> None:
    person = PersonFeatures(PerceptionConfig(raise_margin=0.1))
    for k, (height, sideways, forward) in enumerate(moves):
        features = person.update(k / 30, standing(2.0, right_wrist=(2.0 + forward, -0.25 + sideways, height)))
        assert not (features.waving and features.raised_hands == 0)
