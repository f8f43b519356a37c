"""The recorder: every checked joint command and face, one JSON message a line (JSONL).

Line format (`masquerade.drivers/1`, see `masquerade.drivers.messages`): the first line is
`{"type":"hello","format":"masquerade.drivers/1","joints":[{"name":...,"lower":...,...}]}`,
then one line per command in the order sent:
`{"type":"joints","t":0.01,"names":[...],"positions":[...],"velocities":[...],"accelerations":[...]}`
or `{"type":"face","t":0.0,"face":"smile","emoji":"😊"}`. Values are radians and seconds.
`read_recording` reads a file back into the same commands.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from pydantic import ValidationError

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers.base import Driver
from masquerade.drivers.messages import FaceMessage, HelloMessage, JointLimits, JointsMessage, decode, encode
from masquerade.drivers.safety import ViolationCallback
from masquerade.io import InputError, format_validation_error, jsonl_lines, open_output, write_line


class RecordDriver(Driver):
    def __init__(
        self, path: Path | str, joints: Sequence[JointSpec], on_violation: ViolationCallback | None = None
    ) -> None:
        super().__init__(joints, on_violation)
        self.path = Path(path)
        self._file: IO[str] = open_output(self.path)
        self._write(encode(HelloMessage(joints=tuple(JointLimits.of(spec) for spec in self.joints))))

    def _write(self, line: str) -> None:
        write_line(self._file, line)

    def _forward(self, command: JointCommand) -> None:
        self._write(encode(JointsMessage.of(command)))

    def _show(self, face: FaceCommand) -> None:
        self._write(encode(FaceMessage(t=face.t, face=face.face, emoji=face.emoji)))

    def _close(self) -> None:
        self._file.close()


@dataclass(frozen=True, slots=True)
class Recording:
    """A recorded session: the robot's joints and the commands and faces in the order sent."""

    joints: tuple[JointSpec, ...]
    commands: tuple[JointCommand | FaceCommand, ...]

    @property
    def joint_commands(self) -> tuple[JointCommand, ...]:
        return tuple(c for c in self.commands if isinstance(c, JointCommand))

    @property
    def faces(self) -> tuple[FaceCommand, ...]:
        return tuple(c for c in self.commands if isinstance(c, FaceCommand))


def read_recording(path: Path | str) -> Recording:
    """Read a record driver's file; a bad line is an `InputError` naming the file, line and field."""
    path = Path(path)
    joints: tuple[JointSpec, ...] | None = None
    commands: list[JointCommand | FaceCommand] = []
    for where, line in jsonl_lines(path):
        try:
            message = decode(line)
        except ValidationError as error:
            raise InputError(format_validation_error(error, where)) from None
        if isinstance(message, HelloMessage):
            if joints is not None:
                raise InputError(f"{where}: a second hello line")
            joints = tuple(limits.spec() for limits in message.joints)
        elif joints is None:
            raise InputError(f"{where}: the first line must be the hello line")
        else:
            commands.append(message.command())
    if joints is None:
        raise InputError(f"{path}: empty recording, no hello line")
    return Recording(joints, tuple(commands))
