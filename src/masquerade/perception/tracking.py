"""The guest base: who is who across frames.

A source's own track ids are used when it has them (ZED, the simulator, recordings); otherwise the
people of a frame are assigned to the known ones by position with scipy's `linear_sum_assignment`.
A person unseen for `remove_after` (0.5 s, as in the paper) leaves the guest base, but is kept aside
for `reentry_seconds`: someone who reappears near where they vanished gets their old id back, the
feature body-tracking users ask for most (a source gives a returning person a fresh id).

A detection without a source id (a camera through MediaPipe) joins the guest base only once it has
been seen for `confirm_seconds`: a flash of a ghost in the furniture never becomes a person.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from masquerade.perception.config import PerceptionConfig
from masquerade.perception.skeleton import Point, Skeleton

_FAR = 1e9  # cost of a forbidden pairing


@dataclass(slots=True)
class _Person:
    id: str
    position: Point
    first_seen: float
    last_seen: float
    skeleton: Skeleton  # last seen: its height tells a returning person from someone else at the same door
    confirmed: bool = True


@dataclass(frozen=True, slots=True)
class Tracked:
    """One person in the guest base after a frame: this frame's skeleton, or None when unseen."""

    id: str
    skeleton: Skeleton | None
    position: Point
    first_seen: float
    last_seen: float


def _top(skeleton: Skeleton) -> float:
    return max(p[2] for p in skeleton.keypoints.values())


def _pair(
    rows: Sequence[Point],
    columns: Sequence[Point],
    gate: float,
    heights: tuple[Sequence[float], Sequence[float]] | None = None,
    height_gate: float = math.inf,
) -> list[tuple[int, int]]:
    """Minimum-total-distance pairs (row, column) on the floor plane, none farther apart than gate
    (nor differing in height by more than height_gate, when heights are given)."""
    if not rows or not columns:
        return []
    if len(rows) == 1 or len(columns) == 1:
        return _pair_one(rows, columns, gate, heights, height_gate)
    a = np.array([(p[0], p[1]) for p in rows])
    b = np.array([(p[0], p[1]) for p in columns])
    cost = np.hypot(a[:, None, 0] - b[None, :, 0], a[:, None, 1] - b[None, :, 1])
    cost[~(cost <= gate)] = _FAR
    if heights is not None:
        cost[np.abs(np.subtract.outer(np.asarray(heights[0]), np.asarray(heights[1]))) > height_gate] = _FAR
    r, c = linear_sum_assignment(cost)
    pairs = zip(r.tolist(), c.tolist(), cost[r, c].tolist(), strict=True)  # Python numbers: no numpy scalars
    return [(i, j) for i, j, pair_cost in pairs if pair_cost < _FAR]


def _pair_one(
    rows: Sequence[Point],
    columns: Sequence[Point],
    gate: float,
    heights: tuple[Sequence[float], Sequence[float]] | None,
    height_gate: float,
) -> list[tuple[int, int]]:
    """The optimal assignment when one side has a single element: the nearest admissible pair."""
    best, best_cost = None, gate
    for i, a in enumerate(rows):
        for j, b in enumerate(columns):
            cost = math.hypot(a[0] - b[0], a[1] - b[1])
            if cost <= best_cost and (heights is None or abs(heights[0][i] - heights[1][j]) <= height_gate):
                best, best_cost = (i, j), cost
    return [best] if best is not None else []


