"""The actions stage: a decision in, the motion and the face it calls for out.

`Actions.apply` chooses the yaw variant nearest the person, whether the motion starts again, and
whether the face changes; the player then gives the joint command of every control tick. A motion
starts on the next tick when a few search steps find a way there clear of the body (nearly always);
a longer search (0.1–0.4 s on a humanoid whose every direct way touches) would hold the loop, so it
gets the loop's spare time (`search`) and the motion starts `plan_lead` later. The steps are
counted, not timed, and the result does not depend on how the search was sliced: a simulation is
exact. What happened comes back as an `Outcome` for the runtime to send and publish: the stage
knows neither the driver nor the event bus.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from masquerade.actions.commands import FaceCommand
from masquerade.actions.faces import face_command
from masquerade.actions.library import ActionLibrary
from masquerade.actions.player import ActionPlayer
from masquerade.actions.transitions import Planning, State
from masquerade.behavior.engine import Decision
from masquerade.errors import PlanningError

# an unchanged motion is aimed again only when the person has moved by this many yaw variants (40°):
# re-aiming at every small step would replay the motion from its start
REAIM_VARIANTS = 2
# search steps (collision queries) a motion's way gets at once, to start on the next tick: the direct
# way and a first detour (on a humanoid with meshes, up to about 40 ms); a longer search goes on in
# the control loop's spare time and the motion starts `plan_lead` later
AT_ONCE = 64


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


@dataclass(frozen=True, slots=True)
class _Pending:
    """A motion chosen to start at `t`, its way being searched for."""

    t: float
    motion: str
    yaw: int
    planning: Planning


class Actions:
    """Plays decisions on one robot: the player, the motion due next, and the face shown now."""

    def __init__(self, library: ActionLibrary, control_rate: float = 100.0, plan_lead: float = 0.3) -> None:
        self.library = library
        self.control_rate = control_rate
        self.plan_lead = plan_lead
        self.player = ActionPlayer(library, control_rate)
        self.face: str | None = None
        self._pending: _Pending | None = None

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
        """Start `motion` aimed at `heading` at the next tick (the command for t has already been
        sent) when `AT_ONCE` search steps find its way; else on the first tick `plan_lead` after t,
        the search going on meanwhile (`search`) and the motion starting when `due`. A later choice
        replaces a motion not yet started. No way clear of the body: what plays goes on."""
        start = t + 1.0 / self.control_rate
        yaw = self.library.nearest_variant(heading)
        self._pending = None
        now = self._searched_from(start, motion, yaw)
        if now.planning.found_within(AT_ONCE) or self.plan_lead <= 0.0:
            return self._start(now)
        later = max(math.ceil((t + self.plan_lead) * self.control_rate - 1e-6) / self.control_rate, start)
        self._pending = self._searched_from(later, motion, yaw)
        return Outcome()

    def _searched_from(self, t: float, motion: str, yaw: int) -> _Pending:
        """`motion` to start at t, its way searched for from the command the player has for t."""
        return _Pending(t, motion, yaw, self.player.planning(t, motion, yaw))

    def due(self, t: float) -> Outcome:
        """Before the command for t: the motion chosen to start at t starts (its search finished now
        if it is not yet), as `play` says."""
        pending = self._pending
        if pending is None or t < pending.t - 1e-9:
            return Outcome()
        self._pending = None
        return self._start(pending)

    def _start(self, pending: _Pending) -> Outcome:
        previous = self.player.current_motion or "rest"
        try:
            duration = self.player.start(pending.t, pending.motion, pending.yaw, pending.planning.finish())
        except PlanningError as error:
            return Outcome(problem=f"{previous} → {pending.motion} not played: {error}")
        return Outcome(MotionStart(pending.t, previous, pending.motion, duration, pending.yaw))

    def search(self, more: Callable[[], bool]) -> None:
        """Search on for the way of the motion due next while `more()` says the tick has time."""
        if self._pending is not None:
            self._pending.planning.advance(more)

    def show(self, t: float, face: str) -> FaceCommand | None:
        """The command showing `face`, or None when it is already shown."""
        if face == self.face:
            return None
        self.face = face
        return face_command(t, face)

    def rest(self, t: float) -> float:
        """Go to the rest pose from the next tick, dropping the motion due; returns how long it takes (s)."""
        self._pending = None
        return self.player.rest(t + 1.0 / self.control_rate)

    def replan(self, t: float, start: State) -> float:
        """The robot stands at `start`, not where the plan has it: move from there at t (see
        `ActionPlayer.replan`); the motion due is searched for again from the new way."""
        duration = self.player.replan(t, start)
        pending = self._pending
        if pending is not None:
            self._pending = self._searched_from(
                max(pending.t, t + 1.0 / self.control_rate), pending.motion, pending.yaw
            )
        return duration

    def _off_target(self, heading: float) -> bool:
        current = self._pending.yaw if self._pending is not None else self.player.yaw_index
        return current is None or abs(self.library.nearest_variant(heading) - current) >= REAIM_VARIANTS
