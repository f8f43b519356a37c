"""Biovision hierarchy (BVH) motion capture: any skeleton, read into numpy arrays.

A neutral file format: perception places clips as skeletons (`perception.formats.bvh`) and the
action library retargets them to a robot (`actions.retarget`).

Hand-written on purpose. The PyPI readers either keep a Python object per joint and per keyframe
(bvhio on PyGLM transforms, which also rewrites the rest pose; bvh 0.3, unmaintained since 2017),
so forward kinematics of a few thousand frames is slow, or they fail with a bare exception that does
not name the line of a broken file. The format is small: a brace-nested joint tree and a table of
numbers. Here the tree is parsed once and the kinematics is vectorised over frames with scipy's
`Rotation`, and every error is an `InputError` naming the file and the line.

Conventions: rotation channels are intrinsic Euler angles in degrees, applied in the order they are
listed (`Zrotation Xrotation Yrotation` means R = Rz · Rx · Ry). Position channels, when a joint has
them, are its full local translation and replace OFFSET (this is how MotionBuilder and the Bandai
Namco data write them: their values equal the offsets). Units and axes stay the file's own.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from masquerade.io import InputError

_POSITION_CHANNELS = {"Xposition": 0, "Yposition": 1, "Zposition": 2}
_ROTATION_CHANNELS = {"Xrotation": "X", "Yrotation": "Y", "Zrotation": "Z"}


@dataclass(frozen=True, eq=False)
class BvhClip:
    """One BVH file: the joint tree, the per-frame channel values and their forward kinematics.

    Joints are in file order, so a parent always comes before its children (`parents[0] == -1`).
    `end_sites[j]` is the End Site offset under joint j, or None. `motion` is (frames, channels);
    `channels[j]` lists joint j's channel names and `channel_start[j]` where they begin in a row.
    """

    path: str
    joint_names: tuple[str, ...]
    parents: tuple[int, ...]
    offsets: np.ndarray  # (J, 3)
    channels: tuple[tuple[str, ...], ...]
    channel_start: tuple[int, ...]
    end_sites: tuple[tuple[float, float, float] | None, ...]
    frame_time: float
    motion: np.ndarray = field(repr=False)  # (F, C)

    @property
    def n_frames(self) -> int:
        return int(self.motion.shape[0])

    @property
    def frame_rate(self) -> float:
        return 1.0 / self.frame_time

    @property
    def duration(self) -> float:
        return self.n_frames * self.frame_time

    def index(self, name: str) -> int:
        """The joint's index; KeyError names the joints that exist."""
        try:
            return self.joint_names.index(name)
        except ValueError:
            raise KeyError(
                f"{self.path}: no joint {name!r}; joints are {', '.join(self.joint_names)}"
            ) from None

    def local_transforms(self) -> tuple[np.ndarray, np.ndarray]:
        """Per joint and frame: local rotation (F, J, 3, 3) and local translation (F, J, 3)."""
        frames, joints = self.n_frames, len(self.joint_names)
        rotations = np.broadcast_to(np.eye(3), (frames, joints, 3, 3)).copy()
        translations = np.broadcast_to(self.offsets, (frames, joints, 3)).copy()
        for j, names in enumerate(self.channels):
            start = self.channel_start[j]
            order, angle_columns = "", []
            for k, name in enumerate(names):
                if name in _POSITION_CHANNELS:
                    translations[:, j, _POSITION_CHANNELS[name]] = self.motion[:, start + k]
                else:
                    order += _ROTATION_CHANNELS[name]
                    angle_columns.append(start + k)
            if order:
                angles = self.motion[:, angle_columns]
                rotations[:, j] = Rotation.from_euler(order, angles, degrees=True).as_matrix()
        return rotations, translations

    @cached_property
    def _world(self) -> tuple[np.ndarray, np.ndarray]:
        local_rotations, local_translations = self.local_transforms()
        rotations = np.empty_like(local_rotations)
        positions = np.empty_like(local_translations)
        for j, parent in enumerate(self.parents):
            if parent < 0:
                rotations[:, j] = local_rotations[:, j]
                positions[:, j] = local_translations[:, j]
            else:
                rotations[:, j] = rotations[:, parent] @ local_rotations[:, j]
                positions[:, j] = positions[:, parent] + np.einsum(
                    "fab,fb->fa", rotations[:, parent], local_translations[:, j]
                )
        rotations.flags.writeable = False
        positions.flags.writeable = False
        return rotations, positions

    def world_positions(self) -> np.ndarray:
        """Joint positions (F, J, 3) in the file's units and axes (read-only)."""
        return self._world[1]

    def world_rotations(self) -> np.ndarray:
        """Joint orientations (F, J, 3, 3), local → file axes (read-only)."""
        return self._world[0]

    def end_site_positions(self) -> dict[int, np.ndarray]:
        """For each joint with an End Site: where the site is, (F, 3); e.g. the top of the head."""
        rotations, positions = self._world
        return {
            j: positions[:, j] + rotations[:, j] @ np.asarray(offset)
            for j, offset in enumerate(self.end_sites)
            if offset is not None
        }


