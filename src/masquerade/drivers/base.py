"""The `RobotDriver` protocol and the base every driver builds on: limits checked in one place."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from types import TracebackType
from typing import Protocol, runtime_checkable

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers.safety import Clock, LimitGuard, ViolationCallback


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
    def at_rest(cls, joints: Sequence[JointSpec], pose: Sequence[float] | None = None) -> RobotState:
        """Every joint still at `pose` (default: zero, or its nearest limit when zero is outside its range)."""
        if pose is None:
            pose = [min(max(0.0, spec.lower), spec.upper) for spec in joints]
        zeros = tuple(0.0 for _ in joints)
        return cls(0.0, tuple(spec.name for spec in joints), tuple(float(p) for p in pose), zeros, zeros)

    def at_standstill(self) -> RobotState:
        """This state holding still: where a position-controlled robot stays when commands stop."""
        zeros = tuple(0.0 for _ in self.names)
        return replace(self, velocities=zeros, accelerations=zeros)

    def position(self, name: str) -> float:
        return self.positions[self.names.index(name)]

    def after(self, command: JointCommand) -> RobotState:
        """This state with the command's joints set; joints the command leaves out keep their values."""
        if command.names == self.names:  # every joint, in order: what a driver is sent each tick
            zeros = (0.0,) * len(self.names)
            return RobotState(
                command.t,
                self.names,
                tuple(command.positions),
                tuple(command.velocities) or zeros,
                tuple(command.accelerations) or zeros,
                self.face,
            )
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
        """Forward a joint command, or the limit-respecting move toward it, or nothing (see `LimitGuard`)."""
        ...

    def show_face(self, face: FaceCommand) -> None: ...

    def state(self) -> RobotState:
        """The robot's last known state: what it was last commanded (the sim follows exactly), at a
        standstill once a real robot has had no command for a while (`LimitGuard.holding`)."""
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

    def measure(self) -> tuple[float, ...] | None:
        """Where the robot stands now, read from the robot itself (raises ValueError when it cannot
        be read, or stands outside its limits); None: this backend cannot read its robot, which is
        taken to stand at its rest pose (docs/safety.md)."""
        return None

    def start(self, pose: Sequence[float] | None, clock: Clock | None) -> None:
        """Before the first command: where the robot is (measured, or its rest pose), and the wall
        clock a real robot is judged on (None: the commands' own time, for the simulator)."""
        self._state = RobotState.at_rest(self.joints, pose)
        self.guard = LimitGuard(
            self.joints, self.guard.on_violation, clock=clock, start=self._state.positions
        )

    def send(self, command: JointCommand) -> None:
        self._require_open()
        safe = self.guard.check(command)
        if safe is None:
            self._refused(command)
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
        return self._state.at_standstill() if self.guard.holding() else self._state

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

    def _refused(self, command: JointCommand) -> None:
        """The guard refused a command: the robot keeps its last one (a backend whose robot would
        keep moving on a velocity command stops it here)."""

    def _show(self, face: FaceCommand) -> None:
        """Show a face on the robot's screen (the base keeps only the state)."""

    def _close(self) -> None:
        """Release the backend's files, sockets or threads."""
