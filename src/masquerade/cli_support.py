"""What every `masquerade` subcommand shares: the `--json` flag, how JSON is printed, number checks."""

from __future__ import annotations

import json
import math
from typing import Annotated, Any

import typer
from typer.core import TyperOption

from masquerade.errors import InputError

JsonFlag = Annotated[bool, typer.Option("--json", help="Print JSON instead of tables.")]


def echo_json(data: object) -> None:
    """Indented UTF-8 JSON on stdout; NaN is refused, since strict JSON readers reject it."""
    typer.echo(json.dumps(data, indent=2, ensure_ascii=False, allow_nan=False))


def positive(param: typer.CallbackParam, value: float | None) -> float | None:
    """An option callback refusing what would run forever, backwards or not at all: nan, ±inf, ≤ 0."""
    if value is not None and not (math.isfinite(value) and value > 0):
        raise InputError(f"{param.opts[0]} must be a positive number, got {value}")
    return value


_display_type_rich = TyperOption.display_type_rich


def _flag_shows_no_type(option: TyperOption, ctx: Any) -> str | None:
    return None if option.is_flag else _display_type_rich(option, ctx)


# typer 0.29 labels every flag `<bool>` in --help, as if it took a value; a flag shows no type.
TyperOption.display_type_rich = _flag_shows_no_type  # type: ignore[method-assign,assignment]
