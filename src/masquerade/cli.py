"""The `masquerade` command."""

from __future__ import annotations

import signal
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from masquerade.actions.cli import actions_app
from masquerade.behavior.cli import check, observe, show
from masquerade.cli_support import JsonFlag, echo_json, positive
from masquerade.drivers.cli import AssumeRestOption
from masquerade.drivers.cli import app as drivers_app
from masquerade.errors import MasqueradeError
from masquerade.evaluation.cli import bench, evaluate, metrics, soak, study_app
from masquerade.events import DecisionEvent, Event, WarningEvent, WatchdogEvent
from masquerade.perception.cli import MaxPeopleOption, PoseModelOption, pose_model_app, record
from masquerade.persona.cli import infuse_command, persona_test_command, personas_command
from masquerade.registry import Registry

if TYPE_CHECKING:
    from pydantic import BaseModel

    from masquerade.evaluation.metrics import MetricsReport
    from masquerade.ros2.events import EventPublisher
    from masquerade.runtime import Runtime
    from masquerade.viewer import Viewer

app = typer.Typer(
    name="masquerade",
    help="Give a robot a persona people can read from its body language (MASK).",
    no_args_is_help=True,
    pretty_exceptions_show_locals=False,  # locals may hold API keys
)

# Files with a published JSON Schema: name → "module:Model", imported only when asked for.
SCHEMAS: Registry[type[BaseModel]] = Registry(
    "schema",
    {
        "vocabulary": "masquerade.vocabulary:Vocabulary",
        "behavior": "masquerade.behavior.database:BehaviorDatabase",
        "drivers": "masquerade.drivers.messages:DriverMessage",
        "scenario": "masquerade.perception.sources.scenario:Scenario",
        "perception": "masquerade.perception.config:PerceptionConfig",
        "robot": "masquerade.actions.robot_config:RobotConfig",
        "clip": "masquerade.actions.clips:ClipFile",
    },
)

VocabularyOption = Annotated[
    Path | None, typer.Option("--vocabulary", "--file", "-f", help="Vocabulary file (default: mask).")
]


@app.command()
def vocabulary(file: VocabularyOption = None, as_json: JsonFlag = False) -> None:
    """Print the robot's cues: motions, faces, observation factors and observations."""
    from masquerade.vocabulary import load_vocabulary

    vocab = load_vocabulary(file)
    if as_json:
        echo_json(vocab.to_dict())
        return
    from rich.console import Console
    from rich.table import Table

    console = Console()
    for title, cues in (("motions", vocab.motions), ("faces", vocab.faces)):
        table = Table(title=f"{len(cues)} {title}")
        table.add_column("name")
        table.add_column("description")
        for cue in cues:
            table.add_row(cue.name, cue.description)
        console.print(table)
    factors = Table(title=f"{len(vocab.factors)} factors, {len(vocab.observations)} observations + nobody")
    factors.add_column("factor")
    factors.add_column("values")
    factors.add_column("description")
    for factor in vocab.factors:
        factors.add_row(factor.name, " | ".join(factor.values), factor.description)
    console.print(factors)
    for rule in vocab.impossible:
        never = ", ".join(f"{name}={value}" for name, value in rule.when.items())
        read_as = ", ".join(f"{name}={value}" for name, value in rule.read_as.items())
        console.print(f"never observed: {never} ({rule.reason}); databases read it as {read_as}")


@app.command()
def schema(name: Annotated[str, typer.Argument(help=f"One of: {', '.join(SCHEMAS)}")]) -> None:
    """Print the JSON Schema of a file format."""
    echo_json(SCHEMAS.get(name).model_json_schema())


PersonaOption = Annotated[
    str, typer.Option("--persona", "-p", help="A preset name or a behaviour database file.")
]
SeedOption = Annotated[
    int, typer.Option("--seed", help="Seeds the scenario's noise and the stochastic rows.")
]
LogOption = Annotated[Path | None, typer.Option("--log", help="Write every event to this JSONL file.")]
RobotModelOption = Annotated[
    str,
    typer.Option(
        "--robot", help="A robot name (`actions robots`) or a config file (`actions init-robot` writes one)."
    ),
]
SecondsOption = Annotated[
    float | None, typer.Option("--seconds", help="Stop after this many seconds.", callback=positive)
]


STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
"""The signals that end a run cleanly."""


def _serve(runtime: Runtime, seconds: float | None, log: Path | None) -> float:
    """Run with SIGINT, SIGTERM and SIGHUP as a clean stop: the robot goes to rest within its
    limits, files close, and the command exits with 128 + the signal's number, as shells expect."""
    from masquerade.events import EventLog

    event_log = EventLog(log) if log is not None else None
    if event_log is not None:
        runtime.bus.subscribe(event_log)
    received: list[int] = []

    def stop(signum: int, _: object) -> None:
        received.append(signum)
        runtime.stop()

    previous = {number: signal.signal(number, stop) for number in STOP_SIGNALS}
    try:
        end = runtime.run(seconds)
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        runtime.driver.close()
        runtime.source.close()
        if event_log is not None:
            event_log.close()
    if received:
        raise typer.Exit(128 + received[0])
    return end


class DecisionRecord:
    """A subscriber keeping what `masquerade simulate` reports: who got decisions, which states ran."""

    def __init__(self) -> None:
        self.per_person: dict[str, int] = {}
        self.states: list[str] = []

    def on_event(self, event: Event) -> None:
        if isinstance(event, DecisionEvent):
            person = event.person or "nobody"
            self.per_person[person] = self.per_person.get(person, 0) + 1
            if event.state not in self.states:
                self.states.append(event.state)


def simulation_summary(
    report: MetricsReport, record: DecisionRecord, sim_seconds: float, wall_seconds: float
) -> dict[str, Any]:
    """The `simulate --json` object: everything but `wall_seconds` and `speed` is the same for a seed."""

    def ms(value: float | None) -> float | None:
        return None if value is None else round(value * 1000.0, 3)

    reaction = report.latency.reaction
    return {
        "reaction_latency_ms": {
            "median": ms(reaction.median),
            "p95": ms(reaction.p95),
            "max": ms(reaction.max),
        },
        "decisions": report.decisions,
        "decisions_per_person": dict(sorted(record.per_person.items())),
        "states_visited": record.states,
        "sim_seconds": sim_seconds,
        "wall_seconds": wall_seconds,
        "speed": sim_seconds / wall_seconds if wall_seconds > 0 else None,
        "metrics": report.to_dict(),
    }


@app.command()
def simulate(
    persona: PersonaOption,
    scenario: Annotated[
        str, typer.Option("--scenario", "-s", help="Scenario file or shipped name (cafe, ...).")
    ],
    seconds: SecondsOption = None,
    seed: SeedOption = 0,
    log: LogOption = None,
    as_json: JsonFlag = False,
    robot: RobotModelOption = "default",
) -> None:
    """Run a scripted scenario headless on a simulated clock, as fast as the machine allows."""
    import time

    from masquerade.evaluation.metrics import BehaviorMetrics
    from masquerade.session import open_runtime

    runtime = open_runtime(persona, f"sim:{scenario}", "sim", seed=seed, robot=robot)
    metrics, record = BehaviorMetrics(), DecisionRecord()
    runtime.bus.subscribe(metrics)
    runtime.bus.subscribe(record)
    started = time.perf_counter()
    sim_seconds = _serve(runtime, seconds, log)
    summary = simulation_summary(metrics.report(), record, sim_seconds, time.perf_counter() - started)
    if as_json:
        echo_json(summary)
        return
    latency = summary["reaction_latency_ms"]
    typer.echo(
        f"{runtime.database.persona.name} in {scenario}: {sim_seconds:.1f} s simulated "
        f"in {summary['wall_seconds']:.2f} s ({summary['speed']:.0f}× real time)"
    )
    typer.echo(
        f"  decisions: {summary['decisions']} "
        + ", ".join(f"{person}: {n}" for person, n in summary["decisions_per_person"].items())
    )
    typer.echo(f"  reaction latency: median {latency['median']} ms, max {latency['max']} ms")
    typer.echo(f"  states visited: {', '.join(summary['states_visited'])}")
    typer.echo(f"  attention fairness (Jain): {summary['metrics']['attention']['jain_index']}")


