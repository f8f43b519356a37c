"""Shared test fixtures: the real third-party data lives in ../shared/data beside the repository."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import pytest

from masquerade.cli import main

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = REPO.parent / "shared" / "data"
CliRunner = Callable[[Sequence[str]], tuple[int, str, str]]


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """`../shared/data` (real mocap, MediaPipe output, IPIP items); never copied into the package."""
    if not SHARED_DATA.is_dir():
        pytest.fail(f"test data not found at {SHARED_DATA}: clone the repository beside shared/")
    return SHARED_DATA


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
