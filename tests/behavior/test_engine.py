import itertools
import random

import pytest

from masquerade.behavior.database import BehaviorDatabase
from masquerade.behavior.engine import BehaviorEngine, EngineConfig
from masquerade.vocabulary import NOBODY, Guest, default_vocabulary

VOCAB = default_vocabulary()


def obs(hands=0, distance="far", gaze="no_gaze", waving="not_waving", moving="static"):
    return VOCAB.observation(
        raised_hands=hands, distance=distance, gaze=gaze, hand_velocity=waving, approaching=moving
    )


def guest(gid, observation, curiosity=1.0, heading=0.0):
    return Guest(id=gid, observation=observation, curiosity=curiosity, heading=heading)


def simulate(engine, timeline, until, dt=0.05):
    """timeline: list of (start time, guests); returns the decisions."""
    decisions = []
    for i in range(round(until / dt) + 1):
        t = i * dt
        guests = [g for start, g in timeline if start <= t][-1] if any(s <= t for s, _ in timeline) else []
        decision = engine.step(t, guests)
        if decision is not None:
            decisions.append(decision)
    return decisions


def test_first_step_reports_the_initial_state(example):
    engine = BehaviorEngine(example)
    decision = engine.step(0.0, [])
    assert decision is not None and decision.trigger == "initial" and decision.state.name == "read_book"
    assert engine.step(0.1, []) is None


def test_decisions_only_on_observation_change_person_change_and_idle(example):
    engine = BehaviorEngine(example, config=EngineConfig(min_dwell=0.0, idle_timeout=10.0))
    looking = obs(gaze="gaze")
    waving = obs(hands=1, gaze="gaze", waving="waving")
    timeline = [
        (0.0, []),
        (1.0, [guest("a", looking)]),
        (3.0, [guest("a", waving)]),
        (5.0, [guest("a", waving), guest("b", looking, curiosity=5.0)]),
    ]
    decisions = simulate(engine, timeline, until=26.0)
    triggers = [(round(d.t, 2), d.trigger) for d in decisions]
    assert triggers[:4] == [(0.0, "initial"), (1.0, "person"), (3.0, "observation"), (5.0, "person")]
    # then only idle re-queries, one per idle timeout, while nothing changes
    idle = [t for t, trigger in triggers[4:]]
    assert all(trigger == "idle" for _, trigger in triggers[4:])
    assert idle == [15.0, 25.0]
    assert decisions[1].person == "a" and decisions[1].observation == looking
    assert decisions[1].state.name == example.transitions["read_book"][looking.key]
    assert "person of interest changed" in decisions[1].reason


def test_dwell_time_holds_the_motion_and_the_latest_situation_decides(example):
    engine = BehaviorEngine(example, config=EngineConfig(min_dwell=2.0))
    looking, waving = obs(gaze="gaze"), obs(hands=1, gaze="gaze", waving="waving")
    close = obs(distance="close", gaze="gaze", moving="approach")
    timeline = [(0.0, [guest("a", looking)]), (0.5, [guest("a", waving)]), (1.0, [guest("a", close)])]
    decisions = simulate(engine, timeline, until=6.0)
    times = [round(d.t, 2) for d in decisions]
    assert times == [0.0, 2.0]
    assert all(b - a >= 2.0 - 1e-9 for a, b in itertools.pairwise(times))
    assert decisions[1].observation == close, "the situation when the dwell ends decides, not a stale one"


def test_a_new_person_of_interest_is_answered_during_the_dwell(example):
    engine = BehaviorEngine(example, config=EngineConfig(min_dwell=2.0))
    looking = obs(gaze="gaze")
    timeline = [
        (0.0, [guest("a", looking)]),
        (0.5, [guest("a", looking), guest("b", obs(hands=2), curiosity=9.0)]),
    ]
    decisions = simulate(engine, timeline, until=1.0)
    assert [(round(d.t, 2), d.trigger, d.person) for d in decisions] == [
        (0.0, "person", "a"),
        (0.5, "person", "b"),
    ]


