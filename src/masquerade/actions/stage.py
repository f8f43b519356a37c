"""The actions stage: a decision in, the motion and the face it calls for out.

`Actions.apply` chooses the yaw variant nearest the person, whether the motion starts again, and
whether the face changes; the player then gives the joint command of every control tick. A motion
starts on the next tick when a few search steps find a way there clear of the body (nearly always);
a longer search (0.1–2 s on a humanoid whose every direct way touches) would hold the loop, so it
gets the loop's spare time (`search`) and the motion starts `plan_lead` later. The steps are
counted, not timed, and the way found does not depend on how the search was sliced: a simulation,
whose searches all finish in the tick they begin, is exact. A search still going when its motion
is due never holds the loop either: the motion playing goes on while it does (`due`). What
happened comes back as an `Outcome` for the runtime to send and publish: the stage knows neither
the driver nor the event bus.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from masquerade.actions.commands import FaceCommand
from masquerade.actions.faces import face_command
from masquerade.actions.library import ActionLibrary
from masquerade.actions.player import ActionPlayer
from masquerade.actions.transitions import Planning, State, Stretch
from masquerade.behavior.engine import Decision
from masquerade.errors import PlanningError

# an unchanged motion is aimed again only when the person has moved by this many yaw variants (40°):
# re-aiming at every small step would replay the motion from its start
REAIM_VARIANTS = 2
# search steps (collision queries) a motion's way gets at once, to start on the next tick: the direct
# way and a first detour (on a humanoid with meshes, up to about 40 ms); a longer search goes on in
# the control loop's spare time and the motion starts `plan_lead` later
AT_ONCE = 64
# searches in all, each given twice the lead of the one before, for a motion whose way was found too
# late to take (`Actions.due`): then it is not played (the rest is searched whole)
LATE_SEARCHES = 3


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
    """What one call changed: a motion started (or why it could not be), the way to rest begun (how
    long it takes from then, s), a face to show."""

    motion: MotionStart | None = None
    problem: str | None = None
    face: FaceCommand | None = None
    rest: float | None = None


@dataclass(frozen=True, slots=True)
class _Pending:
    """A motion (None: the rest pose) chosen to start at `t`, its way being searched for."""

    t: float
    motion: str | None
    yaw: int | None
    planning: Planning
    searches: int = 1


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
        return self._choose(t, motion, self.library.nearest_variant(heading))

    def _choose(self, t: float, motion: str | None, yaw: int | None) -> Outcome:
        """`play` (None: `rest`)."""
        self._pending = None
        now = self._searched_from(t + 1.0 / self.control_rate, motion, yaw)
        if now.planning.found_within(AT_ONCE) or self.plan_lead <= 0.0:
            return self._start(now, now.t)
        self._pending = self._searched_from(self._tick_after(t, self.plan_lead), motion, yaw)
        return Outcome()

    def _tick_after(self, t: float, lead: float) -> float:
        """The first tick `lead` s after t (the next one at least)."""
        return max(
            math.ceil((t + lead) * self.control_rate - 1e-6) / self.control_rate, t + 1.0 / self.control_rate
        )

    def _searched_from(self, t: float, motion: str | None, yaw: int | None) -> _Pending:
        """`motion` (None: the rest pose) to start at t, its way searched for from the command the
        player has for t."""
        if motion is None or yaw is None:
            return _Pending(t, None, None, self.player.resting(t))
        return _Pending(t, motion, yaw, self.player.planning(t, motion, yaw))

    @property
    def waiting(self) -> bool:
        """Whether a motion or the rest is chosen and has not started yet."""
        return self._pending is not None

    def due(self, t: float) -> Outcome:
        """Before the command for t: the motion chosen to start at t starts, as `play` says.

        A search not finished by then goes on in the spare time of the ticks after, the motion
        playing going on meanwhile. A way found late is still taken where the robot has not left it:
        a way that first plays on what plays (`Stretch`), before it leaves it (as from when it was
        due); any way, from a robot held still. Else the motion is searched for again, the lead
        doubled, at most `LATE_SEARCHES` times in all (the rest's last is searched whole: a rest is
        never refused). A way that touches the body is refused as when on time."""
        pending = self._pending
        if pending is None or t < pending.t - 1e-9 or not pending.planning.done:
            return Outcome()
        self._pending = None
        route = pending.planning.finish()
        first = route.legs[0]
        played_on = isinstance(first, Stretch)
        if route.touching is not None or t <= pending.t + (first.duration if played_on else 0.0) + 1e-9:
            return self._start(pending, t)
        if not played_on and self._held(pending.t, t):
            return self._start(replace(pending, t=t), t)
        if pending.searches < LATE_SEARCHES:
            later = self._tick_after(t, self.plan_lead * 2**pending.searches)
            self._pending = replace(
                self._searched_from(later, pending.motion, pending.yaw), searches=pending.searches + 1
            )
            return Outcome()
        if pending.motion is None:  # the rest is never refused: searched whole now
            return self._start(self._searched_from(t, None, None), t)
        searched = f"{pending.searches} searches for a way round the body were too late"
        return Outcome(
            problem=f"{self.player.current_motion or 'rest'} → {pending.motion} not played: {searched}"
        )

    def _held(self, since: float, t: float) -> bool:
        """Whether the robot is commanded to stand still at t where it stood still at `since`: a way
        from there is a way from here."""
        (a, va, aa), (b, vb, ab) = self.player.state(since), self.player.state(t)
        return not (va.any() or aa.any() or vb.any() or ab.any()) and np.array_equal(a, b)

    def _start(self, pending: _Pending, now: float) -> Outcome:
        """Take the way found for `pending` from `pending.t` (at or before `now`); the outcome
        says how long it takes from `now`."""
        if pending.motion is None or pending.yaw is None:
            return Outcome(rest=self.player.rest_on(pending.t, pending.planning.finish()) - (now - pending.t))
        previous = self.player.current_motion or "rest"
        try:
            duration = self.player.start(pending.t, pending.motion, pending.yaw, pending.planning.finish())
        except PlanningError as error:
            return Outcome(problem=f"{previous} → {pending.motion} not played: {error}")
        begun = MotionStart(now, previous, pending.motion, duration - (now - pending.t), pending.yaw)
        return Outcome(begun)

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

    def rest(self, t: float) -> float | None:
        """Go to the rest pose, dropping the motion due: from the next tick when `AT_ONCE` search
        steps find its way, returning how long it takes (s); else as `play` and `due` start a motion,
        returning None (`due`'s outcome then says how long it takes). A rest is never refused: the
        player takes the direct way when none is clear, and a rest whose searches are all late is
        searched whole when the last is."""
        return self._choose(t, None, None).rest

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
