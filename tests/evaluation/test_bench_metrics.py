"""How long the metrics of a five-minute session log take (30 Hz frames of three people, 25 Hz joints)."""

from __future__ import annotations

import random
from pathlib import Path
from typing import Any

import pytest

from masquerade.evaluation.metrics import metrics_from_log
from masquerade.events import (
    DecisionEvent,
    EventLog,
    FrameEvent,
    JointsEvent,
    ObservationChange,
    PersonFrame,
    PersonOfInterestChange,
    TransitionStart,
)

OBSERVATIONS = (
    "raised_hands=0;distance=far",
    "raised_hands=1;distance=close",
    "raised_hands=2;distance=close",
)
STATES = ("read_book", "wave", "bow", "cross_arms", "hide")
MINUTES = 5


@pytest.fixture(scope="module")
def session_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    rng = random.Random(1)
    path = tmp_path_factory.mktemp("bench") / "session.jsonl"
    log = EventLog(path)
    people = ("1", "2", "3")
    keypoints = {"nose": (1.5, 0.0, 1.6), "neck": (1.5, 0.0, 1.45)}
    observation = dict.fromkeys(people, OBSERVATIONS[0])
    interest, state = "1", "read_book"
    for tick in range(MINUTES * 60 * 30):
        t = tick / 30
        if tick % 90 == 0:
            person = rng.choice(people)
            observation[person] = rng.choice(OBSERVATIONS)
            log.on_event(ObservationChange(t, person, None, observation[person]))
        if tick % 300 == 0:
            log.on_event(PersonOfInterestChange(t, interest, new := rng.choice(people)))
            interest = new
        if tick % 60 == 30:
            previous, state = state, rng.choice(STATES)
            reason = "test"
            log.on_event(
                DecisionEvent(
                    t, previous, state, state, "neutral", "obs", interest, observation[interest], reason, 0.0
                )
            )
            log.on_event(TransitionStart(t, previous, state, 0.5, 0))
        frame_people = tuple(PersonFrame(p, keypoints, observation[p], 0.5, 0.5, 0.0) for p in people)
        log.on_event(FrameEvent(t, frame_people, interest))
        log.on_event(JointsEvent(t, ("waist", "neck"), (0.1, 0.2)))
    log.close()
    return path


def test_bench_metrics_of_a_five_minute_log(benchmark: Any, session_log: Path) -> None:
    report = benchmark(metrics_from_log, session_log)
    assert report.decisions == MINUTES * 60 // 2
    assert report.latency.reaction.count > 0
    assert report.attention.jain_index is not None
