"""The actions stage: a decision in, the motion and the face it calls for out.

`Actions.apply` chooses the yaw variant nearest the person, whether the motion starts again, and
whether the face changes; the player then gives the joint command of every control tick. What
happened comes back as an `Outcome` for the runtime to send and publish: the stage knows neither
the driver nor the event bus.
"""

from __future__ import annotations

from dataclasses import dataclass

from masquerade.actions.commands import FaceCommand
from masquerade.actions.faces import face_command
from masquerade.actions.library import ActionLibrary
from masquerade.actions.player import ActionPlayer
from masquerade.behavior.engine import Decision
from masquerade.errors import PlanningError

# an unchanged motion is aimed again only when the person has moved by this many yaw variants (40°):
# re-aiming at every small step would replay the motion from its start
REAIM_VARIANTS = 2


@dataclass(frozen=True, slots=True)
class MotionStart:
    """A transition planned to begin at `t`, from `previous` (or rest) to yaw variant `yaw` of `motion`."""

    t: float
    previous: str
    motion: str
    duration: float
    yaw: int


@dataclass(frozen=True, slots=True)
class Outcome:
    """What one call changed: a motion started (or why it could not be), a face to show."""

    motion: MotionStart | None = None
    problem: str | None = None
    face: FaceCommand | None = None


class Actions:
    """Plays decisions on one robot: the player, and the face shown now."""

    def __init__(self, library: ActionLibrary, control_rate: float = 100.0) -> None:
        self.library = library
        self.control_rate = control_rate
        self.player = ActionPlayer(library, control_rate)
        self.face: str | None = None

    def apply(self, t: float, decision: Decision) -> Outcome:
        """A new state, the first decision, a new person of interest, or a person who moved far
        enough starts the motion (again); the face changes whenever it differs."""
        restart = (
            decision.changed
            or decision.trigger in ("initial", "person")
            or self._off_target(decision.heading)
        )
        started = self.play(t, decision.state.motion, decision.heading) if restart else Outcome()
        return Outcome(started.motion, started.problem, self.show(t, decision.state.face))

    def play(self, t: float, motion: str, heading: float) -> Outcome:
        """Start `motion` aimed at `heading` at the next tick: the command for t has already been sent.
        If no transition can be planned, the motion that plays goes on."""
        start = t + 1.0 / self.control_rate
        previous = self.player.current_motion or "rest"
        yaw = self.library.nearest_variant(heading)
        try:
            duration = self.player.play(start, motion, yaw)
        except PlanningError as error:
            return Outcome(problem=f"{previous} → {motion} not played: {error}")
        return Outcome(MotionStart(start, previous, motion, duration, yaw))

    def show(self, t: float, face: str) -> FaceCommand | None:
        """The command showing `face`, or None when it is already shown."""
        if face == self.face:
            return None
        self.face = face
        return face_command(t, face)

    def rest(self, t: float) -> float:
        """Go to the rest pose from the next tick; returns how long it takes (s)."""
        return self.player.rest(t + 1.0 / self.control_rate)

    def _off_target(self, heading: float) -> bool:
        current = self.player.yaw_index
        return current is None or abs(self.library.nearest_variant(heading) - current) >= REAIM_VARIANTS