@app.command()
def run(
    persona: PersonaOption,
    source: Annotated[
        str,
        typer.Option(
            "--source",
            help="camera:N, video:F, realsense, zed, replay:F, sim:S, rosbag:DIR[#TOPIC], ros2[:TOPIC]",
        ),
    ],
    driver: Annotated[
        str, typer.Option("--driver", help="sim, record:FILE, stream:ws://HOST:PORT, ros2")
    ] = "sim",
    robot: RobotModelOption = "default",
    viewer: Annotated[bool, typer.Option("--viewer", help="Serve the live web view.")] = False,
    port: Annotated[int, typer.Option("--port", help="Port of the web view.")] = 8080,
    log: LogOption = None,
    seconds: SecondsOption = None,
    seed: SeedOption = 0,
    simulated: Annotated[
        bool, typer.Option("--simulated", help="A simulated clock, as fast as possible (bags, recordings).")
    ] = False,
    ros2_events: Annotated[
        bool,
        typer.Option(
            "--ros2-events", help="Publish perceptions and decisions on ROS 2 (/masquerade, /humans)."
        ),
    ] = False,
    pose_model: PoseModelOption = None,
    max_people: MaxPeopleOption = None,
    assume_rest: AssumeRestOption = False,
) -> None:
    """The real thing: a pose source, a persona and a robot driver on the wall clock."""
    from masquerade.runtime import RealTimeClock, SimulatedClock
    from masquerade.session import open_runtime

    clock = SimulatedClock() if simulated else RealTimeClock()
    runtime = open_runtime(
        persona,
        source,
        driver,
        seed=seed,
        clock=clock,
        robot=robot,
        pose_model=pose_model,
        max_people=max_people,
        assume_rest=assume_rest,
    )
    console = RunConsole()
    runtime.bus.subscribe(console)
    stream_url = getattr(runtime.driver, "url", None)
    if stream_url is not None:  # first, so that a robot-side client started with us can read it
        typer.echo(f"masquerade: the robot's stream is at {stream_url}")
    typer.echo(
        f"masquerade run: {runtime.database.persona.name} watching {source}, commanding {driver}"
        + (f", logging to {log}" if log is not None else "")
        + ("" if viewer else "; Ctrl-C to stop")
    )
    view = _open_view(runtime, port) if viewer else None
    publisher = _open_ros2_events(runtime) if ros2_events else None
    try:
        _serve(runtime, seconds, log)
    finally:
        if view is not None:
            view.close()
        if publisher is not None:
            publisher.close()
        typer.echo(console.summary(runtime.most_late))  # a signal's stop too


def _open_ros2_events(runtime: Runtime) -> EventPublisher:
    from masquerade.errors import InputError, require_extra

    events = require_extra("masquerade.ros2.events", "ros2", "--ros2-events")
    try:
        publisher: EventPublisher = events.EventPublisher()
    except ValueError as error:  # ROS_DOMAIN_ID
        raise InputError(f"--ros2-events: {error}") from None
    runtime.bus.subscribe(publisher)
    return publisher


