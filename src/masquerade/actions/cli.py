"""`masquerade actions ...`: the robot, its clips, the library check, exports and retargeting."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from masquerade.cli_support import JsonFlag, echo_json
from masquerade.io import InputError, atomic_write_text

actions_app = typer.Typer(
    help="The action library: robot model, motion clips, transitions.", no_args_is_help=True
)

RobotOption = Annotated[
    str, typer.Option("--robot", help="A robot name (`masquerade actions robots`) or a robot config file.")
]


@actions_app.command()
def robot(robot: RobotOption = "default", as_json: JsonFlag = False) -> None:
    """Print the robot's joints and limits (radians, seconds)."""
    from masquerade.actions.robot import load_robot

    model = load_robot(robot)
    if as_json:
        echo_json(model.to_dict())
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"robot {model.name}: {model.urdf_path}")
    for column in ("joint", "lower", "upper", "velocity", "acceleration", "jerk", "rest"):
        table.add_column(column)
    for joint, rest in zip(model.joints, model.rest_pose, strict=True):
        values = (joint.lower, joint.upper, joint.max_velocity, joint.max_acceleration, joint.max_jerk, rest)
        table.add_row(joint.name, *(f"{v:g}" for v in values))
    Console().print(table)
    heading = f"heading: {model.heading_by} ({model.heading_joint})"
    screen = model.face_screen or "none (a virtual screen at the head)"
    typer.echo(f"{heading}; head: {model.head}; hands: {model.hands}; face screen: {screen}")


@actions_app.command()
def robots(
    load: Annotated[
        bool, typer.Option("--load", help="Configure and load each robot, saying which ones work here.")
    ] = False,
    as_json: JsonFlag = False,
) -> None:
    """List the robot names `--robot` accepts here: the project's, and example-robot-data's when installed
    (configured by init-robot into the user cache on first use)."""
    import warnings

    from masquerade.actions.robot import load_robot
    from masquerade.actions.robot_names import named_robots

    rows = []
    for r in named_robots().values():
        row: dict[str, object] = {"name": r.name, "from": r.origin, "path": str(r.path)}
        if load:
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")  # approximated meshes: `actions robot` tells
                    load_robot(r.name)
                row["loads"] = "yes"
            except InputError as error:
                row["loads"] = str(error)
        row["config"] = str(r.path if r.origin == "masquerade" else r.cached_config)
        row["configured"] = r.configured
        rows.append(row)
    if as_json:
        echo_json(rows)
        return
    for row in rows:
        state = "" if row["configured"] else " (configured on first use)"
        typer.echo(f"{row['name']:<18} {row['from']:<20} {row['path']}{state}")
        if row.get("loads", "yes") != "yes":
            typer.echo(f"  does not load: {row['loads']}")


@actions_app.command("init-robot")
def init_robot(
    urdf: Annotated[Path, typer.Argument(metavar="URDF", help="The robot's URDF file.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Robot config to write (YAML).")],
) -> None:
    """Write a working robot config for a URDF: head, hands, arms, heading, limits, rest pose, camera."""
    import warnings

    from masquerade.actions.init_robot import config_yaml, guess_config

    if not urdf.is_file():
        raise InputError(f"{urdf}: no such file")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the notes below say the same
        guess = guess_config(urdf, output)
    atomic_write_text(output, config_yaml(guess))
    config = guess.config
    typer.echo(f"wrote {output}: robot {config.name}, {len(config.joints)} joints moved")
    typer.echo(f"  head {config.head}, torso {config.torso}, hands {dict(config.hands)}")
    typer.echo(f"  heading by {config.heading.by} ({config.heading.joint})")
    typer.echo("check:")
    for note in guess.notes:
        typer.echo(f"  - {note}")
    typer.echo(f"then: masquerade actions check --robot {output}")


