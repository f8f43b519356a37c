"""The limit check at the driver boundary: a robot never receives a command outside its limits.

Every driver passes each command through one `LimitGuard` before anything leaves the process.
A value past a limit is clamped to it and reported; a command that cannot be made safe by
clamping (NaN or infinite values, a joint the robot does not have, mismatched lengths, time going
backwards) is rejected whole, so the robot keeps its last safe command.

Checked per joint: position within [lower, upper]; |velocity| ≤ max_velocity; |acceleration| ≤
max_acceleration; and the step from the previous accepted position no faster than max_velocity
over the time between the two commands (a jump is a velocity violation too, whatever the
command's velocity field says).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec

ROUNDING = 1e-9
"""Relative size of an overshoot that is clamped silently, as floating-point rounding."""

STEP_TOLERANCE = 0.02
"""Relative slack on the position step, so a trajectory sampled exactly at max_velocity passes."""


@dataclass(frozen=True, slots=True)
class LimitViolation:
    """One value a driver refused to forward: what it was, the limit, and what was done."""

    t: float
    joint: str
    kind: str  # position | velocity | acceleration | step | not_finite | unknown_joint | malformed | time
    value: float
    limit: float
    action: str  # "clamped" or "rejected"

    def __str__(self) -> str:
        where = f" {self.joint}" if self.joint else ""
        what = {
            "not_finite": f"value {self.value} is not a finite number",
            "unknown_joint": "the robot has no such joint",
            "malformed": f"{self.value:.0f} values for {self.limit:.0f} joint names",
            "time": f"time {self.value:.6g} s is not after the previous command's {self.limit:.6g} s",
        }.get(self.kind, f"{self.kind} {self.value:.6g} past limit {self.limit:.6g}")
        return f"t={self.t:.3f} s{where}: {what}, command {self.action}"


ViolationCallback = Callable[[LimitViolation], None]


def _clamp(value: float, low: float, high: float) -> float:
    return min(max(value, low), high)


class LimitGuard:
    """Clamps or rejects commands against the robot's joint specs, counting and reporting each case."""

    def __init__(self, joints: Sequence[JointSpec], on_violation: ViolationCallback | None = None) -> None:
        self.joints = {spec.name: spec for spec in joints}
        if len(self.joints) != len(joints):
            raise ValueError("joint specs name a joint twice")
        for spec in joints:
            limits = (spec.lower, spec.upper, spec.max_velocity, spec.max_acceleration, spec.max_jerk)
            if not all(math.isfinite(x) for x in limits) or spec.lower > spec.upper:
                raise ValueError(f"joint {spec.name}: limits must be finite with lower ≤ upper, got {spec}")
            if spec.max_velocity <= 0 or spec.max_acceleration <= 0 or spec.max_jerk <= 0:
                raise ValueError(f"joint {spec.name}: velocity, acceleration and jerk limits must be > 0")
        self.on_violation = on_violation
        self.counts: Counter[str] = Counter()
        self.clamped = 0
        self.rejected = 0
        self._last: dict[str, tuple[float, float]] = {}  # joint → (t, position) last forwarded

    def _report(self, violation: LimitViolation) -> None:
        self.counts[violation.kind] += 1
        if self.on_violation is not None:
            self.on_violation(violation)

    def _reject(self, t: float, joint: str, kind: str, value: float, limit: float) -> None:
        self.rejected += 1
        self._report(LimitViolation(t, joint, kind, value, limit, "rejected"))

    def check(self, command: JointCommand) -> JointCommand | None:
        """The command with every value inside the limits, or None when it must not be sent at all."""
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
        for name in command.names:
            previous = self._last.get(name)
            if previous is not None and t <= previous[0]:
                self._reject(t, name, "time", t, previous[0])
                return None

        if self._inside(command):
            for name, position in zip(command.names, command.positions, strict=True):
                self._last[name] = (t, position)
            return command

        violations: list[LimitViolation] = []

        def limited(name: str, kind: str, value: float, low: float, high: float) -> float:
            safe = _clamp(value, low, high)
            # an overshoot of floating-point size (a trajectory that ends exactly on a limit) is
            # clamped without a report: it is the limit, up to rounding
            if abs(safe - value) > ROUNDING * max(1.0, high - low):
                violations.append(
                    LimitViolation(t, name, kind, value, high if value > high else low, "clamped")
                )
            return safe

        positions, velocities, accelerations = [], [], []
        for i, name in enumerate(command.names):
            spec = self.joints[name]
            position = limited(name, "position", command.positions[i], spec.lower, spec.upper)
            previous = self._last.get(name)
            if previous is not None:
                reach = spec.max_velocity * (t - previous[0]) * (1.0 + STEP_TOLERANCE) + 1e-9
                position = limited(name, "step", position, previous[1] - reach, previous[1] + reach)
            positions.append(position)
            if command.velocities:
                vmax = spec.max_velocity
                velocities.append(limited(name, "velocity", command.velocities[i], -vmax, vmax))
            if command.accelerations:
                amax = spec.max_acceleration
                accelerations.append(limited(name, "acceleration", command.accelerations[i], -amax, amax))

        for name, position in zip(command.names, positions, strict=True):
            self._last[name] = (t, position)
        if not violations:
            unchanged = positions == list(command.positions) and velocities == list(command.velocities)
            if unchanged and accelerations == list(command.accelerations):
                return command
            return JointCommand(t, command.names, tuple(positions), tuple(velocities), tuple(accelerations))
        self.clamped += 1
        for violation in violations:
            self._report(violation)
        return JointCommand(t, command.names, tuple(positions), tuple(velocities), tuple(accelerations))

    def _inside(self, command: JointCommand) -> bool:
        """True when no value needs clamping: the common case, checked in one tight loop."""
        t = command.t
        velocities = command.velocities or (0.0,) * len(command.names)
        accelerations = command.accelerations or (0.0,) * len(command.names)
        for name, p, v, a in zip(command.names, command.positions, velocities, accelerations, strict=True):
            spec = self.joints[name]
            if not (spec.lower <= p <= spec.upper and -spec.max_velocity <= v <= spec.max_velocity):
                return False
            if not -spec.max_acceleration <= a <= spec.max_acceleration:
                return False
            previous = self._last.get(name)
            if previous is not None:
                reach = spec.max_velocity * (t - previous[0]) * (1.0 + STEP_TOLERANCE) + 1e-9
                if not -reach <= p - previous[1] <= reach:
                    return False
        return True

    def check_face(self, face: FaceCommand) -> FaceCommand | None:
        """The face command, or None when its time stamp is not a number."""
        if not math.isfinite(face.t):
            self._reject(face.t, "", "not_finite", face.t, 0.0)
            return None
        return face
