"""Shared fixtures: the default robot and its library are built once per test session."""

from __future__ import annotations

from pathlib import Path

import pytest

from masquerade.actions.library import ActionLibrary, load_library
from masquerade.actions.robot import RobotModel, load_robot
from masquerade.cli import main

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="session")
def robot() -> RobotModel:
    return load_robot()


@pytest.fixture(scope="session")
def library(robot: RobotModel) -> ActionLibrary:
    return load_library(robot)


@pytest.fixture(scope="session")
def pointer() -> RobotModel:
    return load_robot(DATA / "pointer.yaml")


def run_cli(argv: list[str]) -> int:
    """Run `masquerade ARGV` in-process; the exit status."""
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    return int(exit_info.value.code or 0)
