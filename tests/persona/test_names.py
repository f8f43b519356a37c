"""Names a user types: a preset's id or title works wherever a behaviour database file does."""

from __future__ import annotations

import json

import pytest


@pytest.mark.parametrize("name", ["captain-america", "Captain America (The Avengers)", "captain_america"])
def test_check_and_show_take_a_preset_by_id_or_title(run_cli, name):
    code, out, _ = run_cli(["check", name, "--json"])
    assert code == 0 and json.loads(out)["valid"] is True
    code, out, _ = run_cli(["show", name, "--format", "mermaid"])
    assert code == 0 and out.startswith("stateDiagram-v2\n")


def test_a_name_that_is_neither_a_file_nor_a_preset_is_one_line(run_cli):
    code, _, err = run_cli(["check", "captain-amerika"])
    assert code == 1 and err.count("\n") == 1
    assert "unknown persona 'captain-amerika'; presets are:" in err and "captain-america" in err


def test_simulate_and_run_take_a_preset_title(run_cli):
    lion = "The Cowardly Lion (The Wizard of Oz)"
    code, out, _ = run_cli(["simulate", "-p", lion, "-s", "greeting", "--seconds", "5", "--json"])
    assert code == 0 and json.loads(out)["decisions"] > 0
    code, _, err = run_cli(["run", "-p", "Cowardly Lion", "--source", "sim:greeting", "--seconds", "0.5"])
    assert code == 0, err


def test_personas_never_cuts_an_id(run_cli, monkeypatch):
    from masquerade.persona.presets import PRESETS

    monkeypatch.setenv("COLUMNS", "50")
    code, out, _ = run_cli(["personas"])
    assert code == 0 and all(p.name in out for p in PRESETS)
