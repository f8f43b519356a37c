"""Features + curiosity + tracking per frame, for 1, 10 and 100 people (target <= 20 µs a person)."""

from __future__ import annotations

import itertools
import math

import pytest

from masquerade.perception.engine import Perception
from masquerade.perception.skeleton import Frame, Skeleton


def person(i: int, t: float) -> Skeleton:
    """A full skeleton standing on a grid, swaying a little, with a waving right hand."""
    x, y = 1.0 + 0.8 * (i % 10), -4.0 + 0.8 * (i // 10) + 0.05 * math.sin(t)
    wave = 0.1 * math.sin(12 * t + i)
    points = {
        "nose": (x - 0.1, y, 1.58),
        "left_eye": (x - 0.08, y + 0.03, 1.62),
        "right_eye": (x - 0.08, y - 0.03, 1.62),
        "left_ear": (x, y + 0.07, 1.6),
        "right_ear": (x, y - 0.07, 1.6),
        "left_shoulder": (x, y + 0.19, 1.42),
        "right_shoulder": (x, y - 0.19, 1.42),
        "left_elbow": (x, y + 0.22, 1.14),
        "right_elbow": (x, y - 0.4, 1.44),
        "left_wrist": (x, y + 0.22, 0.88),
        "right_wrist": (x, y - 0.4 + wave, 1.7),
        "left_hand": (x + 0.02, y + 0.22, 0.72),
        "right_hand": (x, y - 0.4 + 2 * wave, 1.88),
        "left_hip": (x, y + 0.09, 0.93),
        "right_hip": (x, y - 0.09, 0.93),
        "neck": (x, y, 1.45),
        "pelvis": (x, y, 0.95),
    }
    return Skeleton.from_points(None, points.items())


@pytest.mark.benchmark(group="perception per frame")
@pytest.mark.parametrize("people", [1, 10, 100])
def test_bench_features_curiosity_tracking(benchmark, people: int) -> None:
    # Frames are built beforehand: the benchmark measures perception, not the test's skeletons.
    frames = [Frame(k / 30, tuple(person(i, k / 30) for i in range(people))) for k in range(60)]
    perception = Perception()
    for frame in frames[:30]:
        perception.update(frame)  # warm: everyone tracked, filters and histories full
    clock = itertools.count(30)

    def step() -> int:
        k = next(clock)
        frame = frames[30 + k % 30]
        return len(perception.update(Frame(k / 30, frame.skeletons)))

    assert benchmark(step) == people
