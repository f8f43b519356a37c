"""Benchmark: one engine step (turn-taking + FSM) for 1, 10 and 100 guests; target <= 5 µs per guest."""

import itertools
import random

import pytest

from masquerade.behavior.engine import BehaviorEngine
from masquerade.vocabulary import Guest, default_vocabulary


@pytest.mark.benchmark(group="engine step")
@pytest.mark.parametrize("n_guests", [1, 10, 100])
def test_engine_step(benchmark, example, n_guests):
    rng = random.Random(1)
    observations = default_vocabulary().observations
    # a scene that changes now and then: each frame, each guest keeps its observation with p = 0.95
    frames = []
    current = [rng.choice(observations) for _ in range(n_guests)]
    for _ in range(200):
        current = [o if rng.random() < 0.95 else rng.choice(observations) for o in current]
        frames.append(
            [Guest(str(i), o, rng.uniform(0.1, 2.0), rng.uniform(-1, 1)) for i, o in enumerate(current)]
        )
    engine = BehaviorEngine(example)
    clock = itertools.count()

    def step():
        i = next(clock)
        engine.step(i / 30.0, frames[i % len(frames)])

    benchmark(step)
    assert engine.person_of_interest is not None
