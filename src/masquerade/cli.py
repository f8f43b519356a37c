"""The `masquerade` command."""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path
from typing import Annotated

import typer

from masquerade.io import InputError

app = typer.Typer(
    name="masquerade",
    help="Give a robot a persona people can read from its body language (MASK).",
    no_args_is_help=True,
    pretty_exceptions_show_locals=False,  # locals may hold API keys
)

# Files with a published JSON Schema: name → "module:Model", imported only when asked for.
SCHEMAS = {
    "vocabulary": "masquerade.vocabulary:Vocabulary",
    "behavior": "masquerade.behavior.database:BehaviorDatabase",
    "robot": "masquerade.actions.robot:RobotConfig",
    "clip": "masquerade.actions.clips:ClipFile",
}

VocabularyOption = Annotated[
    Path | None, typer.Option("--vocabulary", "--file", "-f", help="Vocabulary file (default: mask).")
]


def echo_json(data: object) -> None:
    typer.echo(json.dumps(data, indent=2, ensure_ascii=False))


JsonFlag = Annotated[bool, typer.Option("--json", help="Print JSON instead of tables.")]


@app.command()
def vocabulary(file: VocabularyOption = None, as_json: JsonFlag = False) -> None:
    """Print the robot's cues: motions, faces, observation factors and observations."""
    from masquerade.vocabulary import load_vocabulary

    vocab = load_vocabulary(file)
    if as_json:
        echo_json(vocab.to_summary())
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


@app.command()
def schema(name: Annotated[str, typer.Argument(help=f"One of: {', '.join(SCHEMAS)}")]) -> None:
    """Print the JSON Schema of a file format."""
    if name not in SCHEMAS:
        raise InputError(f"unknown schema {name!r}; one of: {', '.join(SCHEMAS)}")
    module, _, attribute = SCHEMAS[name].partition(":")
    model = getattr(importlib.import_module(module), attribute)
    echo_json(model.model_json_schema())


from masquerade.actions.cli import actions_app  # noqa: E402  (a light module: heavy imports inside commands)

app.add_typer(actions_app, name="actions")


def main(argv: list[str] | None = None) -> None:
    """Entry point: bad input ends with its message on stderr and exit status 1, never a traceback."""
    try:
        app(args=argv, prog_name="masquerade")
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        raise SystemExit(1) from None
