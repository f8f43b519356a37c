"""`masquerade study confusion|anova` (a real user study) and `masquerade metrics` (an event log)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from masquerade.cli_support import JsonFlag, echo_json, parse_choice, positive
from masquerade.io import InputError

if TYPE_CHECKING:
    from rich.table import Table

study_app = typer.Typer(
    help="Analyse a real user study of robot personas, as in the paper's section V.", no_args_is_help=True
)

CsvArgument = Annotated[Path, typer.Argument(help="CSV file, one row per participant.")]


def _number(value: float | None, digits: int = 3) -> str:
    return "–" if value is None else f"{value:.{digits}f}"


def _p_value(value: float | None) -> str:
    return "–" if value is None else ("< 0.001" if value < 0.001 else f"{value:.3f}")


def _print(*tables: Table | str) -> None:
    from rich.console import Console

    console = Console()
    for table in tables:
        console.print(table)


@study_app.command()
def confusion(
    file: CsvArgument,
    labels: Annotated[
        str | None,
        typer.Option(
            "--labels",
            help="Comma-separated personas in matrix order; any other name is an error "
            "(default: the paper's six characters, or the file's own names if it uses none of them).",
        ),
    ] = None,
    png: Annotated[Path | None, typer.Option("--png", help="Write the matrix as a PNG heat map.")] = None,
    as_json: JsonFlag = False,
) -> None:
    """Fit-weighted confusion matrix (columns participant, shown, chosen, fit 0-100) and accuracy."""
    from rich.table import Table

    from masquerade.evaluation.study import plot_confusion, study_confusion

    result = study_confusion(file, labels.split(",") if labels is not None else None)
    if png is not None:
        plot_confusion(result, png)
    if as_json:
        echo_json(result.to_dict())
        return
    table = Table(title=f"fit-weighted T(chosen, shown), {result.participants} participants")
    table.add_column("chosen \\ shown")
    for label in result.labels:
        table.add_column(label, justify="right")
    for label, row in zip(result.labels, result.matrix, strict=True):
        table.add_row(label, *(_number(value, 2) for value in row))
    weighted = "–" if result.weighted_accuracy is None else f"{result.weighted_accuracy:.1%}"
    lines = [
        f"accuracy {result.accuracy:.1%} (chance {1 / len(result.labels):.1%}), weighted accuracy {weighted}"
    ]
    if png is not None:
        lines.append(f"heat map: {png}")
    _print(table, *lines)


@study_app.command()
def anova(
    file: CsvArgument,
    ss_type: Annotated[int, typer.Option("--ss-type", help="Sum of squares type: 3 (default) or 2.")] = 3,
    as_json: JsonFlag = False,
) -> None:
    """Two-way ANOVA per score and two-way MANOVA (columns participant, extroversion, agreeableness,
    e_score, a_score, satisfaction)."""
    from rich.table import Table

    from masquerade.evaluation.study import study_anova

    result = study_anova(file, ss_type)
    if as_json:
        echo_json(result)
        return
    groups = ", ".join(f"{name}: {count}" for name, count in result["groups"].items())
    univariate = Table(title=f"two-way ANOVA, sum of squares {result['sum_of_squares']} ({groups})")
    for column in ("score", "effect", "F(df, df residual)", "p", "partial η²"):
        univariate.add_column(
            column, justify="left" if column in ("score", "effect") else "right", overflow="fold"
        )
    for score, effects in result["anova"].items():
        for effect, test in effects.items():
            univariate.add_row(
                score,
                effect,
                f"F({test['df']:g}, {test['df_residual']:g}) = {_number(test['F'])}",
                _p_value(test["p"]),
                _number(test["partial_eta2"]),
            )
    manova = result["manova"]
    multivariate = Table(title=f"two-way MANOVA of {', '.join(manova['dependent'])}")
    for column in ("effect", "Pillai's trace", "Wilks' λ", "F(num df, den df)", "p"):
        multivariate.add_column(column, justify="left" if column == "effect" else "right", overflow="fold")
    for effect, tests in manova["effects"].items():
        pillai = tests["pillai_trace"]
        multivariate.add_row(
            effect,
            _number(pillai["value"]),
            _number(tests["wilks_lambda"]["value"]),
            f"F({pillai['num_df']:g}, {pillai['den_df']:g}) = {_number(pillai['F'])}",
            _p_value(pillai["p"]),
        )
    _print(univariate, multivariate)


def metrics(
    log: Annotated[Path, typer.Argument(help="Event log (JSONL) written by the runtime.")],
    as_json: JsonFlag = False,
) -> None:
    """Behaviour metrics of an event log: reaction latency, diversity, attention fairness, engagement."""
    from rich.table import Table

    from masquerade.evaluation.metrics import metrics_from_log

    report = metrics_from_log(log)
    if as_json:
        echo_json({"log": str(log), **report.to_dict()})
        return
    latency, diversity, attention = report.latency, report.diversity, report.attention
    table = Table(
        title=f"{log}: {report.duration:.1f} s, {report.decisions} decisions, {report.people} people"
    )
    table.add_column("metric")
    table.add_column("value", justify="right")
    for name, summary in (("reaction latency", latency.reaction), ("decision latency", latency.decision)):
        values = " / ".join(_number(value) for value in (summary.median, summary.p95, summary.max))
        table.add_row(f"{name} (s): median / p95 / max", f"{values} (n={summary.count})")
    table.add_row(
        "motion start from transition / joints",
        f"{latency.motion_start['transition_start']} / {latency.motion_start['joints']}",
    )
    table.add_row("stimuli superseded / unexecuted", f"{latency.superseded} / {latency.unexecuted}")
    table.add_row("states visited", str(diversity.states_visited))
    table.add_row("distinct states per minute", _number(diversity.distinct_states_per_minute, 2))
    table.add_row("decisions repeating the previous motion", _number(diversity.repeat_motion_share, 2))
    table.add_row("state entropy (bits)", _number(diversity.state_entropy_bits, 2))
    table.add_row(
        "attention fairness (Jain)",
        f"{_number(attention.jain_index)} over {attention.shared_seconds:.1f} s shared",
    )
    table.add_row("time to first engagement (s)", _number(report.time_to_first_engagement))
    table.add_row("watchdog lost / resumed", f"{report.watchdog['lost']} / {report.watchdog['resumed']}")
    _print(table)


def _names(text: str | None) -> list[str] | None:
    return None if text is None else [name.strip() for name in text.split(",") if name.strip()]


def evaluate(
    personas: Annotated[
        str | None, typer.Option("--personas", help="Comma-separated presets (default: the six characters).")
    ] = None,
    scenarios: Annotated[
        str | None,
        typer.Option(
            "--scenarios",
            help="Comma-separated shipped scenarios or files; alternately train, test (default: all five).",
        ),
    ] = None,
    seeds: Annotated[
        int, typer.Option("--seeds", help="Seeds per scenario and random crowds per half of the suite.")
    ] = 2,
    crowds: Annotated[
        int | None, typer.Option("--crowds", help="Random crowds per half of the suite (default: --seeds).")
    ] = None,
    observer: Annotated[str, typer.Option("--observer", help="behavior or llm")] = "behavior",
    traits: Annotated[bool, typer.Option(help="Also run the trait check of the personality presets.")] = True,
    model: Annotated[str | None, typer.Option(help="Model name on the server (llm observer).")] = None,
    base_url: Annotated[str | None, typer.Option(help="OpenAI-compatible server (llm observer).")] = None,
    api_key_env: Annotated[
        str, typer.Option(help="Environment variable holding the API key.")
    ] = "OPENAI_API_KEY",
    png: Annotated[Path | None, typer.Option("--png", help="Write the confusion matrix as a PNG.")] = None,
    as_json: JsonFlag = False,
) -> None:
    """Can personas be told apart from behaviour alone? Accuracy, confusion matrix, trait check."""
    from rich.console import Console
    from rich.table import Table

    from masquerade.evaluation.evaluate import SHIPPED, Observer
    from masquerade.evaluation.evaluate import evaluate as run_evaluation
    from masquerade.evaluation.recognition import CHARACTER_PRESETS
    from masquerade.evaluation.study import plot_confusion
    from masquerade.persona.presets import preset

    chosen = _names(personas) or list(CHARACTER_PRESETS)
    for name in chosen:
        preset(name)
    llm = None
    chosen_observer = parse_choice(Observer, observer, "observer")
    if chosen_observer is Observer.llm:
        from masquerade.persona.llm import create_llm

        if model is None and base_url is None:
            raise InputError("the llm observer needs a language model: give --model and/or --base-url")

        llm = create_llm("openai", model=model or "default", base_url=base_url, api_key_env=api_key_env)
    console = Console(stderr=True)
    with console.status("running the suite") as status:
        result = run_evaluation(
            chosen,
            _names(scenarios) or SHIPPED,
            seeds,
            crowds=crowds,
            observer=chosen_observer,
            llm=llm,
            traits=traits,
            progress=lambda text: status.update(f"running {text}"),
        )
    recognition = result.recognition
    if png is not None and recognition is not None:
        plot_confusion(recognition.confusion, png)
    if as_json:
        echo_json(result.to_dict())
        return
    lines: list[Table | str] = []
    if recognition is not None:
        confusion = recognition.confusion
        table = Table(title=f"{observer} observer: T(chosen, shown) on {recognition.test_runs} test runs")
        table.add_column("chosen \\ shown")
        for label in confusion.labels:
            table.add_column(label, justify="right")
        for label, row in zip(confusion.labels, confusion.matrix, strict=True):
            table.add_row(label, *(_number(value, 2) for value in row))
        lines += [
            table,
            f"accuracy {confusion.accuracy:.1%} (chance {1 / len(confusion.labels):.1%}), trained on "
            f"{recognition.train_runs} runs, tested on {recognition.test_runs}",
            *(f"unusable answer: {error}" for error in recognition.errors),
        ]
    if result.traits is not None:

        def short(name: str) -> str:  # extroverted-cooperative → EC
            return "".join(word[0].upper() for word in name.split("-"))

        check = Table(title="trait check: engagement with someone in view, mean over seeds")
        for column in ("scenario", "measure", "comparison", "values", "passed"):
            check.add_column(column)
        for c in result.traits.comparisons:
            check.add_row(
                c["scenario"],
                c["measure"],
                f"{short(c['more'])} > {short(c['less'])}",
                f"{c['values'][0]:.2f} > {c['values'][1]:.2f}",
                "yes" if c["passed"] else "NO",
            )
        lines += [
            check,
            "E/I: extroverted/introverted, C/U: cooperative/uncooperative; "
            f"trait check {'passed' if result.traits.passed else 'FAILED'}",
        ]
    if png is not None and recognition is not None:
        lines.append(f"heat map: {png}")
    _print(*lines)


def soak(
    sim_hours: Annotated[
        float, typer.Option("--sim-hours", help="Simulated hours of random crowds.", callback=positive)
    ] = 1.0,
    seed: Annotated[
        int, typer.Option("--seed", help="Seeds the crowd, the noise and the stochastic rows.")
    ] = 0,
    persona: Annotated[
        str, typer.Option("--persona", "-p", help="A preset or a behaviour database file.")
    ] = "minion",
    max_people: Annotated[int, typer.Option("--max-people", help="People in view at once, at most.")] = 10,
    wall_seconds: Annotated[
        float, typer.Option("--wall-seconds", help="Then this long in real time through a stream robot.")
    ] = 10.0,
    as_json: JsonFlag = False,
) -> None:
    """Hours of random crowds on the simulated clock: no exception, flat memory, commands within limits,
    valid decisions; then joint speeds as a stream robot sees them on the wall clock. Exit status 1
    when a check fails."""
    from masquerade.evaluation.soak import MEMORY_TOLERANCE, WALL_SPEED_LIMIT
    from masquerade.evaluation.soak import soak as run_soak

    if max_people < 1:
        raise InputError(f"--max-people must be at least 1, got {max_people}")
    report = run_soak(sim_hours, seed, persona, max_people=max_people, wall_seconds=wall_seconds)
    if as_json:
        echo_json(report.to_dict())
    else:
        mib = 1024 * 1024
        hours, guard, watchdog = report.sim_seconds / 3600, report.driver_guard, report.watchdog
        lines = [
            f"{report.persona}: {hours:.2f} simulated hours in {report.wall_seconds:.0f} s "
            f"({report.speed:.1f}× real time), seed {report.seed}",
            f"  {report.visitors} visitors, up to {report.max_people_at_once} at once; "
            f"{report.frames} frames, {report.decisions} decisions, {report.joint_commands} joint commands",
            f"  exception: {'none' if report.exception is None else report.exception}",
            f"  invalid decisions: {report.invalid_decisions}; robot states outside limits: "
            f"{report.limit_violations}; driver guard limited {guard['limited']}, "
            f"rejected {guard['rejected']}",
            f"  memory (tracemalloc): {report.memory_start_bytes / mib:.2f} MiB after warm-up → "
            f"{report.memory_end_bytes / mib:.2f} MiB at the end, "
            f"growth {report.memory_growth_bytes / 1024:.0f} KiB "
            f"(flat below {MEMORY_TOLERANCE / mib:.0f} MiB), "
            f"peak {report.memory_peak_bytes / mib:.2f} MiB",
            f"  watchdog lost / resumed: {watchdog.get('lost', 0)} / {watchdog.get('resumed', 0)}",
            f"  wall clock: {report.wall_clock_seconds:.0f} s through a stream robot, fastest joint "
            + (
                "not measured"
                if report.wall_clock_speed_ratio is None
                else f"{report.wall_clock_speed_ratio:.3f} × its max velocity (limit {WALL_SPEED_LIMIT})"
            ),
            *(f"  problem: {problem}" for problem in report.problems),
            "soak passed" if report.passed else "soak FAILED",
        ]
        _print(*lines)
    if not report.passed:
        raise typer.Exit(1)


def bench(
    quick: Annotated[bool, typer.Option("--quick", help="Fewer repeats and personas: a smoke run.")] = False,
    pose_model: Annotated[
        Path | None, typer.Option("--pose-model", help="MediaPipe pose .task file (default: the cached one).")
    ] = None,
    pose_image: Annotated[
        Path | None,
        typer.Option(
            "--pose-image",
            help="A photo or a video (its first 150 frames) of one person, for the pose figure.",
        ),
    ] = None,
    as_json: JsonFlag = False,
) -> None:
    """How fast each stage runs here: medians over repeated runs, with the machine in the header."""
    from masquerade.evaluation.bench import BenchConfig, run_bench

    figures = run_bench(BenchConfig.quick() if quick else BenchConfig(), pose_model, pose_image)
    if as_json:
        echo_json(figures)
        return
    _print(bench_table(figures), f"bench took {figures['bench_seconds']:.0f} s")


def bench_table(figures: dict[str, Any]) -> Table:
    """The figures of `bench --json` as a table, one row per figure."""
    from rich.markup import escape
    from rich.table import Table

    info = figures["machine"]
    table = Table(
        title=f"{info['cpu']}, {info['cores']} cores, load {info['load_average']}, Python {info['python']}; "
        f"medians of {figures['repeats']} runs"
    )
    table.add_column("figure")
    table.add_column("value", justify="right")
    for size, value in figures["engine_step_us_per_guest"].items():
        table.add_row(f"engine step, {size} guests (µs per guest)", f"{value:.2f}")
    for size, value in figures["perception_us_per_person"].items():
        table.add_row(f"perception, {size} people (µs per person)", f"{value:.1f}")
    transition = figures["transition_ms"]
    table.add_row("full-robot transition solve (ms)", f"{transition['solve']:.3f}")
    table.add_row("the same, checked for self-collision (ms)", f"{transition['checked']:.3f}")
    for size, value in figures["simulation_speed_x_real_time"].items():
        table.add_row(f"simulation, {size} visitors (× real time)", f"{value:.1f}")
    infusion = dict(figures["infusion"])
    slow_server = infusion.pop("latency_200ms", {})
    for mode, row in infusion.items():
        table.add_row(
            f"infusion, {mode} mode, local server (calls / s per persona)",
            f"{row['median_calls']:g} / {row['median_seconds']:.2f}",
        )
    for mode, by_concurrency in slow_server.items():
        for concurrency, row in by_concurrency.items():
            table.add_row(
                f"infusion, {mode} mode, 200 ms per answer, {concurrency} in flight (calls / s)",
                f"{row['median_calls']:g} / {row['median_seconds']:.2f}",
            )
    mediapipe = figures["mediapipe"]
    table.add_row(
        "MediaPipe pose, 1 person at --max-people 1 / 1 at the default / 4 at 4 (ms per frame)",
        f"{mediapipe['ms_per_frame_1']:.1f} / {mediapipe['ms_per_frame_1_default']:.1f} / "
        f"{mediapipe['ms_per_frame_4']:.1f}"
        if mediapipe["available"]
        else escape(f"unavailable: {mediapipe['reason']}"),
    )
    return table
