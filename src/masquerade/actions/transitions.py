"""Transitions between motions: time-optimal, jerk-limited state-to-state solves with ruckig.

This is the paper's in-betweening problem (Park et al. 2024, §III-F, the commented-out programme):
from the current position and velocity (here also acceleration) to the next clip's start position
and velocity, inside position, acceleration and jerk limits. ruckig solves it in closed form with
all joints synchronised to arrive together; durations are whole control cycles so the next clip
starts on a tick. The free ruckig build ignores position limits, so every solve is checked against
them; where a synchronised joint would overshoot one, the robot first stops every joint as fast
as it can (a braking solve) and then moves from rest.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from masquerade.actions.robot import RobotModel

State = tuple[np.ndarray, np.ndarray, np.ndarray]  # positions, velocities, accelerations


@dataclass(frozen=True)
class Transition:
    """A transition as ruckig trajectories played one after the other; `state(t)` from its start."""

    segments: tuple[tuple[float, Any], ...]  # (start time, ruckig.Trajectory)
    duration: float

    def state(self, t: float) -> State:
        start, trajectory = self.segments[0]
        for segment in self.segments[1:]:
            if t >= segment[0]:
                start, trajectory = segment
        local = min(max(t - start, 0.0), trajectory.duration)
        position, velocity, acceleration = trajectory.at_time(local)
        return np.array(position), np.array(velocity), np.array(acceleration)

    @property
    def braked(self) -> bool:
        """True when the direct solve would have left the position limits and the robot stopped first."""
        return len(self.segments) > 1


class TransitionPlanner:
    """Plans transitions for one robot; reuses its ruckig objects (not thread-safe)."""

    def __init__(self, robot: RobotModel, control_rate: float = 100.0) -> None:
        import ruckig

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
        self._input.duration_discretization = ruckig.DurationDiscretization.Discrete
        self._dofs = dofs

    def _solve(self, start: State, target: State, interface: Any, synchronization: Any) -> Any:
        inp = self._input
        inp.control_interface = interface
        inp.synchronization = synchronization
        inp.current_position, inp.current_velocity, inp.current_acceleration = (x.tolist() for x in start)
        inp.target_position, inp.target_velocity, inp.target_acceleration = (x.tolist() for x in target)
        trajectory = self._ruckig.Trajectory(self._dofs)
        result = self._solver.calculate(inp, trajectory)
        if result not in (self._ruckig.Result.Working, self._ruckig.Result.Finished):
            raise ValueError(f"ruckig could not plan the transition: {result}")
        return trajectory

    def _inside_limits(self, trajectory: Any) -> bool:
        low = np.array([extremum.min for extremum in trajectory.position_extrema])
        high = np.array([extremum.max for extremum in trajectory.position_extrema])
        return bool(np.all(low >= self.robot.lower) and np.all(high <= self.robot.upper))

    def plan(self, start: State, target: State) -> Transition:
        """The fastest move from `start` to `target` (both: positions, velocities, accelerations)."""
        rk = self._ruckig
        direct = self._solve(start, target, rk.ControlInterface.Position, rk.Synchronization.Time)
        if self._inside_limits(direct):
            return Transition(((0.0, direct),), direct.duration)
        zeros = np.zeros(self._dofs)
        brake = self._solve(start, (zeros, zeros, zeros), rk.ControlInterface.Velocity, rk.Synchronization.No)
        stopped = np.array(brake.at_time(brake.duration)[0])
        move = self._solve(
            (stopped, zeros, zeros), target, rk.ControlInterface.Position, rk.Synchronization.Time
        )
        return Transition(((0.0, brake), (brake.duration, move)), brake.duration + move.duration)
