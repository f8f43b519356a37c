"""Turn-taking: the refined curiosity of section III-E and the person of interest.

The paper refines each person's curiosity Φ(p) by how long they have (or have not) had the
robot's attention:

    Φʳ(p) = min(Φ(p) / ε_d(Φ(p))^t_in, φ_max)   for the person interacting, p_in
    Φʳ(p) = min(Φ(p) · ε_i^t_nn,       φ_max)   for everyone else

and the person of interest is argmax Φʳ. Two readings are ours and are documented here:

* ε_d. The text says the decrease rate "slows down for users expressing strong interest"; the
  commented-out formula (ε_s below φ_s, ε_l above, with ε_s < ε_l) says the opposite. We follow
  the text: a person with Φ ≥ φ_s loses attention at the slow rate, others at the fast rate.
* t_in, t_nn. Taken literally as the time since the last switch, both restart at zero when
  attention moves, so the previous person's score jumps back to its raw value and attention flips
  straight back. We integrate instead: each person carries a log-multiplier that falls by
  ln ε_d(Φ) per second while they interact and rises by ln ε_i per second while they do not. Within
  one stretch that starts from a neutral multiplier this is exactly the paper's formula.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from masquerade.vocabulary import Guest


@dataclass(frozen=True, slots=True)
class TurnTakingConfig:
    """Parameters of the refined curiosity (rates are per second).

    increase_rate     ε_i > 1: growth of a waiting person's score.
    slow_decrease     ε_d for a strongly interested person (Φ ≥ strong_interest): attention lasts.
    fast_decrease     ε_d for a mildly interested person: attention moves on sooner.
    strong_interest   φ_s, the curiosity above which the slow rate applies.
    max_curiosity     φ_max, the cap of the refined score.
    min_multiplier    floor of the multiplier, so nobody is ignored for ever.
    switch_margin     a challenger must beat the current person's refined score by this ratio
                      (beyond the paper: no ping-pong between two equal scores).
    min_turn          seconds a person of interest keeps attention while present ...
    interrupt_ratio   ... unless a challenger beats them by this ratio: someone who starts waving
                      is answered at once (the paper's limitation: slow reaction in groups).
    memory            seconds a person's multiplier is kept after they vanish, so a re-entry
                      within this time does not start afresh.
    """

    increase_rate: float = 1.03
    slow_decrease: float = 1.02
    fast_decrease: float = 1.06
    strong_interest: float = 1.0
    max_curiosity: float = 3.0
    min_multiplier: float = 0.05
    switch_margin: float = 1.05
    min_turn: float = 4.0
    interrupt_ratio: float = 1.5
    memory: float = 10.0

    def decrease_rate(self, curiosity: float) -> float:
        """ε_d(Φ): slower for strong interest (the text's reading, see the module docstring)."""
        return self.slow_decrease if curiosity >= self.strong_interest else self.fast_decrease


@dataclass(slots=True)
class _Track:
    log_multiplier: float = 0.0
    refined: float = 0.0
    last_seen: float = 0.0


class TurnTaking:
    """Keeps each person's refined curiosity over time and picks the person of interest."""

    def __init__(self, config: TurnTakingConfig | None = None) -> None:
        self.config = config or TurnTakingConfig()
        self._tracks: dict[str, _Track] = {}
        self._t: float | None = None
        self._log_increase = math.log(self.config.increase_rate)
        self._log_floor = math.log(self.config.min_multiplier)
        self.person_of_interest: str | None = None
        self._turn_start = 0.0

    def update(self, t: float, guests: Sequence[Guest]) -> str | None:
        """Advance to time t with the guests seen now; returns the person of interest's id (or None)."""
        config = self.config
        dt = 0.0 if self._t is None else max(0.0, t - self._t)
        self._t = t
        current = self.person_of_interest
        best_id: str | None = None
        best = -math.inf
        current_score = -math.inf
        tracks = self._tracks
        memory, cap = config.memory, config.max_curiosity
        log_floor, log_increase = self._log_floor, self._log_increase
        for guest in guests:
            guest_id = guest.id
            track = tracks.get(guest_id)
            if track is None:
                track = tracks[guest_id] = _Track()
            elif t - track.last_seen > memory:
                track.log_multiplier = 0.0
            track.last_seen = t
            curiosity = max(guest.curiosity, 0.0)
            log_multiplier = track.log_multiplier
            if guest_id == current:
                log_multiplier -= dt * math.log(config.decrease_rate(curiosity))
            else:
                log_multiplier += dt * log_increase
            if curiosity > 0.0:
                log_multiplier = min(log_multiplier, max(math.log(cap / curiosity), log_floor))
            log_multiplier = track.log_multiplier = max(log_multiplier, log_floor)
            refined = track.refined = min(curiosity * math.exp(log_multiplier), cap)
            if guest_id == current:
                current_score = refined
            if refined > best:
                best, best_id = refined, guest_id
        if current_score > -math.inf:
            held = t - self._turn_start < config.min_turn
            needed = config.interrupt_ratio if held else config.switch_margin
            if best < current_score * needed:
                best_id = current
        if best_id != current:
            self._turn_start = t
        self.person_of_interest = best_id
        if len(tracks) > len(guests):
            self._forget(t)
        return best_id

    def refined(self, guest_id: str) -> float:
        """The last refined curiosity Φʳ of a person (0 for someone never seen)."""
        track = self._tracks.get(guest_id)
        return track.refined if track else 0.0

    def _forget(self, t: float) -> None:
        expired = [gid for gid, track in self._tracks.items() if t - track.last_seen > self.config.memory]
        for gid in expired:
            del self._tracks[gid]
