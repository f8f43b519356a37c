"""Helpers for the evaluation tests: write CSV files, run the CLI."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import pytest

from masquerade.cli import main

CsvWriter = Callable[[Sequence[Sequence[object]]], Path]
CliRunner = Callable[[Sequence[str]], tuple[int, str, str]]


@pytest.fixture
def write_csv(tmp_path: Path) -> CsvWriter:
    """Write rows (the first is the header) to a fresh CSV file and return its path."""
    count = 0

    def write(rows: Sequence[Sequence[object]]) -> Path:
        nonlocal count
        count += 1
        path = tmp_path / f"study{count}.csv"
        path.write_text("".join(",".join(str(cell) for cell in row) + "\n" for row in rows), encoding="utf-8")
        return path

    return write


@pytest.fixture
def run_cli(capsys: pytest.CaptureFixture[str]) -> CliRunner:
    """Run `masquerade ARGS` in-process: (exit status, stdout, stderr)."""

    def run(argv: Sequence[str]) -> tuple[int, str, str]:
        try:
            main(list(argv))
            code = 0
        except SystemExit as exit_:
            code = int(exit_.code or 0)
        captured = capsys.readouterr()
        return code, captured.out, captured.err

    return run
