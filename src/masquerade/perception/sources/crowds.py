"""Random visitors and crowds as scenarios for `SimSource`: the evaluation's suite and the soak
test draw them from a seeded generator, so a crowd is the same for the same seed."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from masquerade.perception.sources.scenario import (
    Enter,
    Leave,
    Look,
    Noise,
    RaiseHand,
    Scenario,
    TurnAway,
    Visitor,
    WalkTo,
    Wave,
)

CROWD_SECONDS = 60.0


def random_visitor(
    rng: np.random.Generator, enter_at: float, leave_at: float | None, end: float, person_id: str
) -> Visitor:
    """Someone who walks in, does random things (look, turn away, wave, raise a hand, walk
    somewhere) with pauses between, and leaves at `leave_at` (None: still there at `end`)."""

    def spot() -> dict[str, float]:
        return {"distance": float(rng.uniform(0.8, 3.6)), "heading": math.radians(rng.uniform(-50.0, 50.0))}

    enter = float(rng.uniform(2.0, 4.0))
    timeline: list[Any] = [
        Enter(
            do="enter", at=enter_at, side="left" if rng.random() < 0.5 else "right", duration=enter, **spot()
        )
    ]
    t = enter_at + enter + float(rng.uniform(0.2, 2.0))
    stop = (leave_at if leave_at is not None else end) - 0.5
    while True:
        kind = rng.choice(
            ["look", "turn_away", "wave", "raise_hand", "walk_to"], p=[0.3, 0.2, 0.2, 0.15, 0.15]
        )
        duration = float(rng.uniform(1.5, 4.0))
        if t + duration >= stop:
            break
        hand = str(rng.choice(["left", "right", "both"]))
        if kind == "look":
            timeline.append(Look(do="look", at=t))
        elif kind == "turn_away":
            timeline.append(
                TurnAway(do="turn_away", at=t, angle=math.radians(rng.choice([-1, 1]) * rng.uniform(60, 180)))
            )
        elif kind == "wave":
            timeline.append(Wave(do="wave", at=t, hand=hand, duration=duration))
        elif kind == "raise_hand":
            timeline.append(RaiseHand(do="raise_hand", at=t, hand=hand, duration=duration))
        else:
            timeline.append(WalkTo(do="walk_to", at=t, duration=duration, **spot()))
        t += duration + float(rng.uniform(0.3, 3.0))
    if leave_at is not None:
        side = "left" if rng.random() < 0.5 else "right"
        timeline.append(
            Leave(do="leave", at=max(leave_at, t), side=side, duration=float(rng.uniform(2.0, 4.0)))
        )
    return Visitor(id=person_id, height=float(rng.uniform(1.2, 1.95)), timeline=tuple(timeline))


def random_crowd(
    rng: np.random.Generator,
    *,
    name: str,
    duration: float = CROWD_SECONDS,
    max_people: int = 4,
    mean_stay: float = 30.0,
    gaps: bool = False,
) -> Scenario:
    """People arriving and leaving at random for `duration` s, never more than `max_people` at once.

    The arrival rate changes every two minutes (from quiet to busy), so a long crowd has empty
    stretches and full ones; stays are exponential with mean `mean_stay` s. Keypoint noise and
    dropouts are drawn per crowd; with `gaps`, a few camera hiccups of 0.2-2 s are added.
    """
    visitors: list[Visitor] = []
    leaving: list[float] = []  # when each present visitor will have left
    t = 0.0
    block = 120.0
    while t < duration:
        block_end = min(t + block, duration)
        rate = float(rng.uniform(0.0, 1.5 * max_people / mean_stay))
        while rate > 0:
            t += float(rng.exponential(1.0 / rate))
            if t >= block_end:
                break
            leaving = [end for end in leaving if end > t]
            if len(leaving) >= max_people:
                continue
            stay = float(rng.exponential(mean_stay)) + 5.0
            leave_at = t + stay if t + stay + 10.0 < duration else None
            visitor = random_visitor(rng, t, leave_at, duration, f"p{len(visitors) + 1}")
            last = visitor.timeline[-1]
            visitors.append(visitor)
            leaving.append(last.at + last.duration if isinstance(last, Leave) else math.inf)
        t = block_end
    hiccups: list[dict[str, float]] = []
    if gaps:
        for start in np.sort(rng.uniform(0.0, duration - 3.0, size=max(1, int(duration // 600)))):
            hiccups.append({"start": float(start), "end": float(start + rng.uniform(0.2, 2.0))})
    return Scenario.model_validate(
        {
            "name": name,
            "description": f"a random crowd of up to {max_people} people for {duration:g} s",
            "duration": duration,
            "noise": Noise(sigma=float(rng.uniform(0.003, 0.02)), dropout=float(rng.uniform(0.0, 0.08))),
            "gaps": hiccups,
            "visitors": visitors,
        }
    )