class _Lines:
    """Tokens of the hierarchy with their line numbers, for messages that point at the problem."""

    def __init__(self, path: Path, lines: list[str]) -> None:
        self.path = path
        self.lines = lines
        self.number = 0  # index of the next line to read

    def error(self, message: str, line: int | None = None) -> InputError:
        return InputError(f"{self.path}: line {line if line is not None else self.number}: {message}")

    def next(self) -> list[str]:
        """The next non-blank line, split into words."""
        while self.number < len(self.lines):
            words = self.lines[self.number].split()
            self.number += 1
            if words:
                return words
        raise InputError(f"{self.path}: line {self.number}: unexpected end of file")

    def floats(self, words: list[str], count: int) -> tuple[float, ...]:
        if len(words) != count:
            raise self.error(f"expected {count} numbers, got {len(words)}")
        try:
            values = tuple(float(w) for w in words)
        except ValueError as error:
            raise self.error(f"not a number: {error}") from None
        if not all(np.isfinite(values)):
            raise self.error("numbers must be finite")
        return values


def read_bvh(path: Path | str) -> BvhClip:
    """Parse a BVH file; a bad file raises `InputError` naming the file and the line."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error}") from None
    lines = _Lines(path, text.splitlines())
    if lines.next() != ["HIERARCHY"]:
        raise lines.error("a BVH file starts with HIERARCHY")

    names: list[str] = []
    parents: list[int] = []
    offsets: list[tuple[float, ...]] = []
    channels: list[tuple[str, ...]] = []
    end_sites: list[tuple[float, float, float] | None] = []

    def joint(words: list[str], parent: int) -> None:
        if len(words) != 2:
            raise lines.error(f"expected '{words[0]} NAME'")
        index = len(names)
        names.append(words[1])
        parents.append(parent)
        end_sites.append(None)
        if lines.next() != ["{"]:
            raise lines.error("expected '{'")
        words = lines.next()
        if words[0] != "OFFSET":
            raise lines.error("expected OFFSET")
        offsets.append(lines.floats(words[1:], 3))
        words = lines.next()
        if words[0] != "CHANNELS":
            raise lines.error("expected CHANNELS")
        try:
            count = int(words[1])
        except (IndexError, ValueError):
            raise lines.error("CHANNELS needs a count") from None
        listed = tuple(words[2:])
        known = _POSITION_CHANNELS.keys() | _ROTATION_CHANNELS.keys()
        if len(listed) != count or len(set(listed)) != count or not set(listed) <= known:
            raise lines.error(
                f"CHANNELS {count} must list {count} different X/Y/Z position/rotation channels"
            )
        channels.append(listed)
        while True:
            words = lines.next()
            if words[0] == "}":
                return
            if words[0] == "JOINT":
                joint(words, index)
            elif words[:2] == ["End", "Site"]:
                if lines.next() != ["{"]:
                    raise lines.error("expected '{'")
                offset_words = lines.next()
                if offset_words[0] != "OFFSET":
                    raise lines.error("expected OFFSET")
                x, y, z = lines.floats(offset_words[1:], 3)
                end_sites[index] = (x, y, z)
                if lines.next() != ["}"]:
                    raise lines.error("expected '}'")
            else:
                raise lines.error(f"expected JOINT, End Site or '}}', got {words[0]!r}")

    words = lines.next()
    if words[0] != "ROOT":
        raise lines.error("expected ROOT")
    joint(words, -1)
    if lines.next() != ["MOTION"]:
        raise lines.error("expected MOTION after the hierarchy (one ROOT per file)")
    words = lines.next()
    if words[0] != "Frames:" or len(words) != 2 or not words[1].isdigit():
        raise lines.error("expected 'Frames: N'")
    n_frames = int(words[1])
    if n_frames == 0:
        raise lines.error("Frames: 0, a clip needs at least one frame of motion")
    words = lines.next()
    if words[:2] != ["Frame", "Time:"] or len(words) != 3:
        raise lines.error("expected 'Frame Time: SECONDS'")
    (frame_time,) = lines.floats(words[2:], 1)
    if frame_time <= 0:
        raise lines.error("Frame Time must be positive")

    n_channels = sum(len(c) for c in channels)
    first = lines.number
    rows = [line for line in lines.lines[first:] if line.strip()]
    if len(rows) != n_frames:
        raise lines.error(f"Frames: {n_frames} but {len(rows)} rows of motion follow", first - 1)
    try:
        motion = np.array([row.split() for row in rows], dtype=float) if rows else np.zeros((0, n_channels))
    except ValueError:
        motion = None
    if motion is None or motion.ndim != 2 or motion.shape[1] != n_channels or not np.isfinite(motion).all():
        for number in range(first, len(lines.lines)):
            if lines.lines[number].strip():
                lines.number = number + 1
                lines.floats(lines.lines[number].split(), n_channels)
        raise lines.error("malformed motion data")

    starts = np.concatenate([[0], np.cumsum([len(c) for c in channels])[:-1]]).astype(int)
    return BvhClip(
        path=str(path),
        joint_names=tuple(names),
        parents=tuple(parents),
        offsets=np.array(offsets, dtype=float),
        channels=tuple(channels),
        channel_start=tuple(int(s) for s in starts),
        end_sites=tuple(end_sites),
        frame_time=frame_time,
        motion=motion,
    )
