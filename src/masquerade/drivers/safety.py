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
from typing import NamedTuple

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


def _clamp(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


class _Limits(NamedTuple):
    """One joint's limits as the per-command checks compare them, worked out once per guard (a
    command is checked every control tick: the products are not recomputed for every joint). A
    tuple, so that the loop over a command's joints unpacks it at once."""

    lower: float
    upper: float
    slack: float  # rounding allowed past a position limit
    max_velocity: float
    max_acceleration: float
    declared_velocity: float  # the most a command may declare (rounding allowed)
    declared_acceleration: float
    step_velocity: float  # the most a step between commands may imply (sampling allowed)
    step_acceleration: float

    @classmethod
    def of(cls, spec: JointSpec) -> _Limits:
        vmax, amax = spec.max_velocity, spec.max_acceleration
        return cls(
            spec.lower,
            spec.upper,
            ROUNDING * max(1.0, spec.upper - spec.lower),
            vmax,
            amax,
            vmax * (1.0 + ROUNDING),
            amax * (1.0 + ROUNDING),
            vmax * (1.0 + TOLERANCE),
            amax * (1.0 + TOLERANCE),
        )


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
        self._names = tuple(self.joints)
        self._limits = [_Limits.of(spec) for spec in joints]
        # The robot's state per joint, in the order of `joints`; commands name their joints, and the
        # joint indices of each list of names seen are kept (a driver sends the same few lists).
        self._position = [float(p) for p in rest]
        self._velocity = [0.0] * len(joints)
        self._indices: dict[tuple[str, ...], tuple[int, ...]] = {}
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
            self._velocity[self._names.index(name)] = 0.0

    def check(self, command: JointCommand) -> JointCommand | None:
        """The command as it may be forwarded (itself, or the limited move toward it), or None."""
        indices = self._valid(command)
        if indices is None:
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
        if self._arrival is None or now - self._arrival > HOLD:
            self._velocity = [0.0] * len(self._velocity)  # the robot stands still after a silence
        # the time this command gets: its stamp's step (at most HOLD), on a timeline that follows the
        # stamps but is kept within JITTER of the clock, so commands neither bank time that passed
        # without them (a burst after a gap) nor run ahead of the clock
        step = min(t - self._stamp, HOLD) if self._stamp is not None else 0.0
        if self._timeline is None or self._timeline > now + JITTER:  # first command, or the clock went back
            base = now - step
        else:
            base = max(self._timeline, now - step - JITTER)
        dt = max(0.0, min(base + step, now + JITTER) - base)
        if len(indices) < len(self._velocity):
            velocity = [0.0] * len(self._velocity)  # joints a command leaves out hold still
            for i in indices:
                velocity[i] = self._velocity[i]
            self._velocity = velocity
        forwarded, violation = self._limited(command, indices, dt)
        self._timeline, self._stamp, self._arrival = base + dt, t, now
        if violation is not None:
            self.limited += 1
            self._report(violation)
        return forwarded

    def _valid(self, command: JointCommand) -> tuple[int, ...] | None:
        """The joint indices of the command's names, or None when it fails a structural or static
        check (and is refused whole). A command within every limit is accepted in one pass; any
        other is judged check by check (`_refuse`), so the first problem is the one reported."""
        indices = self._indices.get(command.names)
        n = len(command.names)
        if (
            indices is None
            or len(command.positions) != n
            or len(command.velocities) not in (0, n)
            or len(command.accelerations) not in (0, n)
            or not math.isfinite(command.t)
        ):
            return self._refuse(command)
        limits = self._limits
        # the comparisons fail for NaN and infinities too: a non-finite value is judged by `_refuse`
        for i, position in zip(indices, command.positions, strict=True):
            joint = limits[i]
            if not joint.lower - joint.slack <= position <= joint.upper + joint.slack:
                return self._refuse(command)
        for i, velocity in zip(indices, command.velocities, strict=False):
            cap = limits[i].declared_velocity
            if not -cap <= velocity <= cap:
                return self._refuse(command)
        for i, acceleration in zip(indices, command.accelerations, strict=False):
            cap = limits[i].declared_acceleration
            if not -cap <= acceleration <= cap:
                return self._refuse(command)
        return indices

    def _refuse(self, command: JointCommand) -> tuple[int, ...] | None:
        """Each check in turn, reporting the first failed one; the indices when none fails."""
        t = command.t
        n = len(command.names)
        if len(command.positions) != n or len(command.velocities) not in (0, n):
            self._reject(t, "", "malformed", float(len(command.positions)), float(n))
            return None
        if len(command.accelerations) not in (0, n) or len(set(command.names)) != n:
            self._reject(t, "", "malformed", float(len(command.accelerations)), float(n))
            return None
        if not math.isfinite(t):
            self._reject(t, "", "not_finite", t, 0.0)
            return None
        for name in command.names:
            if name not in self.joints:
                self._reject(t, name, "unknown_joint", math.nan, math.nan)
                return None
        for values in (command.positions, command.velocities, command.accelerations):
            for name, value in zip(command.names, values, strict=False):
                if not math.isfinite(value):
                    self._reject(t, name, "not_finite", value, 0.0)
                    return None
        indices = tuple(map(self._names.index, command.names))
        for k, (i, name) in enumerate(zip(indices, command.names, strict=True)):
            joint = self._limits[i]
            position = command.positions[k]
            if not joint.lower - joint.slack <= position <= joint.upper + joint.slack:
                limit = joint.upper if position > joint.upper else joint.lower
                self._reject(t, name, "position", position, limit)
                return None
            for kind, values, cap, limit in (
                ("velocity", command.velocities, joint.declared_velocity, joint.max_velocity),
                ("acceleration", command.accelerations, joint.declared_acceleration, joint.max_acceleration),
            ):
                if values and abs(values[k]) > cap:
                    self._reject(t, name, kind, values[k], limit)
                    return None
        self._indices[command.names] = indices
        return indices

    def _limited(
        self, command: JointCommand, indices: tuple[int, ...], dt: float
    ) -> tuple[JointCommand, LimitViolation | None]:
        """The command as forwarded, and the first violation, if any: a joint whose step fits its
        limits keeps its command; the others take the limit-respecting move toward it. The robot's
        state follows the forwarded command."""
        limits, state, speeds = self._limits, self._position, self._velocity
        declares_v, declares_a = bool(command.velocities), bool(command.accelerations)
        positions: list[float] = []
        velocities: list[float] = []
        accelerations: list[float] = []
        first: LimitViolation | None = None
        for k, i in enumerate(indices):
            lower, upper, slack, vmax, amax, _, _, step_v, step_a = limits[i]
            # declared values past a limit are past it by rounding only (checked above): clamped
            target = command.positions[k]
            if not lower <= target <= upper:
                target = _clamp(target, lower, upper)
            declared_v = command.velocities[k] if declares_v else 0.0
            if not -vmax <= declared_v <= vmax:
                declared_v = _clamp(declared_v, -vmax, vmax)
            declared_a = command.accelerations[k] if declares_a else 0.0
            if not -amax <= declared_a <= amax:
                declared_a = _clamp(declared_a, -amax, amax)
            start, previous = state[i], speeds[i]
            if dt > 0:
                velocity = (target - start) / dt
                over_v = abs(velocity) - step_v
                over_a = abs(velocity - previous) - step_a * dt
                if over_v <= 1e-9 and over_a <= 1e-9:
                    state[i], speeds[i] = target, velocity
                    positions.append(target)
                    velocities.append(declared_v)
                    accelerations.append(declared_a)
                    continue
                kind, value, limit = (
                    ("velocity", velocity, vmax)
                    if over_v > 1e-9
                    else ("acceleration", (velocity - previous) / dt, amax)
                )
            elif abs(target - start) <= slack:
                positions.append(start)
                velocities.append(declared_v)
                accelerations.append(declared_a)
                continue
            else:  # a command with no time at all (a burst): the robot cannot move
                kind, value, limit = "velocity", math.inf, vmax
            if first is None:
                first = LimitViolation(command.t, self._names[i], kind, value, limit, "limited")
            position, velocity = self._move_toward(limits[i], start, previous, target, dt)
            state[i], speeds[i] = position, velocity
            positions.append(position)
            velocities.append(velocity)
            accelerations.append(_clamp((velocity - previous) / dt, -amax, amax) if dt > 0 else 0.0)
        forwarded = (
            tuple(positions),
            tuple(velocities) if declares_v else (),
            tuple(accelerations) if declares_a else (),
        )
        if forwarded == (command.positions, command.velocities, command.accelerations):
            return command, first  # unchanged (or changed by no more than rounding)
        return JointCommand(command.t, command.names, *forwarded), first

    @staticmethod
    def _move_toward(
        joint: _Limits, start: float, velocity: float, target: float, dt: float
    ) -> tuple[float, float]:
        """One step of dt from (start, velocity) toward target: velocity and acceleration at most
        their maxima, and no faster than lets the joint brake to a stop at the target."""
        if dt <= 0:
            return start, velocity
        error = target - start
        braking = math.sqrt(2.0 * joint.max_acceleration * abs(error))
        wanted = math.copysign(min(abs(error) / dt, braking), error)
        low = max(-joint.max_velocity, velocity - joint.max_acceleration * dt)
        high = min(joint.max_velocity, velocity + joint.max_acceleration * dt)
        step = _clamp(wanted, min(low, high), max(low, high))
        position = _clamp(start + step * dt, joint.lower, joint.upper)
        return position, (position - start) / dt

    def check_face(self, face: FaceCommand) -> FaceCommand | None:
        """The face command, or None when its time stamp is not a number."""
        if not math.isfinite(face.t):
            self._reject(face.t, "", "not_finite", face.t, 0.0)
            return None
        return face
