"""What every `masquerade` subcommand shares: the `--json` flag and how JSON is printed."""

from __future__ import annotations

import json
from typing import Annotated

import typer

JsonFlag = Annotated[bool, typer.Option("--json", help="Print JSON instead of tables.")]


def echo_json(data: object) -> None:
    """Indented UTF-8 JSON on stdout; NaN is refused, since strict JSON readers reject it."""
    typer.echo(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False))
