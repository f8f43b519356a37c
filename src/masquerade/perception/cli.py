"""`masquerade observe SOURCE` and `masquerade record SOURCE -o FILE.jsonl`.

Both drive the source on a simulated clock at its frame rate (live sources block in `read`), so a
scenario or a replay runs as fast as the machine allows and prints the same lines every time.
"""

from __future__ import annotations

import json
import signal
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

if TYPE_CHECKING:
    from masquerade.perception.skeleton import Frame

SourceArgument = Annotated[
    str,
    typer.Argument(
        help="sim:NAME|FILE.yaml, replay:FILE.jsonl|FILE.bvh, camera:N, video:FILE, realsense, zed"
    ),
]
SecondsOption = Annotated[
    float | None,
    typer.Option("--seconds", "-s", help="Stop after this many seconds (default: the source's end)."),
]
PoseModelOption = Annotated[
    Path | None,
    typer.Option("--pose-model", help="MediaPipe .task model for camera/video/realsense sources."),
]


def _frames(
    source: str, seconds: float | None, pose_model: Path | None, stopped: Callable[[], bool] = bool
) -> Iterator[Frame]:
    """The source's frames on a simulated clock stepping at its frame rate, until `stopped()`."""
    from masquerade.perception.sources import open_source

    options = {"pose_model": pose_model} if pose_model is not None else {}
    stream = open_source(source, **options)
    end = seconds if seconds is not None else stream.duration
    if end is None:
        end = float("inf")
    try:
        step = 1.0 / stream.frame_rate
        k = 0
        while k * step < end and not stopped():
            frame = stream.read(k * step)
            if frame is not None:
                yield frame
            k += 1
    finally:
        stream.close()


def observe(
    source: SourceArgument,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object per frame.")] = False,
    seconds: SecondsOption = None,
    pose_model: PoseModelOption = None,
) -> None:
    """Print, per frame and person, the observation, the curiosity and the person of interest."""
    from masquerade.behavior.turn_taking import TurnTaking
    from masquerade.perception.engine import Perception

    perception = Perception()
    turns = TurnTaking()
    for frame in _frames(source, seconds, pose_model):
        guests = perception.update(frame)
        interest = turns.update(frame.t, guests)
        people = [
            {"id": g.id, "observation": g.observation.key, "curiosity": round(g.curiosity, 4)} for g in guests
        ]
        if as_json:
            typer.echo(json.dumps({"t": round(frame.t, 4), "people": people, "person_of_interest": interest}))
        else:
            line = "  ".join(
                f"{'*' if p['id'] == interest else ' '}{p['id']} Φ={p['curiosity']:.2f} {p['observation']}"
                for p in people
            )
            typer.echo(f"{frame.t:8.3f}  {line or 'nobody'}")


def record(
    source: SourceArgument,
    output: Annotated[Path, typer.Option("--output", "-o", help="The JSONL recording to write.")],
    seconds: SecondsOption = None,
    pose_model: PoseModelOption = None,
) -> None:
    """Write a source's skeletons to a JSONL recording as they come; Ctrl-C or SIGTERM ends it cleanly."""
    from masquerade.perception.formats.jsonl import write_recording

    stop: list[int] = []
    previous = {
        number: signal.signal(number, lambda n, _: stop.append(n))
        for number in (signal.SIGINT, signal.SIGTERM)
    }
    try:
        count = write_recording(output, _frames(source, seconds, pose_model, lambda: bool(stop)))
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
    typer.echo(f"{output}: {count} frames")
