"""Transitions between motions: time-optimal, jerk-limited state-to-state solves with ruckig.

This is the paper's in-betweening problem (Park et al. 2024, §III-F, the commented-out programme):
from the current position and velocity (here also acceleration) to the next clip's start position
and velocity, inside position, acceleration and jerk limits. ruckig solves it in closed form;
durations are whole control cycles so the next clip starts on a tick. All joints are synchronised to
arrive together, which keeps the way near the straight one between the poses (unsynchronised, an arm
arrives before the torso has turned and sweeps through the body). Stretched to the slowest joint's
time, a profile may swing past its target, and near a limit past the limit (0.04 rad on Talos); such
a transition is solved again with only the joints that must arrive moving synchronised, the others
on their own time-optimal profiles, which brake inside the limits. The free ruckig build ignores
position limits: a time-optimal profile brakes as hard as the limits allow, so from any state of a
clip (which itself stops inside the limits) it stays inside them too. `actions check` verifies this
from ruckig's exact position extrema for every transition the library defines, and the player clamps
positions as a last guard.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from masquerade.errors import PlanningError, require_extra

if TYPE_CHECKING:
    from masquerade.actions.robot import RobotModel

State = tuple[np.ndarray, np.ndarray, np.ndarray]  # positions, velocities, accelerations


@dataclass(frozen=True)
class Transition:
    """One ruckig trajectory; `state(t)` from its start.

    ruckig meets the target position to about 1e-8 rad; `correction` (target minus where ruckig
    ends) is blended in along a quintic smoothstep so the next clip takes over exactly, with no
    step that a differentiating controller would see as a jerk spike.
    """

    trajectory: Any  # ruckig.Trajectory
    correction: np.ndarray

    @property
    def duration(self) -> float:
        return float(self.trajectory.duration)

    def state(self, t: float) -> State:
        duration = self.duration
        local = min(max(t, 0.0), duration)
        position, velocity, acceleration = (np.array(x) for x in self.trajectory.at_time(local))
        if duration > 0.0:
            u = local / duration
            position += self.correction * (10 * u**3 - 15 * u**4 + 6 * u**5)
            velocity += self.correction * (30 * u**2 - 60 * u**3 + 30 * u**4) / duration
            acceleration += self.correction * (60 * u - 180 * u**2 + 120 * u**3) / duration**2
        return position, velocity, acceleration

    def position_range(self) -> tuple[np.ndarray, np.ndarray]:
        """The exact lowest and highest position of every joint along the way (ruckig's extrema)."""
        extrema = self.trajectory.position_extrema
        return np.array([e.min for e in extrema]), np.array([e.max for e in extrema])


class TransitionPlanner:
    """Plans transitions for one robot; reuses its ruckig objects (not thread-safe)."""

    def __init__(self, robot: RobotModel, control_rate: float = 100.0) -> None:
        ruckig = require_extra("ruckig", "robot", "the action library")
        if control_rate <= 0:
            raise ValueError(f"control rate must be positive, got {control_rate}")
        self._ruckig = ruckig
        self.robot = robot
        dofs = len(robot.joints)
        self._solver = ruckig.Ruckig(dofs, 1.0 / control_rate)
        self._input = ruckig.InputParameter(dofs)
        self._input.max_velocity = robot.max_velocity.tolist()
        self._input.max_acceleration = robot.max_acceleration.tolist()
        self._input.max_jerk = robot.max_jerk.tolist()
        self._input.synchronization = ruckig.Synchronization.Time
        self._dofs = dofs

    def _solve(self, discretization: Any) -> Any:
        """One ruckig solve of the current input; any failure is a `PlanningError`."""
        self._input.duration_discretization = discretization
        trajectory = self._ruckig.Trajectory(self._dofs)
        try:
            result = self._solver.calculate(self._input, trajectory)
        except self._ruckig.RuckigError as error:  # a numerical failure inside ruckig
            reason = next((line for line in str(error).splitlines() if line.strip()), "RuckigError")
            raise PlanningError(f"ruckig could not plan the transition: {reason}") from None
        if result not in (self._ruckig.Result.Working, self._ruckig.Result.Finished):
            raise PlanningError(f"ruckig could not plan the transition: {result}")
        return trajectory

    def plan(self, start: State, target: State) -> Transition:
        """The fastest move from `start` to `target` (both: positions, velocities, accelerations)."""
        inp = self._input
        inp.current_position, inp.current_velocity, inp.current_acceleration = (x.tolist() for x in start)
        inp.target_position, inp.target_velocity, inp.target_acceleration = (x.tolist() for x in target)
        synchronization = self._ruckig.Synchronization
        inp.synchronization = synchronization.Time
        transition = self._transition(target)
        if not self._inside(transition):
            inp.synchronization = synchronization.TimeIfNecessary
            transition = self._transition(target)
        return transition

    def _transition(self, target: State) -> Transition:
        discretization = self._ruckig.DurationDiscretization
        try:
            trajectory = self._solve(discretization.Discrete)
        except PlanningError:
            # ruckig's step 2 (time synchronisation) fails on rare states when the duration must be a
            # whole number of ticks; the continuous solve of the same move succeeds, and the end blend
            # below absorbs the sub-tick difference at the hand-over
            trajectory = self._solve(discretization.Continuous)
        end = np.array(trajectory.at_time(trajectory.duration)[0])
        return Transition(trajectory, target[0] - end)

    def _inside(self, transition: Transition) -> bool:
        low, high = transition.position_range()
        return bool(np.all(low >= self.robot.lower) and np.all(high <= self.robot.upper))
