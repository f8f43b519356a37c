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
    """A transition as ruckig trajectories played one after the other; `state(t)` from its start.

    ruckig meets the target position to about 1e-8 rad; `correction` (target minus where ruckig
    ends) is blended in along a quintic smoothstep so the next clip takes over exactly, with no
    step that a differentiating controller would see as a jerk spike.
    """

    segments: tuple[tuple[float, Any], ...]  # (start time, ruckig.Trajectory)
    duration: float
    correction: np.ndarray

    def state(self, t: float) -> State:
        start, trajectory = self.segments[0]
        for segment in self.segments[1:]:
            if t >= segment[0]:
                start, trajectory = segment
        local = min(max(t - start, 0.0), trajectory.duration)
        position, velocity, acceleration = (np.array(x) for x in trajectory.at_time(local))
        if self.duration > 0.0:
            u = min(max(t / self.duration, 0.0), 1.0)
            position += self.correction * (10 * u**3 - 15 * u**4 + 6 * u**5)
            velocity += self.correction * (30 * u**2 - 60 * u**3 + 30 * u**4) / self.duration
            acceleration += self.correction * (60 * u - 180 * u**2 + 120 * u**3) / self.duration**2
        return position, velocity, acceleration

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
            return Transition(((0.0, direct),), direct.duration, self._miss(direct, target))
        zeros = np.zeros(self._dofs)
        brake = self._solve(start, (zeros, zeros, zeros), rk.ControlInterface.Velocity, rk.Synchronization.No)
        stopped = np.array(brake.at_time(brake.duration)[0])
        move = self._solve(
            (stopped, zeros, zeros), target, rk.ControlInterface.Position, rk.Synchronization.Time
        )
        return Transition(
            ((0.0, brake), (brake.duration, move)), brake.duration + move.duration, self._miss(move, target)
        )

    @staticmethod
    def _miss(trajectory: Any, target: State) -> np.ndarray:
        return target[0] - np.array(trajectory.at_time(trajectory.duration)[0])
