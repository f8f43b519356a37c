"""Names a user types: a preset's id or title works wherever a behaviour database file does."""

from __future__ import annotations

import json

import pytest

from masquerade.cli import main


def run(capsys, *args: str) -> tuple[int, str, str]:
    try:
        main(list(args))
        code = 0
    except SystemExit as exited:
        code = int(exited.code or 0)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize("name", ["captain-america", "Captain America (The Avengers)", "captain_america"])
def test_check_and_show_take_a_preset_by_id_or_title(capsys, name):
    code, out, _ = run(capsys, "check", name, "--json")
    assert code == 0 and json.loads(out)["valid"] is True
    code, out, _ = run(capsys, "show", name, "--format", "mermaid")
    assert code == 0 and out.startswith("stateDiagram-v2\n")


def test_a_name_that_is_neither_a_file_nor_a_preset_is_one_line(capsys):
    code, _, err = run(capsys, "check", "captain-amerika")
    assert code == 1 and err.count("\n") == 1
    assert "unknown persona 'captain-amerika'; presets are:" in err and "captain-america" in err


def test_simulate_and_run_take_a_preset_title(capsys, tmp_path):
    code, out, _ = run(
        capsys,
        "simulate",
        "-p",
        "The Cowardly Lion (The Wizard of Oz)",
        "-s",
        "greeting",
        "--seconds",
        "5",
        "--json",
    )
    assert code == 0 and json.loads(out)["decisions"] > 0
    code, _, err = run(capsys, "run", "-p", "Cowardly Lion", "--source", "sim:greeting", "--seconds", "0.5")
    assert code == 0, err


def test_personas_never_cuts_an_id(capsys, monkeypatch):
    from masquerade.persona.presets import PRESETS

    monkeypatch.setenv("COLUMNS", "50")
    code, out, _ = run(capsys, "personas")
    assert code == 0 and all(p.name in out for p in PRESETS)
