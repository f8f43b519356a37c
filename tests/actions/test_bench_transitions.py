from __future__ import annotations

from typing import Any

from masquerade.actions.library import ActionLibrary
from masquerade.actions.transitions import RoutePlanner, TransitionPlanner


def test_bench_full_robot_transition_solve(benchmark: Any, library: ActionLibrary) -> None:
    """One 12-joint ruckig solve from mid-motion to the start of another clip."""
    planner = TransitionPlanner(library.robot)
    start = library.clip("wave_hand_big", 2).state(3.0)
    target = library.clip("cross_arms", 4).state(0.0)
    transition = benchmark(planner.plan, start, target)
    assert 0.2 < transition.duration < 5.0


def test_bench_the_same_transition_checked_for_self_collision(benchmark: Any, library: ActionLibrary) -> None:
    """The same transition as the player plans it: the solve, then its way checked against the body."""
    planner = RoutePlanner(library.robot)
    start = library.clip("wave_hand_big", 2).state(3.0)
    target = library.clip("cross_arms", 4).state(0.0)
    route = benchmark(planner.plan, start, target)
    assert route.touching is None and len(route.legs) == 1
