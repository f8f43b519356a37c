"""The JSON messages of the stream and record drivers (format `masquerade.drivers/1`).

One message per WebSocket text frame (stream) or per line (record, JSONL); each is an object
whose `type` says which:

- `hello`: first message; the format and the robot's joints with their limits (rad, s).
- `joints`: a joint command, already inside the limits: time `t` (s, the runtime's clock), joint
  `names`, `positions` (rad), `velocities` (rad/s) and `accelerations` (rad/s²) in that order
  (velocities and accelerations may be empty when unknown).
- `face`: the face shown from time `t` on: vocabulary name `face`, its `emoji`, and on the stream
  the drawn face as a standalone SVG document in `svg` (record lines leave it out).

`masquerade schema drivers` prints the JSON Schema.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, RootModel

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec

FORMAT: Literal["masquerade.drivers/1"] = "masquerade.drivers/1"


class _Message(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class JointLimits(_Message):
    """One joint and its limits: position (rad), velocity (rad/s), acceleration, jerk."""

    name: str
    lower: float = Field(description="Lowest position, rad.")
    upper: float = Field(description="Highest position, rad.")
    max_velocity: float = Field(gt=0, description="rad/s")
    max_acceleration: float = Field(gt=0, description="rad/s²")
    max_jerk: float = Field(gt=0, description="rad/s³")

    @classmethod
    def of(cls, spec: JointSpec) -> JointLimits:
        return cls(
            name=spec.name,
            lower=spec.lower,
            upper=spec.upper,
            max_velocity=spec.max_velocity,
            max_acceleration=spec.max_acceleration,
            max_jerk=spec.max_jerk,
        )

    def spec(self) -> JointSpec:
        return JointSpec(
            self.name, self.lower, self.upper, self.max_velocity, self.max_acceleration, self.max_jerk
        )


class HelloMessage(_Message):
    type: Literal["hello"] = "hello"
    format: Literal["masquerade.drivers/1"] = FORMAT
    joints: tuple[JointLimits, ...]


class JointsMessage(_Message):
    type: Literal["joints"] = "joints"
    t: float = Field(description="Command time, s, on the runtime's clock.")
    names: tuple[str, ...] = Field(description="Joint names; the lists below follow this order.")
    positions: tuple[float, ...] = Field(description="rad, inside [lower, upper]")
    velocities: tuple[float, ...] = Field(default=(), description="rad/s; empty when unknown")
    accelerations: tuple[float, ...] = Field(default=(), description="rad/s²; empty when unknown")

    @classmethod
    def of(cls, command: JointCommand) -> JointsMessage:
        return cls(
            t=command.t,
            names=command.names,
            positions=command.positions,
            velocities=command.velocities,
            accelerations=command.accelerations,
        )

    def command(self) -> JointCommand:
        return JointCommand(self.t, self.names, self.positions, self.velocities, self.accelerations)


class FaceMessage(_Message):
    type: Literal["face"] = "face"
    t: float = Field(description="Shown from this time on, s.")
    face: str = Field(description="The facial expression's vocabulary name.")
    emoji: str
    svg: str | None = Field(default=None, description="The drawn face, a standalone SVG document.")

    def command(self) -> FaceCommand:
        return FaceCommand(self.t, self.face, self.emoji)


class DriverMessage(
    RootModel[Annotated[HelloMessage | JointsMessage | FaceMessage, Field(discriminator="type")]]
):
    """Any message of the stream and record drivers, told apart by `type`."""


def encode(message: HelloMessage | JointsMessage | FaceMessage) -> str:
    """One compact JSON line (no newline); unset optional fields are left out."""
    return message.model_dump_json(exclude_none=True)


def decode(text: str | bytes) -> HelloMessage | JointsMessage | FaceMessage:
    """Parse one message; raises pydantic.ValidationError naming the field when it is not valid."""
    return DriverMessage.model_validate_json(text).root
