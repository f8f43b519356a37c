"""The skeleton recording of DESIGN.md: one JSON frame a line, robot base frame, metres.

`{"t": 12.033, "people": [{"id": "3", "keypoints": {"nose": [x, y, z], ...}}]}`; a missing keypoint is
absent. Reading drops non-finite points (some writers emit NaN); writing streams line by line.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from pathlib import Path

from masquerade.io import InputError, jsonl_lines, open_output, write_line
from masquerade.perception.skeleton import Frame, Skeleton

MAX_RANGE = 1000.0  # metres; no camera sees a person farther, so a larger coordinate is damage


def frame_to_json(frame: Frame) -> str:
    """One line of the recording (without the newline)."""
    people = [skeleton.as_json() for skeleton in frame.skeletons]
    return json.dumps({"t": round(frame.t, 6), "people": people}, separators=(",", ":"), allow_nan=False)


def frame_from_json(line: str, where: str) -> Frame:
    """Parse one line; `where` ("file:line") prefixes every error."""
    try:
        data = json.loads(line)
    except json.JSONDecodeError as error:
        raise InputError(f"{where}: invalid JSON: {error.msg}") from None
    if not isinstance(data, dict):
        raise InputError(f"{where}: a frame is an object with 't' and 'people'")
    t = data.get("t")
    if not isinstance(t, int | float) or isinstance(t, bool) or not math.isfinite(t):
        raise InputError(f"{where}: t: expected a finite number of seconds, got {t!r}")
    people = data.get("people", [])
    if not isinstance(people, list):
        raise InputError(f"{where}: people: expected a list")
    skeletons = []
    for i, person in enumerate(people):
        if not isinstance(person, dict) or not isinstance(person.get("keypoints", {}), dict):
            raise InputError(
                f"{where}: people[{i}]: expected {{'id': ..., 'keypoints': {{name: [x, y, z]}}}}"
            )
        person_id = person.get("id")
        points = []
        for name, xyz in person.get("keypoints", {}).items():
            if not isinstance(xyz, list) or len(xyz) != 3 or not all(_is_number(v) for v in xyz):
                raise InputError(f"{where}: people[{i}].keypoints.{name}: expected [x, y, z], got {xyz!r}")
            if any(abs(v) > MAX_RANGE for v in xyz):  # NaN passes: it is dropped below, as documented
                raise InputError(
                    f"{where}: people[{i}].keypoints.{name}: {xyz!r} is beyond {MAX_RANGE:g} m of the robot"
                )
            points.append((name, xyz))
        skeletons.append(Skeleton.from_points(None if person_id is None else str(person_id), points))
    return Frame(float(t), tuple(skeletons))


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def read_recording(path: Path | str) -> tuple[Frame, ...]:
    """All frames of a recording, in time order as written; errors name the file and line."""
    frames: list[Frame] = []
    for where, line in jsonl_lines(Path(path)):
        frame = frame_from_json(line, where)
        if frames and frame.t < frames[-1].t:
            raise InputError(f"{where}: t {frame.t:g} is before the previous frame's {frames[-1].t:g}")
        frames.append(frame)
    return tuple(frames)


def write_recording(path: Path | str, frames: Iterable[Frame]) -> int:
    """Write frames as they come, one line each (a killed writer leaves every frame but the last,
    like a bag recorder); returns how many were written."""
    count = 0
    with open_output(Path(path)) as file:
        for frame in frames:
            write_line(file, frame_to_json(frame))
            count += 1
    return count
