"""The paper's observation factors on real motion capture (Bandai Namco, read from shared/data)."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from masquerade.perception.config import PerceptionConfig
from masquerade.vocabulary import Observation

Reader = Callable[..., list[Observation]]
BOWS = [
    "bow_angry_001",
    "bow_happy_001",
    "bow_normal_001",
    "bow_not-confident_001",
    "bow_sad_001",
    "bow_tired_001",
]


def longest_run(flags: list[bool]) -> int:
    best = run = 0
    for flag in flags:
        run = run + 1 if flag else 0
        best = max(best, run)
    return best


# The paper's raise rule (wrist above the nose) and one that also counts a hand waved at shoulder
# height: most of these goodbyes wave with the wrist 5-20 cm below the nose.
AT_SHOULDER = PerceptionConfig(raise_margin=0.25)


@pytest.mark.parametrize(
    ("clip", "hands", "config"),
    [
        ("bye_tired_001", 1, PerceptionConfig()),
        ("bye_normal_001", 1, AT_SHOULDER),
        ("bye_happy_001", 1, AT_SHOULDER),
        ("bye_angry_001", 1, AT_SHOULDER),
        ("byebye_normal_001", 2, AT_SHOULDER),
    ],
)
def test_goodbye_waves_read_as_waving_with_raised_hands(
    read_clip: Reader, clip: str, hands: int, config: PerceptionConfig
) -> None:
    readings = read_clip(clip, config=config)
    waving = [o.get("hand_velocity") == "waving" and o.get("raised_hands") == str(hands) for o in readings]
    assert longest_run(waving) >= 10, clip  # a third of a second of unbroken waving at least
    # A wave needs a raised hand: never 'waving' with none raised.
    assert not any(o.get("hand_velocity") == "waving" and o.get("raised_hands") == "0" for o in readings)


@pytest.mark.parametrize("clip", BOWS)
def test_bows_are_not_waving_and_mostly_without_raised_hands(read_clip: Reader, clip: str) -> None:
    readings = read_clip(clip)
    assert all(o.get("hand_velocity") == "not_waving" for o in readings)
    no_hands = sum(o.get("raised_hands") == "0" for o in readings)
    # Some bows clasp the hands at the chest for a moment first; the bow itself raises none.
    assert no_hands >= 0.85 * len(readings)


def test_walking_toward_the_robot_is_approach(read_clip: Reader) -> None:
    readings = read_clip("walk_normal_001", distance=8.8)  # ends 1.2 m away, past t_d's band
    approach = [o.get("approaching") == "approach" for o in readings]
    assert sum(approach) >= 0.8 * len(readings)
    assert not any(o.get("approaching") == "leave" for o in readings)
    assert readings[0].get("distance") == "far" and readings[-1].get("distance") == "close"
    # Arms swing while walking, but nobody waves.
    assert all(o.get("hand_velocity") == "not_waving" and o.get("raised_hands") == "0" for o in readings)


def test_walking_back_is_leave(read_clip: Reader) -> None:
    readings = read_clip("walk-back_normal_001", distance=1.0)
    assert readings[-1].get("approaching") == "leave"
    assert not any(o.get("approaching") == "approach" for o in readings)


@pytest.mark.parametrize(
    "clip", ["bow_normal_001", "bye_normal_001", "byebye_normal_001", "respond_normal_001"]
)
def test_gaze_when_facing_the_robot_and_not_when_turned_90_degrees(read_clip: Reader, clip: str) -> None:
    facing = read_clip(clip)
    assert sum(o.get("gaze") == "gaze" for o in facing) >= 0.9 * len(facing)
    for degrees in (90, -90):
        turned = read_clip(clip, facing_degrees=degrees)
        assert all(o.get("gaze") == "no_gaze" for o in turned), degrees
