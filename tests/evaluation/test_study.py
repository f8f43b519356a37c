"""Study analysis: the paper's fit-weighted confusion matrix, two-way ANOVA and MANOVA, bad CSVs."""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pytest

from masquerade.evaluation.study import CHARACTERS, study_anova, study_confusion
from masquerade.io import InputError

CsvWriter = Callable[[Sequence[Sequence[object]]], Path]  # fixtures of conftest.py
CliRunner = Callable[[Sequence[str]], tuple[int, str, str]]

HEADER = ("participant", "shown", "chosen", "fit")
# Seven participants; the expected matrix below is worked out by hand from these rows.
ANSWERS = (
    (1, "Spock", "Scrooge", 80),
    (2, "Spock", "Spock", 60),
    (3, "Spock", "Spock", 20),
    (4, "Scrooge", "Scrooge", 90),
    (5, "Minion", "Minion", 70),
    (6, "Minion", "Cowardly Lion", 30),
    (7, "Cowardly Lion", "Cowardly Lion", 100),
)
_ = None  # a column whose persona nobody was shown (Captain America, Sloth) is undefined
# Rows = chosen, columns = shown, both in the order Lion, Minion, Scrooge, Spock, Captain America, Sloth.
# Spock column: total fit 80+60+20 = 160; Scrooge chosen with 80 → 0.5, Spock with 60+20 → 0.5.
# Minion column: total 100; Minion 70 → 0.7, Lion 30 → 0.3. Scrooge and Lion columns: all on the diagonal.
EXPECTED = (
    (1.0, 0.3, 0.0, 0.0, _, _),
    (0.0, 0.7, 0.0, 0.0, _, _),
    (0.0, 0.0, 1.0, 0.5, _, _),
    (0.0, 0.0, 0.0, 0.5, _, _),
    (0.0, 0.0, 0.0, 0.0, _, _),
    (0.0, 0.0, 0.0, 0.0, _, _),
)
EXPECTED_ACCURACY = 5 / 7  # participants 2, 3, 4, 5, 7 chose what they were shown
EXPECTED_WEIGHTED = (1.0 + 0.7 + 1.0 + 0.5) / 4  # diagonal of the four shown columns


def assert_matrix(actual: object, expected: tuple[tuple[float | None, ...], ...]) -> None:
    assert isinstance(actual, list | tuple)
    assert len(actual) == len(expected)
    for row, want in zip(actual, expected, strict=True):
        assert len(row) == len(want)
        for value, wanted in zip(row, want, strict=True):
            assert (value is None) if wanted is None else value == pytest.approx(wanted)


def test_confusion_matrix_matches_the_hand_computed_one(write_csv: CsvWriter) -> None:
    result = study_confusion(write_csv([HEADER, *ANSWERS]))
    assert result.labels == CHARACTERS
    assert_matrix(result.matrix, EXPECTED)
    assert result.accuracy == pytest.approx(EXPECTED_ACCURACY)
    assert result.weighted_accuracy == pytest.approx(EXPECTED_WEIGHTED)
    assert result.participants == 7


def test_cli_json_gives_the_hand_computed_matrix_and_a_png(
    write_csv: CsvWriter, run_cli: CliRunner, tmp_path: Path
) -> None:
    png = tmp_path / "figures" / "confusion.png"
    code, out, _ = run_cli(
        ["study", "confusion", str(write_csv([HEADER, *ANSWERS])), "--json", "--png", str(png)]
    )
    assert code == 0
    data = json.loads(out)
    assert data["labels"] == list(CHARACTERS)
    assert_matrix(data["matrix"], EXPECTED)
    assert data["accuracy"] == pytest.approx(EXPECTED_ACCURACY)
    assert data["weighted_accuracy"] == pytest.approx(EXPECTED_WEIGHTED)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in png.parent.iterdir()] == ["confusion.png"]  # no temporary file left


def test_cli_table_prints_accuracy(write_csv: CsvWriter, run_cli: CliRunner) -> None:
    code, out, _ = run_cli(["study", "confusion", str(write_csv([HEADER, *ANSWERS]))])
    assert code == 0
    assert "accuracy 71.4%" in out
    assert "weighted accuracy 80.0%" in out


def test_fit_weighting_changes_the_matrix(write_csv: CsvWriter) -> None:
    """One confident wrong answer outweighs two unsure right ones: 90 / (90 + 10 + 10)."""
    rows = [HEADER, (1, "Spock", "Scrooge", 90), (2, "Spock", "Spock", 10), (3, "Spock", "Spock", 10)]
    result = study_confusion(write_csv(rows))
    spock, scrooge = CHARACTERS.index("Spock"), CHARACTERS.index("Scrooge")
    assert result.matrix[scrooge][spock] == pytest.approx(90 / 110)
    assert result.accuracy == pytest.approx(2 / 3)
    assert result.weighted_accuracy == pytest.approx(20 / 110)