class RunConsole:
    """What the terminal shows of a live run: watchdog and limit events as they come, counts at the
    end (the event log has everything else)."""

    def __init__(self) -> None:
        self.decisions = 0
        self.warnings = 0
        self.watchdog: dict[str, int] = {"lost": 0, "resumed": 0}
        self.seconds = 0.0

    def on_event(self, event: Event) -> None:
        self.seconds = max(self.seconds, event.t)
        if isinstance(event, DecisionEvent):
            self.decisions += 1
        elif isinstance(event, WatchdogEvent):
            self.watchdog[event.status] = self.watchdog.get(event.status, 0) + 1
            typer.echo(f"  {event.t:8.2f} s  watchdog {event.status}: {event.message}", err=True)
        elif isinstance(event, WarningEvent):
            self.warnings += 1
            typer.echo(f"  {event.t:8.2f} s  warning: {event.message}", err=True)

    def summary(self, most_late: float) -> str:
        """The counts, and how far behind its ticks the loop fell at worst (`Runtime.most_late`)."""
        return (
            f"masquerade run: stopped after {self.seconds:.1f} s; {self.decisions} decisions, "
            f"{self.warnings} warnings, watchdog lost {self.watchdog['lost']} / resumed {self.watchdog['resumed']}; "
            f"the loop was at most {most_late * 1e3:.0f} ms late"
        )


@app.command()
def demo(
    persona: PersonaOption = "minion",
    scenario: Annotated[str, typer.Option("--scenario", help="Scenario played in a loop.")] = "cafe",
    seconds: SecondsOption = None,
    port: Annotated[int, typer.Option("--port", help="Port of the web view.")] = 8080,
    speed: Annotated[
        float, typer.Option("--speed", help="Simulation speed, × real time.", callback=positive)
    ] = 1.0,
    seed: SeedOption = 0,
    robot: RobotModelOption = "default",
) -> None:
    """The main job on the embedded default: a café of scripted visitors, a persona, the robot in the browser."""
    from masquerade.persona.presets import PRESETS
    from masquerade.runtime import RealTimeClock
    from masquerade.session import open_runtime

    runtime = open_runtime(
        persona,
        f"loop:sim:{scenario}",
        "sim",
        seed=seed,
        clock=RealTimeClock(speed),
        personas=[p.name for p in PRESETS],
        robot=robot,
    )
    view = _open_view(runtime, port)
    try:
        _serve(runtime, seconds, None)
    finally:
        view.close()


@app.command()
def replay(
    log: Annotated[Path, typer.Argument(help="An event log written with --log.")],
    port: Annotated[int, typer.Option("--port", help="Port of the web view.")] = 8080,
    speed: Annotated[
        float, typer.Option("--speed", help="Replay speed, × real time.", callback=positive)
    ] = 1.0,
    stay: Annotated[
        bool, typer.Option("--stay/--exit", help="Keep the view open after the log ends.")
    ] = True,
) -> None:
    """Replay an event log in the live web view."""
    import time

    from masquerade.viewer import Replay, open_viewer

    session = Replay(log, speed)
    view = open_viewer("viser", port=port, controls=session)
    typer.echo(f"masquerade replay: open {view.url}")
    try:
        events = session.run(view)
        typer.echo(
            f"masquerade replay: {events} events played" + ("; Ctrl-C to close the view" if stay else "")
        )
        while stay:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
    finally:
        view.close()


def _open_view(runtime: Runtime, port: int) -> Viewer:
    from masquerade.viewer import open_viewer

    view = open_viewer("viser", port=port, controls=runtime)
    runtime.bus.subscribe(view)
    typer.echo(f"masquerade: the live view is at {view.url} (Ctrl-C to stop)")
    return view


# Commands of the stages; their modules are light (heavy imports happen inside the commands).
app.command()(check)
app.command()(show)
app.command()(observe)
app.command()(record)
app.command()(metrics)
app.command()(evaluate)
app.command()(soak)
app.command()(bench)
app.command("infuse")(infuse_command)
app.command("personas")(personas_command)
app.command("persona-test")(persona_test_command)
app.add_typer(actions_app, name="actions")
app.add_typer(drivers_app, name="drivers")
app.add_typer(pose_model_app, name="pose-model")
app.add_typer(study_app, name="study")


def main(argv: list[str] | None = None) -> None:
    """Entry point: bad input or a failing model ends with its message on stderr and exit status 1,
    never a traceback."""
    try:
        app(args=argv, prog_name="masquerade")
    except MasqueradeError as error:
        print(f"error: {error}", file=sys.stderr)
        raise SystemExit(1) from None
