"""A way between two poses round the body where no pass in front is found: OMPL's AORRTC.

The gesture solver tries a straight way between keyframes, then a few poses to pass (the hands moved
forward, one hand first, each on its own side). Where all of them touch (on two of the ways of Movo's
hide_away every pass met its pan-tilt base), a sampling planner searches the joint space for a way,
and OMPL's path simplifier cuts it down to a few poses to pass. AORRTC (RRT-Connect that goes on
shortening the way it found) rather than RRT-Connect: the first way RRT-Connect finds wanders, and
ARMAR-6's crying took 12.7 s with it, 9.5 s with AORRTC's (6.8 s through the body). The search is
seeded and bounded by a count of collision queries, not by time, so the same robot gets the same
clips on any machine.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from masquerade.errors import require_extra

STEP = 0.02  # rad: the longest joint step along a way between two collision queries
QUERIES = 20_000  # collision queries the search and the simplification may make together
SEED = 1


def plan_way(
    clear: Callable[[np.ndarray], bool],
    start: np.ndarray,
    end: np.ndarray,
    lower: np.ndarray,
    upper: np.ndarray,
    queries: int = QUERIES,
) -> list[np.ndarray] | None:
    """The poses to pass, in order, on a way from `start` to `end` (both clear) inside the bounds,
    on whose straight pieces every pose is `clear`; None when none is found within `queries`."""
    ompl_base = require_extra("ompl.base", "robot", "planning a way round the body")
    ompl_geometric = require_extra("ompl.geometric", "robot", "planning a way round the body")
    ompl_util = require_extra("ompl.util", "robot", "planning a way round the body")
    ompl_util.setLogLevel(ompl_util.LOG_NONE)  # a failed search is reported by the caller
    ompl_util.RNG.setSeed(SEED)
    dimensions = len(start)
    space = ompl_base.RealVectorStateSpace(dimensions)
    bounds = ompl_base.RealVectorBounds(dimensions)
    for index in range(dimensions):
        bounds.setLow(index, float(min(lower[index], start[index], end[index])))
        bounds.setHigh(index, float(max(upper[index], start[index], end[index])))
    space.setBounds(bounds)
    setup = ompl_geometric.SimpleSetup(space)
    asked = 0

    def valid(state: object) -> bool:
        nonlocal asked
        asked += 1
        return bool(clear(np.array([state[i] for i in range(dimensions)])))  # type: ignore[index]

    setup.setStateValidityChecker(valid)
    information = setup.getSpaceInformation()
    # OMPL's resolution is a share of the space's extent (its diagonal)
    information.setStateValidityCheckingResolution(min(STEP / space.getMaximumExtent(), 1.0))
    ends = []
    for pose in (start, end):
        state = space.allocState()
        for index, value in enumerate(pose):
            state[index] = float(value)
        ends.append(state)
    setup.setStartAndGoalStates(*ends)
    setup.setPlanner(ompl_geometric.AORRTC(information))
    search = ompl_base.PlannerTerminationCondition(lambda: asked >= queries // 2)
    if not setup.solve(search) or not setup.haveExactSolutionPath():
        return None
    path = setup.getSolutionPath()
    simplifier = ompl_geometric.PathSimplifier(information)
    simplifier.simplify(path, ompl_base.PlannerTerminationCondition(lambda: asked >= queries))
    poses = [np.array([path.getState(k)[i] for i in range(dimensions)]) for k in range(path.getStateCount())]
    return poses[1:-1]
