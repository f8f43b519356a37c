"""Features + curiosity + tracking per frame, for 1, 10 and 100 people (target <= 20 µs a person)."""

from __future__ import annotations

import itertools

import pytest

from masquerade.evaluation.bench import standing_person as person
from masquerade.perception.engine import Perception
from masquerade.perception.skeleton import Frame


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