def test_a_shown_persona_with_zero_total_fit_is_undefined(write_csv: CsvWriter) -> None:
    rows = [HEADER, (1, "Spock", "Spock", 0), (2, "Minion", "Minion", 50)]
    result = study_confusion(write_csv(rows))
    spock, minion = CHARACTERS.index("Spock"), CHARACTERS.index("Minion")
    assert all(row[spock] is None for row in result.matrix)
    assert result.weighted_accuracy == pytest.approx(1.0)  # only Minion's column counts
    assert result.accuracy == 1.0
    assert result.matrix[minion][minion] == 1.0


def test_names_match_without_case_or_extra_spaces_and_by_alias(write_csv: CsvWriter) -> None:
    rows = [
        HEADER,
        (1, "spock", " SCROOGE ", 50),
        (2, "cowardly  lion", "The Cowardly Lion from The Wizard of OZ", 50),
        (3, "Minions", "MM", 50),
    ]
    result = study_confusion(write_csv(rows))
    lion, minion = CHARACTERS.index("Cowardly Lion"), CHARACTERS.index("Minion")
    assert result.labels == CHARACTERS
    assert result.matrix[CHARACTERS.index("Scrooge")][CHARACTERS.index("Spock")] == 1.0
    assert result.matrix[lion][lion] == 1.0
    assert result.matrix[minion][minion] == 1.0
    assert result.accuracy == pytest.approx(2 / 3)


def test_a_file_without_the_six_characters_uses_its_own_labels(write_csv: CsvWriter) -> None:
    rows = [HEADER, (1, "warm", "warm", 80), (2, "cold", "warm", 40), (3, "cold", "cold", 40)]
    result = study_confusion(write_csv(rows))
    assert result.labels == ("cold", "warm")
    assert_matrix(result.matrix, ((0.5, 0.0), (0.5, 1.0)))


