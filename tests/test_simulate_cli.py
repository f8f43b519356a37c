"""`masquerade simulate`: the headless run people script, reproducible for a seed."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from masquerade.cli import main
from masquerade.events import DecisionEvent, read_event_log


def simulate(capsys, *args: str) -> dict:
    with pytest.raises(SystemExit) as exit_info:
        main(["simulate", *args, "--json"])
    assert exit_info.value.code == 0
    return json.loads(capsys.readouterr().out)


def test_same_seed_same_summary_and_log(capsys, tmp_path: Path):
    args = ("--persona", "minion", "--scenario", "two_people", "--seed", "5", "--log")
    first, again = (simulate(capsys, *args, str(tmp_path / name)) for name in ("a.jsonl", "b.jsonl"))
    for summary in (first, again):
        assert summary.pop("wall_seconds") > 0
        summary.pop("speed")
    assert first == again
    assert (tmp_path / "a.jsonl").read_bytes() == (tmp_path / "b.jsonl").read_bytes()
    assert set(first) >= {"reaction_latency_ms", "decisions", "states_visited", "sim_seconds"}
    assert first["reaction_latency_ms"]["median"] <= 1000 / 30 + 10
    assert len(first["decisions_per_person"]) >= 2, "both visitors get decisions"
    logged = [e for e in read_event_log(tmp_path / "a.jsonl") if isinstance(e, DecisionEvent)]
    assert len(logged) == first["decisions"]
    assert first["states_visited"] == list(dict.fromkeys(e.state for e in logged))


def test_seconds_cuts_the_run_short(capsys):
    summary = simulate(capsys, "--persona", "scrooge", "--scenario", "cafe", "--seconds", "10")
    assert 10.0 <= summary["sim_seconds"] < 13.0, "stops at 10 s, then the robot goes to rest"


def test_unknown_persona_and_scenario_are_clear_errors(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["simulate", "--persona", "napoleon", "--scenario", "greeting"])
    assert exit_info.value.code == 1
    assert "napoleon" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_info:
        main(["simulate", "--persona", "minion", "--scenario", "circus"])
    assert exit_info.value.code == 1
    err = capsys.readouterr().err
    assert "circus" in err and "greeting" in err


def test_a_log_replays_in_the_view(capsys, tmp_path: Path):
    log = tmp_path / "run.jsonl"
    simulate(capsys, "--persona", "spock", "--scenario", "greeting", "--seconds", "4", "--log", str(log))
    with pytest.raises(SystemExit) as exit_info:
        main(["replay", str(log), "--exit", "--speed", "1000", "--port", "0"])
    assert exit_info.value.code == 0
    lines = sum(1 for line in log.read_text().splitlines() if line.strip())
    assert f"{lines} events played" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("persona", "scenario", "seed"), [("minion", "two_people", "1"), ("scrooge", "cafe", "3")]
)
def test_the_metrics_of_the_log_are_the_runs_own(capsys, tmp_path: Path, persona, scenario, seed):
    """The log tells the run's whole story: thinned joints keep every motion start and the run's end."""
    log = tmp_path / "run.jsonl"
    summary = simulate(
        capsys, "--persona", persona, "--scenario", scenario, "--seed", seed, "--log", str(log)
    )
    with pytest.raises(SystemExit) as exit_info:
        main(["metrics", str(log), "--json"])
    assert exit_info.value.code == 0
    from_log = json.loads(capsys.readouterr().out)
    assert from_log.pop("log") == str(log)
    assert from_log == summary["metrics"]


@pytest.mark.slow
def test_run_says_what_runs_its_watchdog_events_and_a_summary(capsys, tmp_path: Path):
    scenario = tmp_path / "hiccup.yaml"
    scenario.write_text(
        "name: hiccup\nduration: 10\ngaps: [{start: 0.5, end: 1.5}]\n"
        "visitors: [{id: ana, timeline: [{at: 0.0, do: enter, distance: 1.2, duration: 0.5}]}]\n"
    )
    with pytest.raises(SystemExit) as exit_info:
        main(["run", "--persona", "minion", "--source", f"sim:{scenario}", "--seconds", "2.5"])
    assert exit_info.value.code == 0
    out, err = capsys.readouterr()
    first, *_, last = out.splitlines()
    assert (
        first
        == f"masquerade run: A Minion (Despicable Me) watching sim:{scenario}, commanding sim; Ctrl-C to stop"
    )
    assert "watchdog lost: no frame for 0.5 s" in err and "watchdog resumed" in err
    # --seconds ends the run, then the robot goes to rest: it stops after 2.5 s, long before the scenario's end.
    stopped = re.fullmatch(
        r"masquerade run: stopped after ([\d.]+) s; .*; the loop was at most (\d+) ms late", last
    )
    assert stopped is not None and 2.5 <= float(stopped[1]) < 10.0
    assert "watchdog lost 1 / resumed 1" in last


def test_help_shows_no_value_after_a_flag(capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "150")
    with pytest.raises(SystemExit):
        main(["run", "--help"])
    lines = {line.split()[1]: line for line in capsys.readouterr().out.splitlines() if "--" in line}
    assert "<" not in lines["--viewer"] and "<" not in lines["--help"]
    assert "<int>" in lines["--port"], "options that take a value still show its type"
