from __future__ import annotations

import math

import pytest

from masquerade.io import InputError
from masquerade.perception.config import CuriosityWeights, PerceptionConfig
from masquerade.perception.curiosity import curiosity, habituation
from masquerade.perception.engine import Perception
from masquerade.perception.features import Features
from masquerade.perception.skeleton import Frame, Skeleton
from masquerade.vocabulary import default_vocabulary


def features(**changes: object) -> Features:
    values: dict = {
        "raised_hands": 0, "close": False, "gaze": False, "waving": False, "approaching": "static",
        "distance": 2.0, "hands_raised": (False, False), "hand_speeds": (0.0, 0.0), "gaze_value": 0.0,
        "approach_velocity": 0.0,
    }  # fmt: skip
    values.update(changes)
    return Features(**values)


def test_each_term_of_equation_5_moves_curiosity_the_right_way() -> None:
    w = CuriosityWeights()
    base = curiosity(features(), 10.0, w)
    assert curiosity(features(distance=1.0), 10.0, w) > base  # nearer
    assert curiosity(features(hands_raised=(True, False)), 10.0, w) > base
    assert curiosity(features(hands_raised=(True, True)), 10.0, w) > curiosity(
        features(hands_raised=(True, False)), 10.0, w
    )
    assert curiosity(features(hands_raised=(True, False), hand_speeds=(1.0, 0.0)), 10.0, w) > curiosity(
        features(hands_raised=(True, False)), 10.0, w
    )
    # The speed of a hand that is not raised is no interest.
    assert curiosity(features(hand_speeds=(1.0, 1.0)), 10.0, w) == base
    assert curiosity(features(gaze_value=1.0), 10.0, w) > base > curiosity(features(gaze_value=-1.0), 10.0, w)
    assert (
        curiosity(features(approach_velocity=1.0), 10.0, w)
        > base
        > curiosity(features(approach_velocity=-1.0), 10.0, w)
    )
    assert curiosity(features(distance=50.0), 10.0, w) == 0.0  # clipped, never negative
    assert curiosity(features(distance=math.inf), 10.0, w) == 0.0


def test_habituation_penalises_people_seen_briefly() -> None:
    w = CuriosityWeights(habituation_seconds=1.0)
    assert habituation(0.0, w) == 0.0
    assert habituation(0.2, w) < habituation(1.0, w) < habituation(5.0, w) < 1.0
    assert curiosity(features(), 0.1, w) < curiosity(features(), 5.0, w)


def person(x: float, y: float, pid: str | None = None) -> Skeleton:
    return Skeleton.from_points(pid, [("pelvis", (x, y, 0.95)), ("nose", (x - 0.1, y, 1.58))])


def test_engine_gives_guests_with_heading_and_keeps_their_skeletons() -> None:
    perception = Perception(default_vocabulary(), PerceptionConfig())
    guests = perception.update(Frame(0.0, (person(2.0, 2.0, "a"), person(2.0, -2.0, "b"))))
    by_id = {g.id: g for g in guests}
    assert by_id["a"].heading == math.pi / 4 and by_id["b"].heading == -math.pi / 4  # left is positive
    assert by_id["a"].observation.key in default_vocabulary().observation_keys
    assert perception.skeleton("a") is not None and perception.skeleton("a").keypoints["pelvis"][1] == 2.0
    assert perception.features("a") is not None


def test_engine_keeps_unseen_guests_for_half_a_second_then_drops_them() -> None:
    perception = Perception()
    perception.update(Frame(0.0, (person(2.0, 0.0, "a"),)))
    assert [g.id for g in perception.update(Frame(0.4, ()))] == ["a"]
    assert perception.update(Frame(0.6, ())) == ()
    assert perception.skeleton("a") is None


def test_curiosity_grows_while_someone_stays() -> None:
    perception = Perception()
    values = [perception.update(Frame(k / 30, (person(1.5, 0.0, "a"),)))[0].curiosity for k in range(60)]
    assert values[0] == 0.0 and values[-1] > values[10] > 0.0


def test_a_looping_replay_starts_a_fresh_guest_base() -> None:
    perception = Perception()
    for k in range(60):
        perception.update(Frame(k / 30, (person(1.5, 0.0, "a"),)))
    (guest,) = perception.update(Frame(0.0, (person(1.5, 0.0, "a"),)))
    assert guest.curiosity == 0.0  # seen for no time at all again


def test_a_vocabulary_with_factors_perception_cannot_measure_is_refused() -> None:
    vocabulary = default_vocabulary()
    extra = vocabulary.model_copy(
        update={
            "factors": (*vocabulary.factors, vocabulary.factors[0].model_copy(update={"name": "smiling"}))
        }
    )
    with pytest.raises(InputError, match="smiling"):
        Perception(extra)
