"""`replay:FILE`: a skeleton recording (JSONL) or a BVH clip played back on the runtime's clock."""

from __future__ import annotations

import bisect
import statistics
from collections.abc import Sequence
from pathlib import Path

from masquerade.bvh import read_bvh
from masquerade.io import InputError
from masquerade.perception.formats.bvh import place_bvh
from masquerade.perception.formats.jsonl import read_recording
from masquerade.perception.skeleton import Frame


class ReplaySource:
    """Frames of a finished recording; its first frame is at t = 0."""

    blocking = False

    def __init__(self, frames: Sequence[Frame], frame_rate: float | None = None) -> None:
        if not frames:
            raise InputError("nothing to replay: the recording has no frames")
        start = frames[0].t
        self._frames = [Frame(f.t - start, f.skeletons) for f in frames]
        self._times = [f.t for f in self._frames]
        if frame_rate is None:
            steps = [b - a for a, b in zip(self._times, self._times[1:], strict=False) if b > a]
            frame_rate = 1.0 / statistics.median(steps) if steps else 30.0
        self.frame_rate = frame_rate
        self.duration: float | None = self._times[-1] + 1.0 / frame_rate
        self._next = 0  # index of the first frame not yet returned

    def read(self, t: float) -> Frame | None:
        index = bisect.bisect_right(self._times, t + 1e-6) - 1
        if index < self._next:
            return None
        self._next = index + 1
        return self._frames[index]

    def close(self) -> None:
        self._frames = []
        self._times = []


def open_replay(
    argument: str, *, distance: float = 2.0, heading: float = 0.0, facing: float = 0.0, **_: object
) -> ReplaySource:
    """A `.jsonl` recording, or a `.bvh` clip placed `distance` m ahead at `heading`/`facing` (rad)."""
    if not argument:
        raise InputError("replay needs a file: replay:FILE.jsonl or replay:FILE.bvh")
    path = Path(argument)
    if path.suffix.lower() == ".bvh":
        clip = read_bvh(path)
        frames = place_bvh(clip, distance=distance, heading=heading, facing=facing, person_id=path.stem)
        return ReplaySource(frames, clip.frame_rate)
    if path.suffix.lower() in (".jsonl", ".json"):
        return ReplaySource(read_recording(path))
    raise InputError(f"{path}: cannot replay {path.suffix or 'a file without suffix'}; use .jsonl or .bvh")


__all__ = ["ReplaySource", "open_replay"]
