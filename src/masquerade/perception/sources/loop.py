"""`loop:SPEC`: play a finite source again and again (the demo's café never closes)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from masquerade.io import InputError
from masquerade.perception.skeleton import Frame, Skeleton
from masquerade.perception.sources import PoseSource, open_source


class LoopingSource:
    """Reopens the inner source at each end; frames keep the outer time and ids get the round number,
    so the tracker sees new visitors, not the same ones jumping back to the door."""

    blocking = False  # its inner source has an end: a scenario or a replay

    def __init__(self, opener: Callable[[], PoseSource]) -> None:
        self._opener = opener
        self._inner = opener()
        if self._inner.duration is None:
            raise InputError("loop: needs a source with an end (a scenario or a replay), not a live one")
        self.frame_rate = self._inner.frame_rate
        self.duration: float | None = None
        self._offset = 0.0
        self._round = 0

    def read(self, t: float) -> Frame | None:
        inner_duration = self._inner.duration or 0.0
        if t - self._offset >= inner_duration:
            self._inner.close()
            self._inner = self._opener()
            self._offset += inner_duration
            self._round += 1
        frame = self._inner.read(t - self._offset)
        if frame is None:
            return None
        skeletons = tuple(
            Skeleton(f"{self._round}.{s.id}" if s.id is not None and self._round else s.id, s.keypoints)
            for s in frame.skeletons
        )
        return Frame(t, skeletons)

    def close(self) -> None:
        self._inner.close()


def open_loop(argument: str, **options: Any) -> LoopingSource:
    if not argument:
        raise InputError("loop needs a source to repeat, e.g. loop:sim:cafe")
    return LoopingSource(lambda: open_source(argument, **options))
