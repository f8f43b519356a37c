"""Frames from a broken or hostile source never raise: NaN, missing joints, 0 m, 50 m, 1000 people."""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from masquerade.perception.config import PerceptionConfig
from masquerade.perception.engine import Perception
from masquerade.perception.skeleton import KEYPOINTS, Frame, Skeleton

coordinate = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=32),
    st.sampled_from([0.0, 50.0, -50.0, 1e-9]),
)
point = st.tuples(coordinate, coordinate, coordinate)
person = st.builds(
    lambda pid, points: Skeleton.from_points(pid, points.items()),
    st.one_of(st.none(), st.sampled_from(["1", "2", "3", "p1"])),
    st.dictionaries(st.sampled_from(KEYPOINTS), point, max_size=len(KEYPOINTS)),
)
frames = st.lists(
    st.tuples(st.floats(0.0, 0.2), st.lists(person, max_size=6)),
    min_size=1,
    max_size=25,
)


@settings(max_examples=150, deadline=None)
@given(frames)
def test_random_frames_never_raise_and_give_sane_guests(sequence: list[tuple[float, list[Skeleton]]]) -> None:
    perception = Perception()
    t = 0.0
    for step, people in sequence:
        t += step
        for guest in perception.update(Frame(t, tuple(people))):
            assert math.isfinite(guest.curiosity) and guest.curiosity >= 0
            assert math.isfinite(guest.heading)
            assert all(math.isfinite(v) for v in guest.position)
            assert not guest.observation.is_nobody


def test_skeleton_drops_non_finite_points() -> None:
    skeleton = Skeleton.from_points(
        None, [("nose", (math.nan, 0, 1)), ("neck", (1, 0, math.inf)), ("pelvis", (1, 0, 1))]
    )
    assert dict(skeleton.keypoints) == {"pelvis": (1.0, 0.0, 1.0)}


def test_a_thousand_people_at_0_and_50_metres() -> None:
    perception = Perception(config=PerceptionConfig(confirm_seconds=0))
    crowd = []
    for i in range(1000):
        distance = 0.0 if i % 2 else 50.0
        angle = i * 0.006
        crowd.append(
            Skeleton.from_points(
                None,
                [
                    ("nose", (distance * math.cos(angle), distance * math.sin(angle), 1.6)),
                    ("pelvis", (distance * math.cos(angle), distance * math.sin(angle), 0.9)),
                ],
            )
        )
    for k in range(3):
        guests = perception.update(Frame(k / 30, tuple(crowd)))
    assert len(guests) == 1000
    assert len({g.id for g in guests}) == 1000
    close = [g for g in guests if g.observation.get("distance") == "close"]
    assert len(close) == 500
