"""The sampling planner for ways round the body (OMPL's AORRTC), on joint spaces with an obstacle."""

from __future__ import annotations

import itertools

import numpy as np

from masquerade.actions.way_planner import STEP, plan_way

LOWER, UPPER = np.full(3, -1.0), np.full(3, 1.0)
START, END = np.array([-0.8, 0.0, 0.0]), np.array([0.8, 0.0, 0.0])


def round_a_ball(q: np.ndarray, radius: float = 0.5) -> bool:
    """Clear outside a ball in the middle of the joint space, on the straight way from start to end."""
    return bool(np.linalg.norm(q) > radius)


def nearly_round_a_ball(q: np.ndarray) -> bool:
    """The planner checks its ways every `STEP` rad: between two checks a way may cut a ball's
    edge by a sliver (at most STEP² / 8 radius deep), never more."""
    return round_a_ball(q, 0.5 - STEP)


def walled_off(q: np.ndarray) -> bool:
    return abs(q[0]) > 0.1


def pieces_clear(clear, poses: list[np.ndarray]) -> bool:
    ways = [START, *poses, END]
    return all(
        clear(a + (b - a) * share)
        for a, b in itertools.pairwise(ways)
        for share in np.linspace(0.0, 1.0, 200)
    )


def test_a_way_round_the_ball_is_found_and_every_piece_of_it_is_clear() -> None:
    assert not pieces_clear(nearly_round_a_ball, [])  # the straight way runs through the ball
    poses = plan_way(round_a_ball, START, END, LOWER, UPPER)
    assert poses is not None and poses
    assert pieces_clear(nearly_round_a_ball, poses)
    assert all(np.all(pose >= LOWER) and np.all(pose <= UPPER) for pose in poses)


def test_the_same_problem_gets_the_same_way() -> None:
    """Seeded and bounded by a count of queries, not by time: the same clips on any machine."""
    first = plan_way(round_a_ball, START, END, LOWER, UPPER)
    again = plan_way(round_a_ball, START, END, LOWER, UPPER)
    assert first is not None and again is not None
    assert len(first) == len(again) and all(np.array_equal(a, b) for a, b in zip(first, again, strict=True))


def test_no_way_through_a_closed_wall_is_none_within_the_queries_given() -> None:
    asked = 0

    def counted(q: np.ndarray) -> bool:
        nonlocal asked
        asked += 1
        return walled_off(q)

    assert plan_way(counted, START, END, LOWER, UPPER, queries=2000) is None
    assert asked <= 2000 + 100  # OMPL asks its termination condition between steps, not between queries
