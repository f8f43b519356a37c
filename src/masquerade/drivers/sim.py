"""The kinematic simulator: an in-process robot whose joints are exactly where it was told.

There are no dynamics to simulate: every command reaching it has passed the limit check, so a
perfect position-controlled robot would be exactly there. `state()` is what a viewer or a test
reads; `trace` keeps every state when asked for.
"""

from __future__ import annotations

from collections.abc import Sequence

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers.base import Driver, RobotState
from masquerade.drivers.safety import ViolationCallback


class SimDriver(Driver):
    def __init__(
        self,
        joints: Sequence[JointSpec],
        on_violation: ViolationCallback | None = None,
        keep_trace: bool = False,
    ) -> None:
        super().__init__(joints, on_violation)
        self.trace: list[RobotState] | None = [] if keep_trace else None

    def _forward(self, command: JointCommand) -> None:
        if self.trace is not None:
            self.trace.append(self.state())

    def _show(self, face: FaceCommand) -> None:
        if self.trace is not None:
            self.trace.append(self.state())
