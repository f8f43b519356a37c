"""`masquerade study confusion|anova` (a real user study) and `masquerade metrics` (an event log)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

if TYPE_CHECKING:
    from rich.table import Table

study_app = typer.Typer(
    help="Analyse a real user study of robot personas, as in the paper's section V.", no_args_is_help=True
)

CsvArgument = Annotated[Path, typer.Argument(help="CSV file, one row per participant.")]
JsonFlag = Annotated[bool, typer.Option("--json", help="Print JSON instead of tables.")]


def _echo_json(data: Any) -> None:
    typer.echo(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False))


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
        _echo_json(result.to_dict())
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
        _echo_json(result)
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
        _echo_json({"log": str(log), **report.to_dict()})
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
