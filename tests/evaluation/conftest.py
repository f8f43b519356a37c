"""Helpers for the evaluation tests: write CSV files (`run_cli` is in the tests' root conftest)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import pytest

CsvWriter = Callable[[Sequence[Sequence[object]]], Path]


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
