import json
import math
from pathlib import Path

import pytest

from masquerade.behavior.database import (
    BehaviorDatabase,
    find_problems,
    load_database,
    save_database,
    statistics,
)
from masquerade.cli import main
from masquerade.io import InputError

WAVING_FAR = "raised_hands=1;distance=far;gaze=gaze;hand_velocity=waving;approaching=static"


def test_example_is_valid(example, vocabulary):
    assert find_problems(example, vocabulary) == []
    stats = statistics(example, vocabulary)
    assert stats.states == 5
    assert stats.unreachable == ()
    assert stats.stochastic_rows == 0 and stats.mean_entropy_bits == 0.0
    assert 0.0 < stats.self_loop_share < 1.0
    assert stats.vocabulary_matches


def test_statistics_of_a_stochastic_absorbing_machine(example_data, vocabulary):
    for observation in example_data["transitions"]["read_book"]:
        example_data["transitions"]["read_book"][observation] = "read_book"
    example_data["transitions"]["look_around"][WAVING_FAR] = {"small_bow": 0.5, "hide_away": 0.5}
    database = BehaviorDatabase.model_validate(example_data)
    stats = statistics(database, vocabulary)
    assert stats.reachable == ("read_book",)
    assert set(stats.unreachable) == {"look_around", "small_bow", "wave_hand_small", "hide_away"}
    assert stats.never_left == ("read_book",)
    assert stats.stochastic_rows == 1 and math.isclose(stats.mean_entropy_bits, 1.0)


def test_save_and_load_round_trip(example, vocabulary, tmp_path: Path):
    path = tmp_path / "db.json"
    save_database(example, path)
    assert load_database(path, vocabulary) == example


@pytest.mark.parametrize(
    ("mutate", "expected"),
    [
        (
            lambda d: d["transitions"]["small_bow"].pop(WAVING_FAR),
            f"state 'small_bow', observation '{WAVING_FAR}': missing",
        ),
        (
            lambda d: d["transitions"]["small_bow"].__setitem__(WAVING_FAR, "dance"),
            "next state 'dance' does not exist",
        ),
        (
            lambda d: d["transitions"]["small_bow"].__setitem__(
                WAVING_FAR, {"read_book": 0.5, "hide_away": 0.2}
            ),
            "probabilities sum to 0.7, not 1",
        ),
        (
            lambda d: d["transitions"]["small_bow"].__setitem__(
                WAVING_FAR, {"read_book": 1.5, "hide_away": -0.5}
            ),
            "probabilities must be finite and >= 0",
        ),
        (lambda d: d["transitions"]["small_bow"].__setitem__(WAVING_FAR, {}), "empty probability row"),
        (
            lambda d: d["transitions"]["small_bow"].__setitem__(WAVING_FAR, {"read_book": True}),
            "read_book: Input should be a valid number",
        ),
        (
            lambda d: d["transitions"]["small_bow"].__setitem__(WAVING_FAR, {"read_book": "1.0"}),
            "read_book: Input should be a valid number",
        ),
        (lambda d: d.__setitem__("initial_state", "sleep"), "initial_state 'sleep' is not a state"),
        (
            lambda d: d["states"][0].__setitem__("face", "grin"),
            "state 'read_book': face 'grin' is not in the vocabulary",
        ),
        (
            lambda d: d["states"][1].__setitem__("motion", "moonwalk"),
            "motion 'moonwalk' is not in the vocabulary",
        ),
        (lambda d: d["transitions"].pop("hide_away"), "state 'hide_away': no transitions"),
        (
            lambda d: d["transitions"]["hide_away"].__setitem__("raised_hands=3", "read_book"),
            "not in the vocabulary",
        ),
    ],
)
def test_problems_name_state_and_observation(
    example_data, vocabulary, tmp_path: Path, mutate, expected, capsys
):
    mutate(example_data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(example_data))
    with pytest.raises(InputError, match=r"bad\.json"):
        load_database(path, vocabulary)
    with pytest.raises(SystemExit) as exit_info:
        main(["check", str(path)])
    assert exit_info.value.code == 1
    err = capsys.readouterr().err
    assert expected in err
    assert "Traceback" not in err


