"""The streaming player: decisions in, one joint command per control tick out.

`play` starts a ruckig transition from whatever the robot is commanded at that instant (inside a
clip, at its held end, or halfway through another transition) to the start of the chosen variant;
`step` then returns the command at any time: the transition, then the clip (looped or held).
"""

from __future__ import annotations

import numpy as np

from masquerade.actions.clips import Clip
from masquerade.actions.commands import JointCommand
from masquerade.actions.library import ActionLibrary
from masquerade.actions.transitions import State, Transition, TransitionPlanner


class ActionPlayer:
    """Plays motions of a library on one clock; starts at the robot's rest pose."""

    def __init__(self, library: ActionLibrary, control_rate: float = 100.0) -> None:
        self.library = library
        self.control_rate = control_rate
        self.robot = library.robot
        self._planner = TransitionPlanner(library.robot, control_rate)
        zeros = np.zeros(len(self.robot.joints))
        self._rest: State = (self.robot.rest_pose.copy(), zeros, zeros)
        self._transition: Transition | None = None
        self._transition_start = 0.0
        self._clip: Clip | None = None
        self._clip_start = 0.0
        self._motion: str | None = None
        self._yaw_index: int | None = None
        self._now = -np.inf

    def state(self, t: float) -> State:
        """Commanded position, velocity and acceleration at time t."""
        if self._transition is not None and t < self._transition_start + self._transition.duration:
            return self._transition.state(t - self._transition_start)
        if self._clip is not None:
            return self._clip.state(t - self._clip_start)
        return self._rest

    def _go(self, t: float, target: State, clip: Clip | None, start: State | None = None) -> float:
        self._transition = self._planner.plan(self.state(t) if start is None else start, target)
        self._transition_start = t
        self._clip, self._clip_start = clip, t + self._transition.duration
        self._now = max(self._now, t)
        return self._transition.duration

    def play(self, t: float, motion: str, yaw_index: int) -> float:
        """Move from the command at time t to the start of `motion` (yaw variant `yaw_index`), then
        play it; returns the transition's duration (s)."""
        clip = self.library.clip(motion, yaw_index)
        duration = self._go(t, clip.state(0.0), clip)
        self._motion, self._yaw_index = motion, yaw_index
        return duration

    def rest(self, t: float) -> float:
        """Move from the command at time t to the rest pose and hold it (watchdog, shutdown)."""
        duration = self._go(t, self._rest, None)
        self._motion, self._yaw_index = None, None
        return duration

    def replan(self, t: float, start: State) -> float:
        """The robot is not where the plan has it (it stood still through a gap): move from `start`
        at time t to where the current motion (or the rest pose) begins; returns the duration (s)."""
        clip = self._clip
        return self._go(t, clip.state(0.0) if clip is not None else self._rest, clip, start)

    def step(self, t: float) -> JointCommand:
        """The joint command at time t (called at the control rate)."""
        self._now = t
        position, velocity, acceleration = self.state(t)
        # a last guard: the planner and the library checks keep commands inside; this never moves one
        # (np.clip's wrapper costs more than the two ufuncs it runs, every control tick)
        position = np.minimum(np.maximum(position, self.robot.lower), self.robot.upper)
        return JointCommand(
            t=t,
            names=self.robot.joint_names,
            positions=tuple(position.tolist()),
            velocities=tuple(velocity.tolist()),
            accelerations=tuple(acceleration.tolist()),
        )

    @property
    def current_motion(self) -> str | None:
        """The motion being played or transitioned to; None at (or on the way to) rest."""
        return self._motion

    @property
    def yaw_index(self) -> int | None:
        return self._yaw_index

    @property
    def in_transition(self) -> bool:
        """True while the last stepped time is inside a transition."""
        if self._transition is None:
            return False
        return self._now < self._transition_start + self._transition.duration