class Tracker:
    """Stable ids for the people of successive frames; time comes from the frames."""

    def __init__(self, config: PerceptionConfig | None = None) -> None:
        self._config = config or PerceptionConfig()
        self.reset()

    def reset(self) -> None:
        """Forget everyone (a new session, or a replay that starts over)."""
        self._active: dict[str, _Person] = {}
        self._lost: dict[str, _Person] = {}
        self._by_source: dict[str, str] = {}  # source id → our id
        self._counter = itertools.count(1)
        self._last_t = -math.inf

    def update(self, t: float, skeletons: Sequence[Skeleton]) -> tuple[list[Tracked], list[str]]:
        """Assign this frame's skeletons; returns everyone in the guest base and the ids just removed."""
        if t < self._last_t:
            self.reset()  # time went back: a replay looped; nobody carries over
        self._last_t = t
        self._forget_lost(t)
        seen: dict[str, tuple[Skeleton, Point]] = {}
        anonymous: list[tuple[Skeleton, Point]] = []
        fresh_sources: list[tuple[Skeleton, Point]] = []
        for skeleton in skeletons:
            anchor = skeleton.anchor()
            if anchor is None:
                continue
            known = self._by_source.get(skeleton.id) if skeleton.id is not None else None
            if known is not None and known not in seen and (known in self._active or known in self._lost):
                seen[known] = (skeleton, anchor)
            elif skeleton.id is not None and skeleton.id not in self._by_source:
                fresh_sources.append((skeleton, anchor))
            else:
                anonymous.append((skeleton, anchor))

        # People without a usable source id: match to the guests not yet seen in this frame.
        candidates = [p for p in self._active.values() if p.id not in seen]
        unmatched = set(range(len(anonymous)))
        for i, j in _pair(
            [a for _, a in anonymous], [p.position for p in candidates], self._config.match_distance
        ):
            seen[candidates[j].id] = anonymous[i]
            unmatched.discard(i)
        newcomers = fresh_sources + [anonymous[i] for i in sorted(unmatched)]

        # Newcomers: someone who left recently near here, or a new person.
        lost = [p for p in self._lost.values() if p.id not in seen]
        returning = (
            _pair(
                [a for _, a in newcomers],
                [p.position for p in lost],
                self._config.reentry_distance,
                ([_top(s) for s, _ in newcomers], [_top(p.skeleton) for p in lost]),
                self._config.reentry_height,
            )
            if newcomers and lost
            else []
        )
        back = {i: lost[j].id for i, j in returning}
        for i, (skeleton, anchor) in enumerate(newcomers):
            person_id = back.get(i) or self._new_id(skeleton.id)
            if skeleton.id is not None:
                self._by_source[skeleton.id] = person_id
            seen[person_id] = (skeleton, anchor)

        for person_id, (skeleton, anchor) in seen.items():
            person = self._active.get(person_id) or self._lost.pop(person_id, None)
            if person is None:
                person = _Person(person_id, anchor, t, t, skeleton, confirmed=skeleton.id is not None)
            person.position, person.last_seen, person.skeleton = anchor, t, skeleton
            self._active[person_id] = person
        return self._result(t, seen)

    def _result(self, t: float, seen: dict[str, tuple[Skeleton, Point]]) -> tuple[list[Tracked], list[str]]:
        removed = []
        for person_id, person in list(self._active.items()):
            if t - person.last_seen > self._config.remove_after:
                del self._active[person_id]
                if person.confirmed:  # a detection never confirmed was nobody: nothing to remember
                    self._lost[person_id] = person
                    removed.append(person_id)
            elif not person.confirmed and t - person.first_seen >= self._config.confirm_seconds:
                person.confirmed = True
        tracked = [
            Tracked(p.id, seen[p.id][0] if p.id in seen else None, p.position, p.first_seen, p.last_seen)
            for p in self._active.values()
            if p.confirmed
        ]
        return tracked, removed

    def _forget_lost(self, t: float) -> None:
        """Past `reentry_seconds`, a person who left is gone for good (and so are their source ids)."""
        expired = [pid for pid, p in self._lost.items() if t - p.last_seen > self._config.reentry_seconds]
        for person_id in expired:
            del self._lost[person_id]
        if expired:
            gone = set(expired)
            self._by_source = {s: pid for s, pid in self._by_source.items() if pid not in gone}

    def _new_id(self, source_id: str | None) -> str:
        if source_id is not None and source_id not in self._active and source_id not in self._lost:
            return source_id
        while True:
            candidate = f"p{next(self._counter)}"
            if candidate not in self._active and candidate not in self._lost:
                return candidate
