"""What every `masquerade` subcommand shares: the `--json` flag, how JSON is printed, how a choice
among named options is read, and number checks."""

from __future__ import annotations

import json
import math
from enum import StrEnum
from typing import Annotated, Any, TypeVar

import typer
from typer.core import TyperOption

from masquerade.errors import InputError

ChoiceT = TypeVar("ChoiceT", bound=StrEnum)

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


def parse_choice(choices: type[ChoiceT], text: str, what: str) -> ChoiceT:
    """`text` as one of an enum's values; anything else is one `InputError` listing them (typer's
    own enum check would exit with a usage error instead of the house's one line)."""
    try:
        return choices(text)
    except ValueError:
        raise InputError(f"unknown {what} {text!r}; one of: {', '.join(choices)}") from None
