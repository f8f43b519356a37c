"""File input and output shared by every stage: clear errors, atomic writes.

Files people write (vocabulary, behaviour database, scenario, config) are pydantic models. A bad
file becomes one `InputError` whose message names the file and the field, never a traceback.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from masquerade.errors import InputError

ModelT = TypeVar("ModelT", bound=BaseModel)

__all__ = [
    "InputError",
    "atomic_write_bytes",
    "atomic_write_text",
    "check_writable",
    "format_validation_error",
    "jsonl_lines",
    "load_model",
    "open_output",
    "read_data",
    "read_text",
    "write_line",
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
    except RecursionError:
        raise InputError(f"{path}: nested too deeply to be a masquerade file") from None


def jsonl_lines(path: Path) -> Iterator[tuple[str, str]]:
    """("file:line", text) of each non-blank line of a JSONL file, read as it goes. A last line cut
    off (no newline and not valid JSON: its writer was killed) is left out with a warning on stderr,
    so a crashed recording is read up to it."""
    path = Path(path)
    try:
        file = path.open("rb")
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error.strerror or error}") from None
    with file:
        for number, raw in enumerate(file, start=1):
            cut = not raw.endswith(b"\n")
            try:
                line = raw.decode("utf-8")
                if cut:
                    json.loads(line)
            except (UnicodeDecodeError, json.JSONDecodeError):
                if not cut:
                    raise InputError(f"{path}:{number}: not UTF-8 text") from None
                if number == 1:
                    raise InputError(f"{path}: not a JSONL file (no whole line)") from None
                print(
                    f"warning: {path}:{number}: the last line is cut off; read up to the line before",
                    file=sys.stderr,
                )
                return
            if line.strip():
                yield f"{path}:{number}", line


def load_model(model: type[ModelT], path: Path) -> ModelT:
    """Read a file into a pydantic model, turning every problem into an `InputError`."""
    data = read_data(path)
    try:
        return model.model_validate(data)
    except ValidationError as error:
        raise InputError(format_validation_error(error, str(path))) from None


def _write_error(path: Path, error: OSError) -> InputError:
    return InputError(f"{path}: cannot write: {error.strerror or error}")


def check_writable(path: Path) -> None:
    """Fail before long work, not after it: the output's folder must take a new file and the path
    must not be a folder. Tried with a real file, since permissions alone miss read-only mounts."""
    path = Path(path)
    if path.is_dir():
        raise InputError(f"{path}: is a folder, not a file")
    if path.exists() and not path.is_file():
        return  # a device or pipe (/dev/stdout, say) is written in place; writing reports errors
    folder = path.resolve().parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        handle, probe = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
        os.close(handle)
        os.unlink(probe)
    except OSError as error:
        raise _write_error(path, error) from None


def open_output(path: Path) -> IO[str]:
    """A file written as it goes (a log, a recording): line-buffered, so a killed process leaves
    every line but the last; a symlink or device is written through, never replaced."""
    path = Path(path)
    check_writable(path)
    try:
        return path.open("w", encoding="utf-8", buffering=1)
    except OSError as error:
        raise _write_error(path, error) from None


def write_line(file: IO[str], line: str) -> None:
    """One line to an `open_output` file; a full disk or a lost file is an `InputError` naming it."""
    try:
        file.write(line + "\n")
    except OSError as error:
        raise _write_error(Path(file.name), error) from None


def atomic_write_text(path: Path, text: str) -> None:
    """Write through a temporary file in the same folder and rename, so a reader never sees half a file."""
    atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """`atomic_write_text` for binary files (a PNG, say). A symlink is followed (its target is
    replaced, the link stays); a device or pipe is written in place, as a rename would replace it."""
    path = Path(path)
    check_writable(path)
    if path.exists() and not path.is_file():
        try:
            with path.open("wb") as file:
                file.write(data)
        except OSError as error:
            raise _write_error(path, error) from None
        return
    target = path.resolve()
    handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        os.chmod(temporary, target.stat().st_mode & 0o777 if target.exists() else 0o644)
        with os.fdopen(handle, "wb") as file:
            file.write(data)
            file.flush()
            os.fsync(file.fileno())
        os.replace(temporary, target)
    except OSError as error:
        Path(temporary).unlink(missing_ok=True)
        raise _write_error(path, error) from None
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
