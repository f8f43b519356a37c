"""What every `masquerade` subcommand shares: the `--json` flag, how JSON is printed, and how a
choice among named options is read."""

from __future__ import annotations

import json
from enum import StrEnum
from typing import Annotated, TypeVar

import typer

from masquerade.errors import InputError

ChoiceT = TypeVar("ChoiceT", bound=StrEnum)

JsonFlag = Annotated[bool, typer.Option("--json", help="Print JSON instead of tables.")]


def echo_json(data: object) -> None:
    """Indented UTF-8 JSON on stdout; NaN is refused, since strict JSON readers reject it."""
    typer.echo(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False))


def parse_choice(choices: type[ChoiceT], text: str, what: str) -> ChoiceT:
    """`text` as one of an enum's values; anything else is one `InputError` listing them (typer's
    own enum check would exit with a usage error instead of the house's one line)."""
    try:
        return choices(text)
    except ValueError:
        raise InputError(f"unknown {what} {text!r}; one of: {', '.join(choices)}") from None
