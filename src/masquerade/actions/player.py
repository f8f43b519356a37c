"""The streaming player: decisions in, one joint command per control tick out.

`play` starts a transition from whatever the robot is commanded at that instant (inside a clip, at
its held end, or halfway through another transition) to the start of the chosen variant, on a way
clear of the body (`transitions.RoutePlanner`); `step` then returns the command at any time: the
transition, then the clip (looped or held).
"""

from __future__ import annotations

import numpy as np

from masquerade.actions.clips import Clip
from masquerade.actions.commands import JointCommand
from masquerade.actions.library import ActionLibrary
from masquerade.actions.transitions import Planning, Playing, Route, RoutePlanner, State
from masquerade.errors import PlanningError


class ActionPlayer:
    """Plays motions of a library on one clock; starts at the robot's rest pose."""

    def __init__(self, library: ActionLibrary, control_rate: float = 100.0) -> None:
        self.library = library
        self.control_rate = control_rate
        self.robot = library.robot
        self._planner = RoutePlanner(library.robot, control_rate)
        zeros = np.zeros(len(self.robot.joints))
        self._rest: State = (self.robot.rest_pose.copy(), zeros, zeros)
        self._transition: Route | None = None
        self._transition_start = 0.0
        self._clip: Clip | None = None
        self._clip_start = 0.0
        self._motion: str | None = None
        self._yaw_index: int | None = None
        self._now = -np.inf

    def _transition_at(self, t: float) -> Route | None:
        """The transition commanded at time t, if one is."""
        route = self._transition
        return route if route is not None and t < self._transition_start + route.duration else None

    def state(self, t: float) -> State:
        """Commanded position, velocity and acceleration at time t."""
        if (route := self._transition_at(t)) is not None:
            return route.state(t - self._transition_start)
        if self._clip is not None:
            return self._clip.state(t - self._clip_start)
        return self._rest

    def _go(self, t: float, route: Route, clip: Clip | None, clear: bool = False) -> float:
        """Take `route` at t; `clear`: refuse (PlanningError) a way that touches the body."""
        if clear and route.touching is not None:
            at, a, b = route.touching
            raise PlanningError(f"every way there touches the body ({a} and {b} at {at:.1f} s)")
        self._transition = route
        self._transition_start = t
        self._clip, self._clip_start = clip, t + route.duration
        self._now = max(self._now, t)
        return route.duration

    def _playing(self, t: float) -> tuple[Playing, float] | None:
        """What plays on from time t (a motion, or the way to it) and its time then; None at rest
        or on the way there."""
        if self._clip is None:
            return None
        if (route := self._transition_at(t)) is not None:
            return Playing(self._clip, route), t - self._transition_start
        return Playing(self._clip), t - self._clip_start

    def play(self, t: float, motion: str, yaw_index: int) -> float:
        """Move from the command at time t to the start of `motion` (yaw variant `yaw_index`), then
        play it; returns the transition's duration (s). A motion that touches the body, or that no way
        clear of the body leads to, is a PlanningError, and what plays goes on."""
        return self.start(t, motion, yaw_index, self.planning(t, motion, yaw_index).finish())

    def planning(self, t: float, motion: str, yaw_index: int) -> Planning:
        """The search for `play`'s way, from the command at time t as it is planned now: valid while
        nothing else starts before t."""
        target = self.library.clip(motion, yaw_index).state(0.0)
        return self._planner.planning(self.state(t), target, self._playing(t))

    def start(self, t: float, motion: str, yaw_index: int, route: Route) -> float:
        """`play` on a way `planning` found; a variant the library could not clear of the body is a
        PlanningError, as a way that touches it is."""
        touching = self.library.touching.get((motion, yaw_index))
        if touching is not None:
            at, a, b = touching
            raise PlanningError(f"{motion}[{yaw_index}] touches the body ({a} and {b} {at:.1f} s into it)")
        duration = self._go(t, route, self.library.clip(motion, yaw_index), clear=True)
        self._motion, self._yaw_index = motion, yaw_index
        return duration

    def rest(self, t: float) -> float:
        """Move from the command at time t to the rest pose and hold it (watchdog, shutdown): on the
        first way clear of the body, and if none is, the direct one (a rest is never refused)."""
        return self.rest_on(t, self.resting(t).finish())

    def resting(self, t: float) -> Planning:
        """The search for `rest`'s way, as `planning` is for a motion's."""
        return self._planner.planning(self.state(t), self._rest, self._playing(t))

    def rest_on(self, t: float, route: Route) -> float:
        """`rest` on a way `resting` found; returns how long it takes (s)."""
        duration = self._go(t, route, None)
        self._motion, self._yaw_index = None, None
        return duration

    def replan(self, t: float, start: State) -> float:
        """The robot is not where the plan has it (it stood still through a gap): move from `start`
        at time t to where the current motion (or the rest pose) begins; returns the duration (s)."""
        clip = self._clip
        target = clip.state(0.0) if clip is not None else self._rest
        return self._go(t, self._planner.plan(start, target), clip)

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
        return self._transition_at(self._now) is not None
