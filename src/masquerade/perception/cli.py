"""`masquerade record SOURCE -o FILE.jsonl`, and the frames of a source for `observe`.

Both drive the source on a simulated clock at its frame rate (live sources block in `read`), so a
scenario or a replay runs as fast as the machine allows and prints the same lines every time.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

if TYPE_CHECKING:
    from masquerade.perception.skeleton import Frame

SourceArgument = Annotated[
    str,
    typer.Argument(
        help="sim:NAME|FILE.yaml, replay:FILE.jsonl|FILE.bvh, camera:N, video:FILE, realsense, zed, "
        "rosbag:DIR[#TOPIC], ros2[:TOPIC]"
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


def source_frames(source: str, seconds: float | None, pose_model: Path | None) -> Iterator[Frame]:
    """The source's frames on a simulated clock stepping at its frame rate."""
    from masquerade.perception.sources import open_source

    options = {"pose_model": pose_model} if pose_model is not None else {}
    stream = open_source(source, **options)
    end = seconds if seconds is not None else stream.duration
    if end is None:
        end = float("inf")
    try:
        step = 1.0 / stream.frame_rate
        k = 0
        while k * step < end:
            frame = stream.read(k * step)
            if frame is not None:
                yield frame
            k += 1
    finally:
        stream.close()


def record(
    source: SourceArgument,
    output: Annotated[Path, typer.Option("--output", "-o", help="The JSONL recording to write.")],
    seconds: SecondsOption = None,
    pose_model: PoseModelOption = None,
) -> None:
    """Write a source's skeletons to a JSONL recording (written at the end, atomically)."""
    from masquerade.perception.formats.jsonl import write_recording

    frames: list[Frame] = []
    with contextlib.suppress(KeyboardInterrupt):  # a live source runs until stopped: keep what was recorded
        frames.extend(source_frames(source, seconds, pose_model))
    write_recording(output, frames)
    typer.echo(f"{output}: {len(frames)} frames")
