from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.check import MIDWAY_EVERY
from masquerade.actions.library import ActionLibrary

from .conftest import run_cli


@pytest.mark.slow
def test_actions_check_covers_91_variants_and_every_transition(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(["actions", "check", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["clips"] == 13 and report["variants"] == 91
    assert report["transitions"] > 13 * 12 * 7 * 4  # each whole second of each clip into each other clip
    assert report["violations"] == 0 and report["collisions"] == 0, report["problems"][:5]
    # every MIDWAY_EVERYth transition is left half way too, for a third motion: all clear, so all are
    assert report["from_ways"] == -(-report["transitions"] // MIDWAY_EVERY)
    plan = report["plan_ms"]
    assert 0 < plan["median"] <= plan["p95"] <= plan["max"]  # what choosing a motion costs the loop


def test_export_writes_from_transition_and_to(library: ActionLibrary, tmp_path: Path) -> None:
    out = tmp_path / "bow_to_wave.csv"
    argv = [
        "actions",
        "export",
        "small_bow",
        "wave_hand_small",
        "--yaw",
        "2",
        "--start",
        "1.5",
        "--rate",
        "50",
    ]
    assert run_cli([*argv, "-o", str(out)]) == 0
    with out.open() as file:
        rows = list(csv.reader(file))
    assert rows[0] == ["t", *library.robot.joint_names]
    values = np.array(rows[1:], dtype=float)
    assert values[0, 0] == 0.0 and np.allclose(np.diff(values[:, 0]), 0.02, atol=1e-4)
    wave = library.clip("wave_hand_small", 2)
    assert values[-1, 0] > 1.5 + wave.duration
    assert np.allclose(values[-1, 1:], wave.keyframes[-1], atol=1e-4)
    assert np.allclose(values[0, 1:], library.clip("small_bow", 2).state(0.0)[0], atol=1e-5)
    steps = np.abs(np.diff(values[:, 1:], axis=0)) / 0.02
    assert np.all(steps <= library.robot.max_velocity * 1.001)  # no jump anywhere, the hand-overs included


def test_export_of_an_unknown_motion_is_an_input_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert run_cli(["actions", "export", "dance", "cry", "-o", str(tmp_path / "x.csv")]) == 1
    assert "unknown motion 'dance'" in capsys.readouterr().err
    assert not (tmp_path / "x.csv").exists()


def test_actions_list(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(["actions", "list", "--json"]) == 0
    rows = {row["name"]: row for row in json.loads(capsys.readouterr().out)}
    assert len(rows) == 13 and rows["read_book"]["loop"] and not rows["small_bow"]["loop"]