def test_check_reports_every_problem_on_its_own_line(example_data, tmp_path: Path, capsys):
    example_data["transitions"]["small_bow"].pop(WAVING_FAR)
    example_data["transitions"]["hide_away"][WAVING_FAR] = "dance"
    path = tmp_path / "two.json"
    path.write_text(json.dumps(example_data))
    with pytest.raises(SystemExit):
        main(["check", str(path)])
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 2
    assert "small_bow" in lines[0] and "hide_away" in lines[1]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ('{"format": "masquerade.behavior/1", "states": [', "invalid JSON at line 1"),
        ("[]", "Input should be a valid dictionary"),
        ('{"format": "other/2"}', "format: Input should be 'masquerade.behavior/1'"),
    ],
)
def test_check_rejects_broken_files(tmp_path: Path, text, expected, capsys):
    path = tmp_path / "broken.json"
    path.write_text(text)
    with pytest.raises(SystemExit) as exit_info:
        main(["check", str(path)])
    assert exit_info.value.code == 1
    err = capsys.readouterr().err
    assert expected in err and "Traceback" not in err


def test_check_missing_file(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["check", "/nonexistent/db.json"])
    assert exit_info.value.code == 1
    assert "no such file" in capsys.readouterr().err


def test_check_valid_file_prints_statistics(tmp_path: Path, example, capsys):
    path = tmp_path / "db.json"
    save_database(example, path)
    with pytest.raises(SystemExit) as exit_info:
        main(["check", str(path), "--json"])
    assert exit_info.value.code == 0
    stats = json.loads(capsys.readouterr().out)
    assert stats["valid"] and stats["states"] == 5 and len(stats["reachable"]) == 5


@pytest.mark.parametrize("drawing", ["mermaid", "dot", "html"])
def test_show_draws_every_state_and_edge(tmp_path: Path, example, vocabulary, drawing, capsys):
    path = tmp_path / "db.json"
    save_database(example, path)
    with pytest.raises(SystemExit):
        main(["show", str(path), "--format", drawing])
    text = capsys.readouterr().out
    for state in example.states:
        assert state.name in text
    if drawing == "mermaid":
        assert text.startswith("stateDiagram-v2") and "[*] --> read_book" in text
        assert "read_book --> hide_away" in text
    if drawing == "dot":
        assert '"read_book" -> "hide_away"' in text
    if drawing == "html":
        assert (
            "<svg" in text and "<script" not in text and "http" not in text.replace("http://www.w3.org", "")
        )
        assert text.count("<tr><td>") == 5 * len(vocabulary.observation_keys)


def test_show_table(tmp_path: Path, example, capsys):
    path = tmp_path / "db.json"
    save_database(example, path)
    with pytest.raises(SystemExit):
        main(["show", str(path)])
    out = capsys.readouterr().out
    assert "read_book (initial)" in out and "hide_away" in out


def test_schema_command(capsys):
    with pytest.raises(SystemExit):
        main(["schema", "behavior"])
    schema = json.loads(capsys.readouterr().out)
    assert set(schema["required"]) >= {"persona", "vocabulary", "states", "initial_state", "transitions"}


def test_show_dot_quotes_a_persona_name_with_quotes(tmp_path: Path, example_data, capsys):
    example_data["persona"]["name"] = 'The "Boss" \\ 2'
    path = tmp_path / "db.json"
    path.write_text(json.dumps(example_data))
    with pytest.raises(SystemExit):
        main(["show", str(path), "--format", "dot"])
    first = capsys.readouterr().out.splitlines()[0]
    assert first == 'digraph "The \\"Boss\\" \\\\ 2" {'
