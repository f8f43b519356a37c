from __future__ import annotations

import json

import pytest

from masquerade.behavior.database import save_database
from masquerade.io import InputError
from masquerade.persona.infuser import infuse
from masquerade.persona.presets import PRESETS, load_persona

from .test_infuser import run_cli


def test_the_ten_presets_of_the_paper(vocab):
    names = [p.name for p in PRESETS]
    assert len(names) == 10 and len(set(names)) == 10
    assert {"scrooge", "spock", "minion", "cowardly-lion", "captain-america", "sloth"} <= set(names)
    assert all(p.description for p in PRESETS)


def test_load_persona_by_preset_name_or_by_file(vocab, tmp_path):
    scrooge = load_persona("scrooge", vocab)
    assert scrooge.persona.name.startswith("Ebenezer Scrooge")
    path = tmp_path / "mine.json"
    save_database(infuse("A cheerful greeter.", vocab).database, path)
    assert load_persona(path, vocab).persona.description == "A cheerful greeter."
    assert load_persona(str(path), vocab).initial_state == load_persona(path, vocab).initial_state


def test_an_unknown_persona_lists_the_presets(vocab):
    with pytest.raises(InputError, match="unknown persona 'yoda'; presets are: extroverted-cooperative, "):
        load_persona("yoda", vocab)


def test_cli_lists_presets_and_builds_offline(tmp_path, capsys):
    assert run_cli(["personas", "--json"]) == 0
    listed = json.loads(capsys.readouterr().out)
    assert [p["name"] for p in listed] == [p.name for p in PRESETS]
    output = tmp_path / "lion.json"
    assert run_cli(["infuse", "cowardly-lion", "-o", str(output), "--json", "--explain"]) == 0
    out, err = capsys.readouterr()
    summary = json.loads(out)
    assert summary["calls"] == 0 and "hide_away" in summary["states"]
    assert "neuroticism" in err and json.loads(output.read_text())["provenance"]["backend"] == "offline"


def test_cli_rejects_bad_options_with_one_message(tmp_path, capsys):
    assert run_cli(["infuse", "spock", "-o", str(tmp_path / "x.json"), "--mode", "fast"]) == 1
    assert "unknown mode 'fast'; one of: paper, batched" in capsys.readouterr().err
    assert run_cli(["infuse", "spock", "-o", str(tmp_path / "x.json"), "--backend", "openai"]) == 1
    assert "needs --model" in capsys.readouterr().err
    assert run_cli(["infuse", "spock", "-o", str(tmp_path / "x.json"), "--samples", "3"]) == 1
    assert "--samples needs a language model" in capsys.readouterr().err
    assert not (tmp_path / "x.json").exists()
