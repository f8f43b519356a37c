"""The `RobotDriver` protocol and the base every driver builds on: limits checked in one place."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from types import TracebackType
from typing import Protocol, runtime_checkable

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers.safety import LimitGuard, ViolationCallback


@dataclass(frozen=True, slots=True)
class RobotState:
    """What the robot shows at time t (s): every joint's position (rad), velocity, acceleration, face."""

    t: float
    names: tuple[str, ...]
    positions: tuple[float, ...]
    velocities: tuple[float, ...]
    accelerations: tuple[float, ...]
    face: str | None = None

    @classmethod
    def at_rest(cls, joints: Sequence[JointSpec]) -> RobotState:
        """Every joint still at zero, or at its nearest limit when zero is outside its range."""
        positions = tuple(min(max(0.0, spec.lower), spec.upper) for spec in joints)
        zeros = tuple(0.0 for _ in joints)
        return cls(0.0, tuple(spec.name for spec in joints), positions, zeros, zeros)

    def position(self, name: str) -> float:
        return self.positions[self.names.index(name)]

    def after(self, command: JointCommand) -> RobotState:
        """This state with the command's joints set; joints the command leaves out keep their values."""
        index = {name: i for i, name in enumerate(self.names)}
        positions, velocities, accelerations = (
            list(self.positions),
            list(self.velocities),
            list(self.accelerations),
        )
        for k, name in enumerate(command.names):
            i = index[name]
            positions[i] = command.positions[k]
            velocities[i] = command.velocities[k] if command.velocities else 0.0
            accelerations[i] = command.accelerations[k] if command.accelerations else 0.0
        return replace(
            self,
            t=command.t,
            positions=tuple(positions),
            velocities=tuple(velocities),
            accelerations=tuple(accelerations),
        )


@runtime_checkable
class RobotDriver(Protocol):
    """Where joint commands and faces go. `send` never blocks the control loop."""

    guard: LimitGuard

    def send(self, command: JointCommand) -> None:
        """Forward a joint command, clamped to the limits (or dropped when it cannot be made safe)."""
        ...

    def show_face(self, face: FaceCommand) -> None: ...

    def state(self) -> RobotState:
        """The robot's last known state: what it was last commanded (the sim follows exactly)."""
        ...

    def close(self) -> None: ...


class Driver:
    """Base of every driver: the limit check, the robot's state, then the backend's `_forward`.

    Subclasses override `_forward`, `_show` and `_close`; they only ever see checked commands.
    """

    def __init__(self, joints: Sequence[JointSpec], on_violation: ViolationCallback | None = None) -> None:
        self.joints = tuple(joints)
        self.guard = LimitGuard(self.joints, on_violation)
        self._state = RobotState.at_rest(self.joints)
        self._closed = False

    def send(self, command: JointCommand) -> None:
        self._require_open()
        safe = self.guard.check(command)
        if safe is None:
            return
        self._state = self._state.after(safe)
        self._forward(safe)

    def show_face(self, face: FaceCommand) -> None:
        self._require_open()
        safe = self.guard.check_face(face)
        if safe is None:
            return
        self._state = replace(self._state, face=safe.face)
        self._show(safe)

    def state(self) -> RobotState:
        return self._state

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self._close()

    def __enter__(self) -> Driver:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, error: BaseException | None, trace: TracebackType | None
    ) -> None:
        self.close()

    def _require_open(self) -> None:
        if self._closed:
            raise RuntimeError(f"{type(self).__name__} is closed")

    def _forward(self, command: JointCommand) -> None:
        """Send a checked command to the robot (the base keeps only the state)."""

    def _show(self, face: FaceCommand) -> None:
        """Show a face on the robot's screen (the base keeps only the state)."""

    def _close(self) -> None:
        """Release the backend's files, sockets or threads."""
