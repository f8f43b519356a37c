"""File input and output shared by every stage: clear errors, atomic writes.

Files people write (vocabulary, behaviour database, scenario, config) are pydantic models. A bad
file becomes one `InputError` whose message names the file and the field, never a traceback.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from masquerade.errors import InputError

ModelT = TypeVar("ModelT", bound=BaseModel)

__all__ = [
    "InputError",
    "atomic_write_bytes",
    "atomic_write_text",
    "format_validation_error",
    "load_model",
    "read_data",
    "read_text",
]


def format_validation_error(error: ValidationError, source: str) -> str:
    """One line per problem, each naming the source and the field path."""
    lines = []
    for problem in error.errors():
        where = ".".join(str(part) for part in problem["loc"]) or "(top level)"
        lines.append(f"{source}: {where}: {problem['msg']}")
    return "\n".join(lines)


def read_text(path: Path) -> str:
    """A UTF-8 file's text; a missing or unreadable file is an `InputError` naming it."""
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"{path}: cannot read: {error}") from None


def read_data(path: Path) -> Any:
    """Parse a JSON or YAML file (chosen by suffix; YAML is a superset, so unknown suffixes use it)."""
    text = read_text(path)
    try:
        if path.suffix == ".json":
            return json.loads(text)
        return yaml.safe_load(text)
    except json.JSONDecodeError as error:
        where = f"line {error.lineno} column {error.colno}"
        raise InputError(f"{path}: invalid JSON at {where}: {error.msg}") from None
    except yaml.YAMLError as error:
        raise InputError(f"{path}: invalid YAML: {error}") from None


def load_model(model: type[ModelT], path: Path) -> ModelT:
    """Read a file into a pydantic model, turning every problem into an `InputError`."""
    data = read_data(path)
    try:
        return model.model_validate(data)
    except ValidationError as error:
        raise InputError(format_validation_error(error, str(path))) from None


def atomic_write_text(path: Path, text: str) -> None:
    """Write through a temporary file in the same folder and rename, so a reader never sees half a file."""
    atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """`atomic_write_text` for binary files (a PNG, say)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.chmod(temporary, path.stat().st_mode & 0o777 if path.exists() else 0o644)
        with os.fdopen(handle, "wb") as file:
            file.write(data)
            file.flush()
            os.fsync(file.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