@actions_app.command("list")
def list_clips(robot: RobotOption = "default", as_json: JsonFlag = False) -> None:
    """List the motion clips: duration, loop, time scale, source."""
    from masquerade.actions.clips import load_clips, override_clips
    from masquerade.actions.robot import load_robot

    model = load_robot(robot)
    clips = load_clips(model) | override_clips(model)
    rows = [
        {
            "name": c.name,
            "duration": round(c.duration, 3),
            "loop": c.loop,
            "time_scale": round(c.time_scale, 3),
            "source": c.source,
        }
        for c in clips.values()
    ]
    if as_json:
        echo_json(rows)
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"{len(rows)} clips")
    for column in rows[0] if rows else ():
        table.add_column(column)
    for row in rows:
        table.add_row(*(str(v) for v in row.values()))
    Console().print(table)


@actions_app.command()
def check(
    robot: RobotOption = "default",
    rate: Annotated[float, typer.Option(help="Control rate (Hz) the checks sample at.")] = 100.0,
    as_json: JsonFlag = False,
) -> None:
    """Check every clip × yaw variant and every transition (each whole second into each other clip,
    some also from half way into a third)."""
    from masquerade.actions.check import check_library
    from masquerade.actions.library import load_library

    library = load_library(robot)
    report = check_library(library, control_rate=rate)
    summary = report.to_dict()
    summary["repair_list"] = [f"{r.motion}[{r.yaw_index}] {r.kind}: {r.detail}" for r in library.repairs]
    if as_json:
        echo_json(summary)
    else:
        for key in (
            "clips",
            "variants",
            "transitions",
            "violations",
            "collisions",
            "repairs",
            "detours",
            "deferred",
            "from_ways",
        ):
            typer.echo(f"{key}: {summary[key]}")
        plan = report.plan_ms
        if plan:
            typer.echo(
                f"planning a transition: median {plan['median']:.2f} ms, 95th percentile "
                f"{plan['p95']:.2f} ms, at most {plan['max']:.1f} ms (on this machine)"
            )
        for line in summary["repair_list"] + summary["problems"]:
            typer.echo(f"  {line}")
    if report.violations or report.collisions:
        raise typer.Exit(1)


@actions_app.command()
def export(
    source: Annotated[str, typer.Argument(metavar="FROM", help="The motion played first.")],
    target: Annotated[str, typer.Argument(metavar="TO", help="The motion transitioned to.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="CSV file to write.")],
    yaw: Annotated[int, typer.Option(help="Yaw variant index 0..6.")] = 3,
    start: Annotated[float, typer.Option(help="Seconds into FROM when the transition starts.")] = 1.0,
    rate: Annotated[float, typer.Option(help="Samples per second.")] = 100.0,
    robot: RobotOption = "default",
) -> None:
    """Write FROM up to --start, the transition, then TO to its end as CSV: t, then one column per joint."""
    from masquerade.actions.check import export_rows
    from masquerade.actions.library import load_library

    if rate <= 0 or start < 0:
        raise InputError("--rate must be positive and --start not negative")
    library = load_library(robot)
    try:
        times, rows = export_rows(library, source, target, yaw, start, rate)
    except ValueError as error:
        raise InputError(str(error)) from None
    lines = [",".join(("t", *library.robot.joint_names))]
    lines += [",".join((f"{t:.4f}", *(f"{v:.6f}" for v in row))) for t, row in zip(times, rows, strict=True)]
    atomic_write_text(output, "\n".join(lines) + "\n")
    typer.echo(f"wrote {len(times)} rows to {output}")


@actions_app.command()
def retarget(
    bvh: Annotated[Path, typer.Argument(metavar="FILE.bvh", help="Human motion capture.")],
    name: Annotated[str, typer.Option(help="The motion's name, e.g. small_bow.")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Clip file to write (YAML).")],
    robot: RobotOption = "default",
) -> None:
    """Map a BVH clip's arm, spine and head motion onto any robot's joints and write a clip file."""
    from masquerade.actions.clips import save_clip
    from masquerade.actions.retarget import retarget_bvh
    from masquerade.actions.robot import load_robot

    model = load_robot(robot)
    clip, repairs = retarget_bvh(bvh, model, name)
    save_clip(clip, model.name, output)
    summary = f"{len(clip.times)} keyframes, {clip.duration:.2f} s (time scale {clip.time_scale:.2f})"
    typer.echo(f"wrote {output}: {summary}")
    for repair in repairs:
        typer.echo(f"  repair {repair.kind}: {repair.detail}")