def test_labels_option_sets_the_order(write_csv: CsvWriter, run_cli: CliRunner) -> None:
    path = write_csv([HEADER, (1, "Spock", "Scrooge", 80), (2, "Scrooge", "Scrooge", 50)])
    code, out, _ = run_cli(["study", "confusion", str(path), "--labels", "Spock,Scrooge", "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["labels"] == ["Spock", "Scrooge"]
    assert_matrix(data["matrix"], ((0.0, 0.0), (1.0, 1.0)))


# Every bad file: the message names the file and, where there is one, the row (header = row 1).
BAD_CONFUSION = {
    "missing column": ([("participant", "shown", "chosen"), (1, "Spock", "Spock")], "missing column fit"),
    "header only": ([HEADER], "no data rows"),
    "non-numeric fit": (
        [HEADER, *ANSWERS[:2], (3, "Spock", "Spock", "high")],
        "row 4: fit 'high' is not a number",
    ),
    "fit above 100": ([HEADER, (1, "Spock", "Spock", 120)], "row 2: fit 120 is outside 0..100"),
    "negative fit": ([HEADER, (1, "Spock", "Spock", -5)], "row 2: fit -5 is outside 0..100"),
    "nan fit": ([HEADER, (1, "Spock", "Spock", "nan")], "row 2: fit 'nan' is not a finite number"),
    "misspelt character": (
        [HEADER, *ANSWERS[:3], (4, "Spock", "Scroge", 50)],
        "row 5: unknown persona 'Scroge' in column chosen",
    ),
    "empty cell": ([HEADER, (1, "Spock", "", 50)], "row 2: empty chosen"),
    "participant twice": (
        [HEADER, *ANSWERS[:3], (2, "Minion", "Minion", 50)],
        "row 5: participant '2' is already on row 3",
    ),
    "short row": ([HEADER, (1, "Spock", "Spock")], "row 2: 3 values, the header has 4"),
}


@pytest.mark.parametrize("case", list(BAD_CONFUSION))
def test_bad_confusion_csv_names_file_and_row(case: str, write_csv: CsvWriter, run_cli: CliRunner) -> None:
    rows, message = BAD_CONFUSION[case]
    path = write_csv(rows)
    with pytest.raises(InputError) as error:
        study_confusion(path)
    assert str(error.value).startswith(str(path))
    assert message in str(error.value)
    code, out, err = run_cli(["study", "confusion", str(path)])
    assert (code, out) == (1, "")
    assert message in err


def test_empty_file_is_an_input_error(tmp_path: Path) -> None:
    path = tmp_path / "empty.csv"
    path.write_text("")
    with pytest.raises(InputError, match=r"empty\.csv: empty file; expected the columns participant"):
        study_confusion(path)


def test_missing_and_binary_files_are_input_errors(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such file"):
        study_confusion(tmp_path / "absent.csv")
    binary = tmp_path / "binary.csv"
    binary.write_bytes(b"participant,shown,chosen,fit\n1,\xff\xfe,Spock,5\n")
    with pytest.raises(InputError, match="not UTF-8"):
        study_confusion(binary)


def test_persona_outside_the_given_labels_names_row_and_column(write_csv: CsvWriter) -> None:
    path = write_csv([HEADER, (1, "Spock", "Spock", 50), (2, "Minion", "Spock", 50)])
    with pytest.raises(
        InputError, match=r"row 3: unknown persona 'Minion' in column shown; known: Spock, Scrooge"
    ):
        study_confusion(path, ["Spock", "Scrooge"])
    with pytest.raises(InputError, match="distinct"):
        study_confusion(path, ["Spock", "spock"])


RATING_HEADER = ("participant", "extroversion", "agreeableness", "e_score", "a_score", "satisfaction")
CELLS = [(e, a) for e in ("extroverted", "introverted") for a in ("agreeable", "disagreeable")]


def ratings(
    rng: np.random.Generator, per_cell: int, e_effect: float, a_effect: float
) -> list[tuple[object, ...]]:
    """A synthetic phase-1 study: scores 50 ± effect/2 by persona, plus N(0, 10) noise."""
    rows: list[tuple[object, ...]] = [RATING_HEADER]
    for extroversion, agreeableness in CELLS:
        e_sign = 0.5 if extroversion == "extroverted" else -0.5
        a_sign = 0.5 if agreeableness == "agreeable" else -0.5
        for _ in range(per_cell):
            e_score, a_score, satisfaction = 50 + rng.normal(0, 10, size=3)
            rows.append(
                (
                    len(rows),
                    extroversion,
                    agreeableness,
                    round(e_score + e_sign * e_effect, 3),
                    round(a_score + a_sign * a_effect, 3),
                    round(satisfaction, 3),
                )
            )
    return rows


def test_anova_finds_a_strong_main_effect(write_csv: CsvWriter) -> None:
    result = study_anova(write_csv(ratings(np.random.default_rng(7), 13, e_effect=25, a_effect=25)))
    assert result["participants"] == 52
    e_extroversion = result["anova"]["e_score"]["extroversion"]
    a_agreeableness = result["anova"]["a_score"]["agreeableness"]
    assert e_extroversion["p"] < 1e-6
    assert a_agreeableness["p"] < 1e-6
    assert (e_extroversion["df"], e_extroversion["df_residual"]) == (1, 48)  # the paper's F(1, 48)
    for test in (e_extroversion, a_agreeableness):  # partial η² = F·df / (F·df + df_residual)
        f = test["F"]
        assert test["partial_eta2"] == pytest.approx(f / (f + 48))
        assert test["partial_eta2"] > 0.3
    assert result["anova"]["satisfaction"]["extroversion"]["p"] > 0.05
    manova = result["manova"]["effects"]
    assert manova["extroversion"]["pillai_trace"]["p"] < 1e-6
    assert manova["agreeableness"]["wilks_lambda"]["p"] < 1e-6
    assert manova["extroversion"]["pillai_trace"]["num_df"] == 2


def test_anova_on_pure_noise_finds_nothing(write_csv: CsvWriter) -> None:
    result = study_anova(write_csv(ratings(np.random.default_rng(11), 13, e_effect=0, a_effect=0)))
    p_values = [test["p"] for effects in result["anova"].values() for test in effects.values()]
    p_values += [tests["pillai_trace"]["p"] for tests in result["manova"]["effects"].values()]
    assert len(p_values) == 12
    assert min(p_values) > 0.05


def test_type_two_and_three_agree_on_a_balanced_design_only(write_csv: CsvWriter) -> None:
    rows = ratings(np.random.default_rng(3), 10, e_effect=10, a_effect=10)
    balanced = write_csv(rows)
    type_2, type_3 = study_anova(balanced, ss_type=2), study_anova(balanced, ss_type=3)
    assert type_2["sum_of_squares"] == "type II" and type_3["sum_of_squares"] == "type III"
    for score in ("e_score", "a_score"):
        for effect in ("extroversion", "agreeableness"):
            assert type_2["anova"][score][effect]["F"] == pytest.approx(type_3["anova"][score][effect]["F"])
    unbalanced = write_csv(rows[:-8])  # drop 8 of the 10 last-cell participants
    type_2, type_3 = study_anova(unbalanced, ss_type=2), study_anova(unbalanced, ss_type=3)
    f2, f3 = (t["anova"]["e_score"]["agreeableness"]["F"] for t in (type_2, type_3))
    assert not math.isclose(f2, f3, rel_tol=1e-6)


def test_cli_anova_json_shape(write_csv: CsvWriter, run_cli: CliRunner) -> None:
    path = write_csv(ratings(np.random.default_rng(5), 6, e_effect=20, a_effect=0))
    code, out, _ = run_cli(["study", "anova", str(path), "--json"])
    assert code == 0
    data = json.loads(out)
    assert set(data["anova"]) == {"e_score", "a_score", "satisfaction"}
    for effects in data["anova"].values():
        assert set(effects) == {"extroversion", "agreeableness", "extroversion:agreeableness"}
        for test in effects.values():
            assert {"F", "p", "partial_eta2"} <= set(test)
    assert data["manova"]["dependent"] == ["e_score", "a_score"]
    assert set(data["manova"]["effects"]) == {"extroversion", "agreeableness", "extroversion:agreeableness"}
    code, out, _ = run_cli(["study", "anova", str(path)])
    assert code == 0 and "partial η²" in out and "MANOVA" in out


def bad_ratings() -> dict[str, tuple[list[tuple[object, ...]], str]]:
    good = ratings(np.random.default_rng(1), 3, e_effect=0, a_effect=0)
    one_level = [good[0], *((*row[:1], "extroverted", *row[2:]) for row in good[1:])]
    missing_cell = [row for row in good if row[1:3] != ("introverted", "disagreeable")]
    return {
        "missing column": ([row[:5] for row in good], "missing column satisfaction"),
        "non-numeric score": (
            [*good[:3], (*good[3][:4], "n/a", *good[3][5:])],
            "row 4: a_score 'n/a' is not a number",
        ),
        "empty factor": ([*good[:2], (good[2][0], "", *good[2][2:])], "row 3: empty extroversion"),
        "one level": (one_level, "extroversion has the one level 'extroverted'"),
        "missing combination": (
            missing_cell,
            "no participant has extroversion='introverted' and agreeableness=",
        ),
        "no residual": (
            [good[0], good[1], good[4], good[7], good[10]],
            "4 participants in 4 groups leave no residual",
        ),
    }


@pytest.mark.parametrize("case", list(bad_ratings()))
def test_bad_ratings_csv_is_an_input_error(case: str, write_csv: CsvWriter, run_cli: CliRunner) -> None:
    rows, message = bad_ratings()[case]
    path = write_csv(rows)
    with pytest.raises(InputError) as error:
        study_anova(path)
    assert str(error.value).startswith(str(path))
    assert message in str(error.value)
    code, _, err = run_cli(["study", "anova", str(path)])
    assert code == 1 and message in err


def test_unknown_sum_of_squares_type_is_refused(write_csv: CsvWriter) -> None:
    with pytest.raises(InputError, match="sum of squares type 1"):
        study_anova(write_csv(ratings(np.random.default_rng(1), 3, e_effect=0, a_effect=0)), ss_type=1)


def test_a_missing_extra_says_how_to_install_it(
    monkeypatch: pytest.MonkeyPatch, write_csv: CsvWriter
) -> None:
    monkeypatch.setitem(sys.modules, "statsmodels", None)  # makes `import statsmodels` fail
    path = write_csv(ratings(np.random.default_rng(1), 3, e_effect=0, a_effect=0))
    with pytest.raises(InputError, match=r"needs statsmodels: install masquerade\[evaluation\]"):
        study_anova(path)


def test_preset_ids_and_titles_name_the_characters(write_csv: CsvWriter, run_cli: CliRunner) -> None:
    rows = [
        HEADER,
        (1, "captain-america", "Captain America", 80),
        (2, "cowardly-lion", "The Cowardly Lion (The Wizard of Oz)", 60),
        (3, "Flash the sloth (Zootopia)", "spock", 40),
    ]
    path = write_csv(rows)
    result = study_confusion(path)
    captain, lion, sloth = (CHARACTERS.index(name) for name in ("Captain America", "Cowardly Lion", "Sloth"))
    assert result.labels == CHARACTERS and result.accuracy == pytest.approx(2 / 3)
    assert result.matrix[captain][captain] == result.matrix[lion][lion] == 1.0
    assert result.matrix[CHARACTERS.index("Spock")][sloth] == 1.0
    code, out, _ = run_cli(
        ["study", "confusion", str(path), "--labels", "captain-america,cowardly-lion,sloth,spock", "--json"]
    )
    assert code == 0 and json.loads(out)["labels"] == ["captain-america", "cowardly-lion", "sloth", "spock"]
