"""`masquerade drivers ...`: the driver specs, replaying a recording to a robot, the screen's faces."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import typer

from masquerade.cli_support import echo_json
from masquerade.io import InputError

SHOWN_WARNINGS = 20

AssumeRestOption = Annotated[
    bool,
    typer.Option(
        "--assume-rest",
        help="Start a real robot as if it stood at its rest pose, without reading where it stands "
        "(ros2: no joint_states). Only when it does stand there: else its first commands jump.",
    ),
]

app = typer.Typer(help="Robot drivers: sim, record:FILE, stream:ws://HOST:PORT, ros2.", no_args_is_help=True)

SPECS = {
    "sim": "kinematic robot in this process; reports its joint state",
    "record:FILE": "JSONL file of the checked joint commands and faces (masquerade.drivers/1)",
    "stream:ws://HOST:PORT": "WebSocket server of JSON messages, masquerade.drivers/1 (ws://127.0.0.1:8765)",
    "ros2[:/NAMESPACE]": "JointTrajectory, base Twist and face String over Cyclone DDS (robot config's ros2 topics)",
}


@app.command("list")
def list_drivers(as_json: Annotated[bool, typer.Option("--json", help="Print JSON.")] = False) -> None:
    """Print the driver specs that --driver accepts."""
    if as_json:
        echo_json(SPECS)
        return
    for spec, description in SPECS.items():
        typer.echo(f"{spec:24} {description}")


@app.command()
def replay(
    recording: Annotated[Path, typer.Argument(help="A file written by the record driver.")],
    driver: Annotated[str, typer.Option("--driver", "-d", help="Where to send it, e.g. ros2.")] = "sim",
    robot: Annotated[
        str, typer.Option("--robot", help="This robot's config (name or file): its limits apply.")
    ] = "default",
    speed: Annotated[float, typer.Option(help="Playback speed; 0 sends as fast as possible.")] = 1.0,
    assume_rest: AssumeRestOption = False,
) -> None:
    """Send a recorded session to a driver at its recorded pace, through the same limit check.

    The limits are this machine's robot config, never the recording's own hello line: a file
    claiming wider limits than the robot has cannot widen them.
    """
    import time

    from masquerade.actions.commands import JointCommand
    from masquerade.actions.robot import load_robot
    from masquerade.drivers.record import read_recording
    from masquerade.drivers.registry import open_driver

    if not (0 <= speed < math.inf):
        raise InputError(f"--speed must be ≥ 0, got {speed}")
    session = read_recording(recording)
    if not session.commands:
        raise InputError(f"{recording}: no commands to replay")
    model = load_robot(robot)
    if set(session.joints) != set(model.joints):
        typer.echo(f"warning: {recording}: its joint limits are not this robot's; {robot}'s apply", err=True)
    warnings: list[str] = []
    with open_driver(
        driver,
        model.joints,
        lambda v: warnings.append(str(v)),
        rest=model.rest_pose.tolist(),
        robot=model.config,
        assume_rest=assume_rest,
    ) as target:
        start, t0 = time.monotonic(), session.commands[0].t
        for item in session.commands:
            if speed > 0:  # pacing against the wall clock is what a replay is for
                time.sleep(max(0.0, (item.t - t0) / speed - (time.monotonic() - start)))
            if isinstance(item, JointCommand):
                target.send(item)
            else:
                target.show_face(item)
    for warning in warnings[:SHOWN_WARNINGS]:
        typer.echo(f"warning: {warning}", err=True)
    if len(warnings) > SHOWN_WARNINGS:
        typer.echo(f"warning: … and {len(warnings) - SHOWN_WARNINGS} more", err=True)
    typer.echo(f"replayed {len(session.commands)} commands to {driver}; {len(warnings)} limit warnings")


@app.command()
def faces(
    out: Annotated[Path | None, typer.Option("--out", "-o", help="Write one NAME.svg per face here.")] = None,
    vocabulary: Annotated[Path | None, typer.Option("--vocabulary", "-f", help="Vocabulary file.")] = None,
) -> None:
    """Print the vocabulary's faces with their emoji, and write their drawn faces as SVG files."""
    from masquerade.actions.face_svg import face_svg
    from masquerade.actions.faces import emoji
    from masquerade.io import atomic_write_text
    from masquerade.vocabulary import load_vocabulary

    for name in load_vocabulary(vocabulary).face_names:
        typer.echo(f"{emoji(name)}  {name}")
        if out is not None:
            atomic_write_text(out / f"{name}.svg", face_svg(name) + "\n")


@app.command("ros2-config")
def ros2_config(
    interface: Annotated[
        str | None, typer.Option("--interface", help="A network interface (eth0) or its address: open it up.")
    ] = None,
    peers: Annotated[
        list[str] | None,
        typer.Option("--peer", help="Another machine's address (unicast discovery); repeat."),
    ] = None,
) -> None:
    """Print a Cyclone DDS configuration: by default the loopback-only one masquerade uses, for the ROS 2 side.

    On the ROS 2 machine: export RMW_IMPLEMENTATION=rmw_cyclonedds_cpp
    CYCLONEDDS_URI="$(masquerade drivers ros2-config)", then `ros2 topic echo /masquerade/face`.
    With --interface (and --peer), a configuration for two machines: set it as CYCLONEDDS_URI on both.
    """
    from masquerade.ros2.config import LOCALHOST_CONFIG, network_config

    typer.echo(LOCALHOST_CONFIG if interface is None else network_config(interface, peers or ()))
