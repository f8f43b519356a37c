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

The straight way between two poses can pass through the body (an arm swinging from a raised wave
into a book held in front sweeps the elbow through the chest). `RoutePlanner` checks the direct
transition against the robot's collision geometry and, when it touches, goes round: through the
rest pose at the target's heading, else with the arms first turned out from the body by their repair
joints (as the library repairs a variant), carried round and lowered into the target, else with
one other shoulder or elbow joint turned instead (as the library's repair tries them). Each detour
stops at its poses; the first way clear of the body is taken. Where every way out of a moving arm
touches (two hands closing fast: braking carries them on), what plays is played on and left later
instead, where it has slowed or turned: the motion playing at one of its next keyframes, or a way
to a motion still under way where it stops or arrives (then at the motion's keyframes), the direct
way from any of them before a detour from one. Planning and checking happen from the player's own
commanded state at the instant the way starts, so the robot never starts on a way that has not been
checked; the search (`Planning`) can run a collision query at a time in the control loop's spare
time before then.
"""

from __future__ import annotations

from collections.abc import Callable, Generator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

from masquerade.actions.clips import Clip, even_grid
from masquerade.actions.library import arm_joints_besides
from masquerade.errors import PlanningError, require_extra

COLLISION_RATE = 10.0  # Hz: self-collision samples along a transition
# how far (rad) the repair joints turn the arms out for a detour, tried in turn (the nearest first);
# then each other shoulder and elbow joint on its own, either way
DETOUR_LIFTS = (0.05, 0.1, 0.15, 0.2, 0.3, 0.4)
OTHER_JOINT_LIFTS = (0.1, 0.2, 0.4)

if TYPE_CHECKING:
    from masquerade.actions.robot import RobotModel

State = tuple[np.ndarray, np.ndarray, np.ndarray]  # positions, velocities, accelerations
T = TypeVar("T")
Search = Generator[None, None, T]  # a search that yields between its steps and returns what it found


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


@dataclass(frozen=True)
class Stretch:
    """`duration` s of what plays from its time `start`: the motion playing (or the way to it) played
    on to where the way leaves it."""

    playing: Playing
    start: float
    duration: float

    def state(self, t: float) -> State:
        return self.playing.state(self.start + min(max(t, 0.0), self.duration))

    def position_range(self) -> tuple[np.ndarray, np.ndarray]:
        """The lowest and highest position of every joint, sampled as densely as the clip's limit checks."""
        positions = np.array([self.state(float(t))[0] for t in even_grid(self.duration)])
        return positions.min(axis=0), positions.max(axis=0)


@dataclass(frozen=True)
class Route:
    """Legs played one after another (one transition when the direct way is clear); `touching` names
    the first contact of the way taken when no way was clear: (time, link, link)."""

    legs: tuple[Transition | Stretch, ...]
    touching: tuple[float, str, str] | None = None

    @property
    def duration(self) -> float:
        return sum(leg.duration for leg in self.legs)

    def state(self, t: float) -> State:
        for leg in self.legs[:-1]:
            if t < leg.duration:
                return leg.state(t)
            t -= leg.duration
        return self.legs[-1].state(t)

    def position_range(self) -> tuple[np.ndarray, np.ndarray]:
        """The lowest and highest position of every joint along the whole route (exact in the
        transitions, sampled in a stretch of clip)."""
        ranges = [leg.position_range() for leg in self.legs]
        return np.min([low for low, _ in ranges], axis=0), np.max([high for _, high in ranges], axis=0)


@dataclass(frozen=True)
class Playing:
    """What the player goes on commanding while nothing new starts: `clip`, on its own clock (held at
    its end, or looped); or, when a way to it is under way, the rest of that `route` and then the
    clip, on the route's clock."""

    clip: Clip
    route: Route | None = None

    def state(self, t: float) -> State:
        if self.route is None:
            return self.clip.state(t)
        if t < self.route.duration:
            return self.route.state(t)
        return self.clip.state(t - self.route.duration)

    def exits(self, t: float) -> tuple[float, np.ndarray]:
        """t on this clock (a loop's in its first round), and the later times a way may leave from:
        the ends of the route's legs (where it stops, and where it arrives), then the clip's
        keyframes (round a loop to where it starts again)."""
        clip = self.clip
        if self.route is None:
            t = clip.local_time(t)
            later = clip.times[clip.times > t]
            if clip.loop:
                later = np.concatenate([later, clip.times[1:] + clip.duration])[: len(clip.times) - 1]
            return t, later
        ends = np.cumsum([leg.duration for leg in self.route.legs])
        return t, np.concatenate([ends[ends > t], clip.times[1:] + self.route.duration])


def route_collisions(robot: RobotModel, route: Route | Transition) -> list[tuple[float, str, str]]:
    """(time, link, link) at every sample at `COLLISION_RATE` where the way touches the body, in
    order. The start and the end are a clip's or the rest pose, checked with the library."""
    return [(t, a, b) for t in _collision_times(route) for a, b, _ in robot.collisions(route.state(t)[0])]


def _collision_times(route: Route | Transition) -> list[float]:
    """The samples a way is checked at: from where it leaves what plays to before its end (the end
    is a clip's or the rest pose). A way's first stretch, what plays played on, plays whether the
    way is taken or not and was checked where it was planned: sampled again at other instants, the
    way NAO's and Pepper's arms were on came nearer their bodies than the margin between its own
    samples, and every way from half along it was refused."""
    first = route.legs[0] if isinstance(route, Route) else None
    leaves = first.duration if isinstance(first, Stretch) else 0.0
    times = np.arange(1.0, route.duration * COLLISION_RATE) / COLLISION_RATE
    return [float(t) for t in times if t > leaves]


def _first_touch(robot: RobotModel, route: Route) -> Search[tuple[float, str, str] | None]:
    """The first sample of `route_collisions`, one collision query per step of the search."""
    for t in _collision_times(route):
        touching = robot.collisions(route.state(t)[0])
        if touching:
            return t, touching[0][0], touching[0][1]
        yield
    return None


def steps(count: int) -> Callable[[], bool]:
    """A `Planning.advance` budget of `count` steps."""
    left = iter(range(count))
    return lambda: next(left, None) is not None


class Planning:
    """A route being searched for, a step (one collision query) at a time: `advance` while the
    control tick has time to spare, `finish` when the route is due. The search and its result do not
    depend on how it is sliced."""

    def __init__(self, search: Search[Route]) -> None:
        self._search = search
        self._route: Route | None = None

    def advance(self, more: Callable[[], bool]) -> None:
        """Search on while `more()` says there is time."""
        while self._route is None and more():
            try:
                next(self._search)
            except StopIteration as done:
                self._route = done.value

    @property
    def done(self) -> bool:
        return self._route is not None

    def found_within(self, count: int) -> bool:
        """Whether `count` more steps find the route."""
        self.advance(steps(count))
        return self.done

    def finish(self) -> Route:
        """The route, searched to the end now if it is not yet found."""
        self.advance(lambda: True)
        assert self._route is not None
        return self._route


class RoutePlanner:
    """Transitions that keep clear of the robot's own body (see the module's docstring)."""

    def __init__(self, robot: RobotModel, control_rate: float = 100.0) -> None:
        self.robot = robot
        self.transitions = TransitionPlanner(robot, control_rate)
        # the repair joints' "away from the body" turns, and each other arm joint's turns
        out = np.zeros(len(robot.joints))
        others = []
        for joint, sign in robot.repair_joints.items():
            out[robot.joint_names.index(joint)] = sign
            for other in arm_joints_besides(robot, joint):
                for way in (1.0, -1.0):
                    turn = np.zeros(len(robot.joints))
                    turn[robot.joint_names.index(other)] = way
                    others.append(turn)
        self._turns = [out * lift for lift in DETOUR_LIFTS] if out.any() else []
        self._turns += [turn * lift for turn in others for lift in OTHER_JOINT_LIFTS]

    def plan(self, start: State, target: State, leaving: tuple[Playing, float] | None = None) -> Route:
        """The direct transition if it is clear of the body, else the first clear detour, else (when
        `leaving` names what plays and its time at `start`) the direct way from one of its next
        exits, else a detour from one; if none is clear, the direct one with `touching` set (the
        caller decides whether to move at all)."""
        return self.planning(start, target, leaving).finish()

    def planning(self, start: State, target: State, leaving: tuple[Playing, float] | None = None) -> Planning:
        """`plan`, searched a step at a time."""
        return Planning(self._search(start, target, leaving))

    def _search(self, start: State, target: State, leaving: tuple[Playing, float] | None) -> Search[Route]:
        direct, touching = yield from self._direct(start, target)
        if touching is None:
            return direct
        route = (yield from self._detoured(start, target)) or Route(direct.legs, touching)
        if route.touching is None or leaving is None:
            return route
        playing, at = leaving
        at, later = playing.exits(at)
        # the direct way from every later exit before any detour from one: ARMAR-6 tries about 90
        # detours at each exit, and its searches had taken 1.5 s; a direct way leaving further on
        # arrived sooner than the detour in 72 of the 77 transitions where the two differ
        for detoured in (False, True):
            for stop in later:
                state = playing.state(float(stop))
                if detoured:
                    onward = yield from self._detoured(state, target)
                else:
                    onward, touching = yield from self._direct(state, target)
                    onward = onward if touching is None else None
                if onward is None:
                    continue
                # checked again whole, on its own samples: after the stretch the onward way is
                # sampled at other instants, between which Pepper's fingers had grazed its legs
                stretched = Route((Stretch(playing, at, float(stop) - at), *onward.legs))
                if (yield from _first_touch(self.robot, stretched)) is None:
                    return stretched
        return route

    def _direct(self, start: State, target: State) -> Search[tuple[Route, tuple[float, str, str] | None]]:
        """The direct transition, and where it first touches the body (None: clear)."""
        direct = Route((self.transitions.plan(start, target),))
        return direct, (yield from _first_touch(self.robot, direct))

    def _detoured(self, start: State, target: State) -> Search[Route | None]:
        """The first detour clear of the body, else None."""
        for poses in self._detours(start[0], target[0]):
            yield
            route = self._through(start, poses, target)
            if (yield from _first_touch(self.robot, route)) is None:
                return route
        return None

    def _detours(self, start: np.ndarray, target: np.ndarray) -> list[list[np.ndarray]]:
        """Poses to stop at on the way: the rest pose at the target's heading, then the arms turned
        out at the start, carried round at rest and lowered into the target, a little more each time
        (the repair joints, then one other arm joint)."""
        robot = self.robot
        home = robot.rest_pose.copy()
        home[robot.heading_index] = target[robot.heading_index]
        detours = [[home]] + [[pose + turn for pose in (start, home, target)] for turn in self._turns]
        return [[np.clip(pose, robot.lower, robot.upper) for pose in poses] for poses in detours]

    def _through(self, start: State, poses: list[np.ndarray], target: State) -> Route:
        zeros = np.zeros(len(self.robot.joints))
        stops = [(pose, zeros, zeros) for pose in poses]
        ends = [*stops, target]
        return Route(tuple(self.transitions.plan(a, b) for a, b in zip([start, *stops], ends, strict=True)))
