"""The sampling planner for ways round the body (OMPL's RRT-Connect), on a joint space with a wall."""

from __future__ import annotations

import itertools

import numpy as np

from masquerade.actions.way_planner import plan_way

LOWER, UPPER = np.full(3, -1.0), np.full(3, 1.0)
START, END = np.array([-0.8, 0.0, 0.0]), np.array([0.8, 0.0, 0.0])


def through_a_gap(q: np.ndarray) -> bool:
    """A wall across the first joint's middle with a gap only where the second joint is high."""
    return abs(q[0]) > 0.1 or q[1] > 0.6


def walled_off(q: np.ndarray) -> bool:
    return abs(q[0]) > 0.1


def pieces_clear(clear, poses: list[np.ndarray]) -> bool:
    ways = [START, *poses, END]
    return all(
        clear(a + (b - a) * share)
        for a, b in itertools.pairwise(ways)
        for share in np.linspace(0.0, 1.0, 200)
    )


def test_a_way_round_the_wall_is_found_and_every_piece_of_it_is_clear() -> None:
    assert not pieces_clear(through_a_gap, [])  # the straight way runs into the wall
    poses = plan_way(through_a_gap, START, END, LOWER, UPPER)
    assert poses is not None and poses
    assert pieces_clear(through_a_gap, poses)
    assert all(np.all(pose >= LOWER) and np.all(pose <= UPPER) for pose in poses)


def test_the_same_problem_gets_the_same_way() -> None:
    """Seeded and bounded by a count of queries, not by time: the same clips on any machine."""
    first = plan_way(through_a_gap, START, END, LOWER, UPPER)
    again = plan_way(through_a_gap, START, END, LOWER, UPPER)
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
