"""`masquerade record SOURCE -o FILE.jsonl`, and the frames of a source for `observe`.

Both drive the source on a simulated clock at its frame rate (live sources block in `read`), so a
scenario or a replay runs as fast as the machine allows and prints the same lines every time.
"""

from __future__ import annotations

import signal
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from masquerade.cli_support import positive
from masquerade.perception.sources import DEFAULT_MAX_PEOPLE, pose_options

if TYPE_CHECKING:
    from masquerade.perception.skeleton import Frame

SourceArgument = Annotated[
    str,
    typer.Argument(
        help="sim:NAME|FILE.yaml, replay:FILE.jsonl|FILE.bvh, camera:N, video:FILE|FIFO|URL, realsense, zed, "
        "rosbag:DIR[#TOPIC], ros2[:TOPIC]"
    ),
]
SecondsOption = Annotated[
    float | None,
    typer.Option(
        "--seconds", "-s", help="Stop after this many seconds (default: the source's end).", callback=positive
    ),
]
PoseModelOption = Annotated[
    Path | None,
    typer.Option("--pose-model", help="MediaPipe .task model for camera/video/realsense sources."),
]
MaxPeopleOption = Annotated[
    int | None,
    typer.Option(
        "--max-people",
        min=1,
        help=f"At most this many people tracked by camera/video/realsense sources (default "
        f"{DEFAULT_MAX_PEOPLE}); 1 costs about half as much a frame, for one visitor at a time.",
    ),
]


def source_frames(
    source: str, seconds: float | None, options: dict[str, Any], stopped: Callable[[], bool] = bool
) -> Iterator[Frame]:
    """The source's frames on a simulated clock stepping at its frame rate, until `stopped()`."""
    from masquerade.perception.sources import open_source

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


def record(
    source: SourceArgument,
    output: Annotated[Path, typer.Option("--output", "-o", help="The JSONL recording to write.")],
    seconds: SecondsOption = None,
    pose_model: PoseModelOption = None,
    max_people: MaxPeopleOption = None,
) -> None:
    """Write a source's skeletons to a JSONL recording as they come; Ctrl-C or SIGTERM ends it cleanly."""
    from masquerade.perception.formats.jsonl import write_recording

    stop: list[int] = []
    previous = {
        number: signal.signal(number, lambda n, _: stop.append(n))
        for number in (signal.SIGINT, signal.SIGTERM)
    }
    try:
        frames = source_frames(source, seconds, pose_options(pose_model, max_people), lambda: bool(stop))
        count = write_recording(output, frames)
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
    typer.echo(f"{output}: {count} frames")


pose_model_app = typer.Typer(help="The MediaPipe pose model the camera, video and RealSense sources use.")
ModelOutputOption = Annotated[
    Path | None, typer.Option("--output", "-o", help="Where to write the .task (default: the user cache).")
]


@pose_model_app.command("build")
def build_pose_model_command(
    from_wheel: Annotated[
        Path | None,
        typer.Option("--from-wheel", help="A mediapipe 0.10.14–0.10.21 wheel (default: pip downloads one)."),
    ] = None,
    output: ModelOutputOption = None,
) -> None:
    """Build the Pose Landmarker .task offline from the two networks in the mediapipe wheel."""
    from masquerade.perception.pose_model import build_pose_model

    typer.echo(f"{build_pose_model(output, from_wheel)}: pose model built and checked")


@pose_model_app.command("fetch")
def fetch_pose_model_command(output: ModelOutputOption = None) -> None:
    """Download Google's published Pose Landmarker (full) instead; needs the internet."""
    from masquerade.perception.pose_model import fetch_official

    typer.echo(f"{fetch_official(output)}: official pose model downloaded and checked")
