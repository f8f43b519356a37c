"""The project's own persona test set (`persona_set.yaml`, written before the model was tuned)."""

from __future__ import annotations

from pathlib import Path

from masquerade.persona.offline import build_offline
from masquerade.persona.testset import load_test_set, score_test_set

from .test_infuser import run_cli

SET = Path(__file__).with_name("persona_set.yaml")
TARGET = 0.9


def test_the_embedded_model_meets_the_expected_key_reactions_of_the_test_set(vocab):
    tests = load_test_set(SET, vocab)
    assert len(tests.personas) >= 30
    score = score_test_set(tests, vocab, lambda persona: build_offline(persona, vocab)[0])
    missed = [(r.text, s, r.reactions[s]) for r in score.results for s, ok in r.held.items() if not ok]
    print(f"\npersona test set: {score.held} of {score.expected} expected reactions hold ({score.score:.1%})")
    assert score.score >= TARGET, missed


def test_the_score_command_prints_the_figure(capsys):
    assert run_cli(["persona-test", str(SET)]) == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    assert "expected reactions hold" in last and "on 36 personas" in last


def test_a_bad_test_set_is_one_clear_line(tmp_path, capsys):
    bad = tmp_path / "set.yaml"
    bad.write_text("personas:\n  - text: A cat.\n    expect: {purring: [yawn]}\n")
    assert run_cli(["persona-test", str(bad)]) == 1
    assert "unknown situation 'purring'" in capsys.readouterr().err
