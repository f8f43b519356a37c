"""The limit check at the driver boundary: a robot never receives a command outside its limits.

Every driver passes each command through one `LimitGuard` before anything leaves the process. The
guard judges each command against the one before it (the first one against the robot's known
state, its rest pose) *as the robot will execute it*: for a real robot that is on the wall clock
(`clock`, monotonic seconds, read here at the boundary and injected so tests can drive it); for the
in-process simulator it is the command's own time.

- A command that is not a valid target is refused whole and the robot keeps its last command:
  NaN or infinite values, a joint the robot does not have, mismatched lengths, a position outside
  [lower, upper], a declared velocity or acceleration past its maximum, a time stamp that goes
  back or leaps ahead of the clock (refused without locking the robot out: the next good command
  passes).
- A valid target that the robot cannot reach in the time it gets (a jump, a burst of commands
  after a freeze, a change of velocity faster than max_acceleration) is replaced by the
  limit-respecting move toward it: velocity and acceleration at their maxima, braking so as not
  to overshoot.

Either way the guard reports it (`LimitViolation`); nothing is ever changed silently beyond
floating-point rounding.

The time a command gets is the time since the previous one on the execution timeline, which
follows the command stamps but is kept within `JITTER` of the clock: commands cannot bank time
(no catch-up burst after a gap) and cannot run ahead of the wall clock by more than the jitter.
After `HOLD` seconds without a command the robot is taken to hold its last position at rest.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec

Clock = Callable[[], float]
"""Monotonic seconds (`time.monotonic` for a real robot)."""

ROUNDING = 1e-9
"""Relative size of an overshoot that is clamped silently, as floating-point rounding."""

TOLERANCE = 0.01
"""Relative slack on velocity and acceleration between commands (sampling of an exact trajectory)."""

JITTER = 0.008
"""Seconds the command timeline may run ahead of, or fall behind, the clock. Over a 0.2 s window
this bounds the speed a robot sees to (1 + 2 JITTER / 0.2)(1 + TOLERANCE) ≈ 1.09 × max_velocity."""

HOLD = 0.1
"""Seconds without a command after which the robot is taken to hold its last position at rest; also
the longest step one command may be judged over."""

LEAP = 1.0
"""Seconds a time stamp may run ahead of the clock before the command is refused."""


@dataclass(frozen=True, slots=True)
class LimitViolation:
    """One command a driver did not forward as given: what was wrong, the limit, and what was done."""

    t: float
    joint: str
    kind: str  # position | velocity | acceleration | not_finite | unknown_joint | malformed | time | leap
    value: float
    limit: float
    action: str  # "limited" (replaced by a limit-respecting move toward it) or "rejected"

    def __str__(self) -> str:
        where = f" {self.joint}" if self.joint else ""
        what = {
            "not_finite": f"value {self.value} is not a finite number",
            "unknown_joint": "the robot has no such joint",
            "malformed": f"{self.value:.0f} values for {self.limit:.0f} joint names",
            "time": f"time {self.value:.6g} s is not after the previous command's {self.limit:.6g} s",
            "leap": f"time leaps {self.value:.6g} s ahead, past the clock's {self.limit:.6g} s",
        }.get(self.kind, f"{self.kind} {self.value:.6g} past limit {self.limit:.6g}")
        return f"t={self.t:.3f} s{where}: {what}, command {self.action}"


ViolationCallback = Callable[[LimitViolation], None]


@dataclass(frozen=True, slots=True)
class _Joint:
    """One joint of a checked command: where it goes, at what speed over its step (implied by the
    positions), and the velocity and acceleration the forwarded command declares."""

    name: str
    position: float
    velocity: float
    declared_velocity: float
    declared_acceleration: float


def _clamp(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


class LimitGuard:
    """Refuses or limits commands against the robot's joint specs, counting and reporting each case.

    `start` is the robot's known position per joint before the first command (default: at rest,
    zero or the nearest limit); `clock` is the wall clock of a real robot, None to judge time by
    the commands' own stamps (the simulator).
    """

    def __init__(
        self,
        joints: Sequence[JointSpec],
        on_violation: ViolationCallback | None = None,
        *,
        clock: Clock | None = None,
        start: Sequence[float] | None = None,
    ) -> None:
        self.joints = {spec.name: spec for spec in joints}
        if len(self.joints) != len(joints):
            raise ValueError("joint specs name a joint twice")
        for spec in joints:
            limits = (spec.lower, spec.upper, spec.max_velocity, spec.max_acceleration, spec.max_jerk)
            if not all(math.isfinite(x) for x in limits) or spec.lower > spec.upper:
                raise ValueError(f"joint {spec.name}: limits must be finite with lower ≤ upper, got {spec}")
            if spec.max_velocity <= 0 or spec.max_acceleration <= 0 or spec.max_jerk <= 0:
                raise ValueError(f"joint {spec.name}: velocity, acceleration and jerk limits must be > 0")
        rest = start if start is not None else [_clamp(0.0, s.lower, s.upper) for s in joints]
        if len(rest) != len(joints):
            raise ValueError(f"{len(rest)} start positions for {len(joints)} joints")
        self.on_violation = on_violation
        self.clock = clock
        self.counts: Counter[str] = Counter()
        self.limited = 0
        self.rejected = 0
        self._position = {spec.name: float(p) for spec, p in zip(joints, rest, strict=True)}
        self._velocity = dict.fromkeys(self.joints, 0.0)
        self._stamp: float | None = None  # the last forwarded command's own time
        self._timeline: float | None = None  # its time on the execution timeline
        self._arrival: float | None = None  # the clock when it was forwarded

    def _report(self, violation: LimitViolation) -> None:
        self.counts[violation.kind] += 1
        if self.on_violation is not None:
            self.on_violation(violation)

    def _reject(self, t: float, joint: str, kind: str, value: float, limit: float) -> None:
        self.rejected += 1
        self._report(LimitViolation(t, joint, kind, value, limit, "rejected"))

    def holding(self) -> bool:
        """True when a real robot has had no command for `HOLD` seconds: it holds still."""
        if self.clock is None or self._arrival is None:
            return False
        return self.clock() - self._arrival > HOLD

    def stopped(self, names: Sequence[str]) -> None:
        """These joints were stopped by the driver (a base told to stand still): the next command
        is judged from rest for them."""
        for name in names:
            self._velocity[name] = 0.0

    def check(self, command: JointCommand) -> JointCommand | None:
        """The command as it may be forwarded (itself, or the limited move toward it), or None."""
        if not self._valid(command):
            return None
        t = command.t
        now = self.clock() if self.clock is not None else t
        if self._stamp is not None and t <= self._stamp:
            previous = self._stamp
            if t < previous:
                self._stamp = t  # re-base: a source that restarted its clock is not locked out
            self._reject(t, "", "time", t, previous)
            return None
        if self.clock is not None and self._stamp is not None and self._arrival is not None:
            ahead = (t - self._stamp) - (now - self._arrival)
            if ahead > LEAP:
                self._reject(t, "", "leap", ahead, LEAP)
                return None
        silent = self._arrival is None or now - self._arrival > HOLD
        if silent:
            self._velocity = dict.fromkeys(self._velocity, 0.0)  # the robot stands still after a silence
        # the time this command gets: its stamp's step (at most HOLD), on a timeline that follows the
        # stamps but is kept within JITTER of the clock, so commands neither bank time that passed
        # without them (a burst after a gap) nor run ahead of the clock
        step = min(t - self._stamp, HOLD) if self._stamp is not None else 0.0
        if self._timeline is None or self._timeline > now + JITTER:  # first command, or the clock went back
            base = now - step
        else:
            base = max(self._timeline, now - step - JITTER)
        dt = max(0.0, min(base + step, now + JITTER) - base)
        joints, violation = self._limited(command, dt)
        self._timeline, self._stamp, self._arrival = base + dt, t, now
        for name in self.joints.keys() - set(command.names):
            self._velocity[name] = 0.0  # joints a command leaves out hold still
        for joint in joints:
            self._position[joint.name], self._velocity[joint.name] = joint.position, joint.velocity
        if violation is not None:
            self.limited += 1
            self._report(violation)
        forwarded = JointCommand(
            t,
            command.names,
            tuple(joint.position for joint in joints),
            tuple(joint.declared_velocity for joint in joints) if command.velocities else (),
            tuple(joint.declared_acceleration for joint in joints) if command.accelerations else (),
        )
        return command if forwarded == command else forwarded  # unchanged, or limited (or rounded)

    def _valid(self, command: JointCommand) -> bool:
        """The structural and static checks: a command failing one is refused whole."""
        t = command.t
        n = len(command.names)
        if len(command.positions) != n or len(command.velocities) not in (0, n):
            self._reject(t, "", "malformed", float(len(command.positions)), float(n))
            return False
        if len(command.accelerations) not in (0, n) or len(set(command.names)) != n:
            self._reject(t, "", "malformed", float(len(command.accelerations)), float(n))
            return False
        if not math.isfinite(t):
            self._reject(t, "", "not_finite", t, 0.0)
            return False
        for name in command.names:
            if name not in self.joints:
                self._reject(t, name, "unknown_joint", math.nan, math.nan)
                return False
        for values in (command.positions, command.velocities, command.accelerations):
            for name, value in zip(command.names, values, strict=False):
                if not math.isfinite(value):
                    self._reject(t, name, "not_finite", value, 0.0)
                    return False
        for i, name in enumerate(command.names):
            spec = self.joints[name]
            slack = ROUNDING * max(1.0, spec.upper - spec.lower)
            position = command.positions[i]
            if not spec.lower - slack <= position <= spec.upper + slack:
                self._reject(
                    t, name, "position", position, spec.upper if position > spec.upper else spec.lower
                )
                return False
            for kind, values, limit in (
                ("velocity", command.velocities, spec.max_velocity),
                ("acceleration", command.accelerations, spec.max_acceleration),
            ):
                if values and abs(values[i]) > limit * (1.0 + ROUNDING):
                    self._reject(t, name, kind, values[i], limit)
                    return False
        return True

    def _limited(self, command: JointCommand, dt: float) -> tuple[list[_Joint], LimitViolation | None]:
        """Every joint as forwarded, and the first violation, if any: a joint whose step fits its
        limits keeps its command; the others take the limit-respecting move toward it."""
        out: list[_Joint] = []
        first: LimitViolation | None = None
        for i, name in enumerate(command.names):
            spec = self.joints[name]
            target = _clamp(command.positions[i], spec.lower, spec.upper)  # rounding only (checked above)
            start, previous = self._position[name], self._velocity[name]
            vmax, amax = spec.max_velocity, spec.max_acceleration  # declared values: rounding only
            declared_v = _clamp(command.velocities[i], -vmax, vmax) if command.velocities else 0.0
            declared_a = _clamp(command.accelerations[i], -amax, amax) if command.accelerations else 0.0
            if dt > 0:
                velocity = (target - start) / dt
                over_v = abs(velocity) - spec.max_velocity * (1.0 + TOLERANCE)
                over_a = abs(velocity - previous) - spec.max_acceleration * (1.0 + TOLERANCE) * dt
                if over_v <= 1e-9 and over_a <= 1e-9:
                    out.append(_Joint(name, target, velocity, declared_v, declared_a))
                    continue
                kind, value, limit = (
                    ("velocity", velocity, spec.max_velocity)
                    if over_v > 1e-9
                    else ("acceleration", (velocity - previous) / dt, spec.max_acceleration)
                )
            elif abs(target - start) <= ROUNDING * max(1.0, spec.upper - spec.lower):
                out.append(_Joint(name, start, previous, declared_v, declared_a))
                continue
            else:  # a command with no time at all (a burst): the robot cannot move
                kind, value, limit = "velocity", math.inf, spec.max_velocity
            if first is None:
                first = LimitViolation(command.t, name, kind, value, limit, "limited")
            position, velocity = self._move_toward(spec, start, previous, target, dt)
            acceleration = _clamp((velocity - previous) / dt, -amax, amax) if dt > 0 else 0.0
            out.append(_Joint(name, position, velocity, velocity, acceleration))
        return out, first

    @staticmethod
    def _move_toward(
        spec: JointSpec, start: float, velocity: float, target: float, dt: float
    ) -> tuple[float, float]:
        """One step of dt from (start, velocity) toward target: velocity and acceleration at most
        their maxima, and no faster than lets the joint brake to a stop at the target."""
        if dt <= 0:
            return start, velocity
        error = target - start
        braking = math.sqrt(2.0 * spec.max_acceleration * abs(error))
        wanted = math.copysign(min(abs(error) / dt, braking), error)
        low = max(-spec.max_velocity, velocity - spec.max_acceleration * dt)
        high = min(spec.max_velocity, velocity + spec.max_acceleration * dt)
        step = _clamp(wanted, min(low, high), max(low, high))
        position = _clamp(start + step * dt, spec.lower, spec.upper)
        return position, (position - start) / dt

    def check_face(self, face: FaceCommand) -> FaceCommand | None:
        """The face command, or None when its time stamp is not a number."""
        if not math.isfinite(face.t):
            self._reject(face.t, "", "not_finite", face.t, 0.0)
            return None
        return face
