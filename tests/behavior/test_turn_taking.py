import itertools
import math

import pytest

from masquerade.behavior.turn_taking import TurnTaking, TurnTakingConfig
from masquerade.vocabulary import NOBODY, Guest


def guest(gid: str, curiosity: float) -> Guest:
    return Guest(id=gid, observation=NOBODY, curiosity=curiosity, heading=0.0)


def run(
    turns: TurnTaking, people: list[Guest], start: float, stop: float, dt: float = 0.1
) -> list[str | None]:
    chosen = []
    for i in range(round((stop - start) / dt)):
        chosen.append(turns.update(start + i * dt, people))
    return chosen


def test_most_curious_person_wins_at_first():
    turns = TurnTaking()
    assert turns.update(0.0, [guest("a", 0.5), guest("b", 0.9)]) == "b"
    assert turns.update(0.0, []) is None


def test_attention_moves_from_the_person_who_had_it_to_a_newcomer():
    turns = TurnTaking()
    run(turns, [guest("a", 0.8)], 0.0, 30.0)
    assert turns.person_of_interest == "a"
    people = [guest("a", 0.8), guest("b", 0.6)]
    chosen = run(turns, people, 30.0, 60.0)
    assert "b" in chosen[:10], "a has had the robot for 30 s: the newcomer gets it within a second"
    # and attention comes back to a later: turn-taking, not a hand-over
    later = run(turns, people, 60.0, 120.0)
    assert "a" in later and "b" in later


def test_refined_score_follows_the_papers_formula_within_one_stretch():
    config = TurnTakingConfig()
    turns = TurnTaking(config)
    people = [guest("in", 1.2), guest("out", 0.5)]
    turns.update(0.0, people)
    assert turns.person_of_interest == "in"
    turns.update(4.0, people)
    assert math.isclose(turns.refined("in"), 1.2 / config.slow_decrease**4.0)
    assert math.isclose(turns.refined("out"), 0.5 * config.increase_rate**4.0)


def test_strong_interest_keeps_attention_longer():
    def hold_time(curiosity: float) -> float:
        turns = TurnTaking()
        turns.update(0.0, [guest("a", curiosity)])
        people = [guest("a", curiosity), guest("b", curiosity * 0.7)]
        chosen = run(turns, people, 0.0, 200.0)
        return chosen.index("b") * 0.1

    assert hold_time(1.5) > 1.5 * hold_time(0.5)


def test_refined_curiosity_is_capped():
    config = TurnTakingConfig(max_curiosity=2.0)
    turns = TurnTaking(config)
    run(turns, [guest("a", 1.0), guest("b", 0.9)], 0.0, 300.0)
    assert turns.refined("a") <= 2.0 and turns.refined("b") <= 2.0


def test_switch_margin_stops_ping_pong_between_equal_people():
    turns = TurnTaking()
    people = [guest("a", 1.0), guest("b", 1.0)]
    chosen = run(turns, people, 0.0, 120.0)
    switches = [i for i, (x, y) in enumerate(itertools.pairwise(chosen)) if x != y]
    assert len(switches) >= 4, "both get turns"
    turns_lengths = [(j - i) * 0.1 for i, j in itertools.pairwise(switches)]
    assert min(turns_lengths) >= TurnTakingConfig().min_turn - 1e-9


def test_a_challenger_who_becomes_much_more_interesting_interrupts_at_once():
    turns = TurnTaking()
    run(turns, [guest("a", 1.0), guest("b", 0.5)], 0.0, 1.0)
    assert turns.person_of_interest == "a"
    assert turns.update(1.0, [guest("a", 1.0), guest("b", 0.5)]) == "a"
    assert turns.update(1.1, [guest("a", 1.0), guest("b", 2.0)]) == "b", (
        "b starts waving: no waiting for min_turn"
    )


def test_a_person_who_returns_soon_keeps_their_history():
    turns = TurnTaking()
    run(turns, [guest("a", 0.8)], 0.0, 30.0)
    worn = turns.refined("a")
    turns.update(30.0, [])
    turns.update(31.0, [guest("a", 0.8)])
    assert turns.refined("a") == pytest.approx(worn * TurnTakingConfig().increase_rate)
    turns.update(100.0, [])
    turns.update(100.1, [guest("a", 0.8)])
    assert turns.refined("a") == pytest.approx(0.8, rel=0.01)


def test_negative_or_zero_curiosity_never_breaks_the_choice():
    turns = TurnTaking()
    assert turns.update(0.0, [guest("a", -3.0), guest("b", 0.0)]) in {"a", "b"}
    assert turns.refined("a") == 0.0
