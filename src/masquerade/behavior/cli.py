"""`masquerade check` and `masquerade show` (validate and draw a behaviour database), and
`masquerade observe` (perception and turn-taking on a source, without a persona)."""

from __future__ import annotations

import json
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from masquerade.cli_support import echo_json
from masquerade.io import InputError, atomic_write_text
from masquerade.perception.cli import (
    MaxPeopleOption,
    PoseModelOption,
    SecondsOption,
    SourceArgument,
    source_frames,
)
from masquerade.perception.sources import pose_options


class DrawingFormat(StrEnum):
    table = "table"
    mermaid = "mermaid"
    dot = "dot"
    html = "html"


DatabaseArgument = Annotated[str, typer.Argument(help="Behaviour database (JSON) or a preset's name.")]
VocabularyOption = Annotated[
    Path | None, typer.Option("--vocabulary", help="Vocabulary file (default: mask).")
]


def check(
    file: DatabaseArgument,
    vocabulary: VocabularyOption = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the statistics as JSON.")] = False,
) -> None:
    """Validate a behaviour database; print its statistics, or one line per problem and exit 1."""
    from masquerade.behavior.database import statistics
    from masquerade.persona.presets import load_persona
    from masquerade.vocabulary import load_vocabulary

    vocab = load_vocabulary(vocabulary)
    database = load_persona(file, vocab)
    stats = statistics(database, vocab)
    if as_json:
        echo_json({"valid": True, **stats.to_dict()})
        return
    typer.echo(f"{file}: valid behaviour database for {database.persona.name!r}")
    typer.echo(f"  states: {stats.states} ({', '.join(s.name for s in database.states)})")
    typer.echo(f"  reachable from {database.initial_state!r}: {len(stats.reachable)}/{stats.states}")
    if stats.unreachable:
        typer.echo(f"  unreachable: {', '.join(stats.unreachable)}")
    typer.echo(f"  self-loop share: {stats.self_loop_share:.1%}")
    typer.echo(f"  stochastic rows: {stats.stochastic_rows}, mean entropy {stats.mean_entropy_bits:.2f} bits")
    typer.echo(f"  states never left: {', '.join(stats.never_left) or 'none'}")
    if not stats.vocabulary_matches:
        typer.echo(
            f"  note: built for another version of vocabulary {database.vocabulary.name!r} (hash differs)"
        )


def show(
    file: DatabaseArgument,
    drawing: Annotated[DrawingFormat, typer.Option("--format", help="How to draw it.")] = DrawingFormat.table,
    output: Annotated[Path | None, typer.Option("--output", "-o", help="Write to a file.")] = None,
    vocabulary: VocabularyOption = None,
) -> None:
    """Draw the state machine as a table, Mermaid, Graphviz dot or a self-contained HTML page."""
    from masquerade.behavior import render
    from masquerade.persona.presets import load_persona
    from masquerade.vocabulary import load_vocabulary

    vocab = load_vocabulary(vocabulary)
    database = load_persona(file, vocab)
    if drawing is DrawingFormat.table:
        if output is not None:
            raise InputError("--output needs --format mermaid, dot or html")
        from rich.console import Console
        from rich.table import Table

        table = Table(title=f"{database.persona.name}: next states by number of observations")
        for column in ("state", "motion", "face", "next states"):
            table.add_column(column)
        for row in render.table_rows(database, vocab):
            table.add_row(*row)
        Console().print(table)
        return
    renderers = {DrawingFormat.mermaid: render.to_mermaid, DrawingFormat.dot: render.to_dot}
    text = renderers.get(drawing, render.to_html)(database, vocab)
    if output is None:
        typer.echo(text, nl=False)
    else:
        atomic_write_text(output, text)
        typer.echo(f"wrote {output}")


def observe(
    source: SourceArgument,
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object per frame.")] = False,
    seconds: SecondsOption = None,
    pose_model: PoseModelOption = None,
    max_people: MaxPeopleOption = None,
) -> None:
    """Print, per frame and person, the observation, the curiosity and the person of interest."""
    from masquerade.behavior.turn_taking import TurnTaking
    from masquerade.perception.engine import Perception

    perception = Perception()
    turns = TurnTaking()
    for frame in source_frames(source, seconds, pose_options(pose_model, max_people)):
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