def test_a_person_in_view_on_the_first_frame_is_answered_at_once(example):
    """An unchanged observation would otherwise wait for the idle timeout (and a changing one for the dwell)."""
    engine = BehaviorEngine(example)
    looking = obs(gaze="gaze")
    decision = engine.step(0.0, [guest("a", looking)])
    assert decision is not None and decision.trigger == "person" and decision.person == "a"
    assert decision.previous_state.name == example.initial_state
    assert decision.state.name == example.transitions[example.initial_state][looking.key]


def test_a_person_change_is_not_lost_behind_a_pending_observation_change(example):
    engine = BehaviorEngine(example, config=EngineConfig(min_dwell=0.5))
    looking, waving = obs(gaze="gaze"), obs(hands=1, gaze="gaze", waving="waving")
    timeline = [
        (0.0, [guest("a", looking)]),
        (0.02, [guest("a", waving)]),
        (0.04, [guest("a", waving), guest("b", obs(hands=2), curiosity=9.0)]),
    ]
    decisions = simulate(engine, timeline, until=1.0, dt=0.02)
    assert [(round(d.t, 2), d.trigger, d.person) for d in decisions][:2] == [
        (0.0, "person", "a"),
        (0.04, "person", "b"),
    ]


def test_nobody_when_the_scene_empties(example):
    engine = BehaviorEngine(example, config=EngineConfig(min_dwell=0.0))
    timeline = [(0.0, [guest("a", obs(hands=1, gaze="gaze", waving="waving"))]), (2.0, [])]
    decisions = simulate(engine, timeline, until=3.0)
    last = decisions[-1]
    assert last.person is None and last.observation == NOBODY
    assert last.state.name == example.transitions[last.previous_state.name]["nobody"]


def test_heading_of_the_person_of_interest(example):
    engine = BehaviorEngine(example)
    engine.step(
        0.0, [guest("a", obs(gaze="gaze"), heading=0.4), guest("b", obs(), curiosity=0.1, heading=-1.0)]
    )
    assert engine.heading == pytest.approx(0.4)


def stochastic(example_data) -> BehaviorDatabase:
    looking = obs(gaze="gaze").key
    for state in example_data["transitions"]:
        example_data["transitions"][state][looking] = {
            "small_bow": 0.5,
            "wave_hand_small": 0.3,
            "look_around": 0.2,
        }
    return BehaviorDatabase.model_validate(example_data)


def alternate(engine, n):
    looking, away = obs(gaze="gaze"), obs()
    states = []
    for i in range(n):
        decision = engine.step(float(i), [guest("a", looking if i % 2 else away)])
        if decision is not None and decision.observation == looking:
            states.append(decision.state.name)
    return states


def test_stochastic_rows_follow_the_probabilities_and_the_seed(example_data):
    database = stochastic(example_data)
    config = EngineConfig(min_dwell=0.0)
    first = alternate(BehaviorEngine(database, config=config, rng=random.Random(7)), 4000)
    again = alternate(BehaviorEngine(database, config=config, rng=random.Random(7)), 4000)
    assert first == again
    share = first.count("small_bow") / len(first)
    assert share == pytest.approx(0.5, abs=0.05)
    assert first.count("look_around") / len(first) == pytest.approx(0.2, abs=0.05)


def test_repetition_penalty_reduces_repeats(example_data):
    database = stochastic(example_data)

    def repeats(penalty):
        config = EngineConfig(min_dwell=0.0, repetition_penalty=penalty, repetition_window=2)
        states = alternate(BehaviorEngine(database, config=config, rng=random.Random(3)), 4000)
        return sum(a == b for a, b in itertools.pairwise(states)) / len(states)

    assert repeats(0.9) < 0.5 * repeats(0.0)
