"""Analysis of a real user study of robot personas, as in section V of the paper (Park et al., 2024).

Two questionnaires, one CSV row per participant:

- character recognition (S5: which character is the robot most like; S6: how well it fits, 0-100):
  columns `participant, shown, chosen, fit` → the paper's fit-weighted confusion matrix, the plain
  and weighted accuracy and a heat map;
- personality recognition (S1-S3, 0-100): columns `participant, extroversion, agreeableness,
  e_score, a_score, satisfaction` (the first two are the persona shown, e.g. `extroverted`,
  `agreeable`) → a two-way ANOVA for each score and the two-way MANOVA of (e_score, a_score).

CSV rows are numbered as a spreadsheet shows them (the header is row 1); every problem is an
`InputError` naming the file and the row.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from masquerade.errors import require_extra
from masquerade.io import InputError, atomic_write_bytes
from masquerade.persona.presets import CHARACTERS as PAPER_CHARACTERS

if TYPE_CHECKING:
    import pandas

# The choices of question S5, by the study's names (the table is `persona.presets.CHARACTERS`).
CHARACTERS = tuple(character.label for character in PAPER_CHARACTERS)
CONFUSION_COLUMNS = ("participant", "shown", "chosen", "fit")
RATING_COLUMNS = ("participant", "extroversion", "agreeableness", "e_score", "a_score", "satisfaction")
FACTORS = ("extroversion", "agreeableness")
SCORES = ("e_score", "a_score", "satisfaction")
MANOVA_SCORES = ("e_score", "a_score")  # the paper's MANOVA is on S1 and S2; S3 gets its own ANOVA
FIT_RANGE = (0.0, 100.0)
SS_TYPES = (2, 3)

Row = tuple[int, dict[str, str]]


def read_table(path: Path, columns: Sequence[str]) -> list[Row]:
    """The data rows of a CSV file as (row number, {column: text}) for the columns asked for.

    Column names match without case or surrounding spaces; other columns are ignored; blank
    lines are skipped; an empty cell in a wanted column is an error, and so is a participant
    named twice (the paper's studies are between-subjects: k indexes participants).
    """
    path = Path(path)
    rows: list[Row] = []
    line = 1
    try:
        with path.open(encoding="utf-8-sig", newline="") as file:  # -sig: spreadsheets write a BOM
            reader = csv.reader(file)
            header = [name.strip().casefold() for name in next(reader, [])]
            if not any(header):
                raise InputError(f"{path}: empty file; expected the columns {', '.join(columns)}")
            missing = [column for column in columns if column not in header]
            if missing:
                found = ", ".join(name for name in header if name)
                raise InputError(f"{path}: missing column {', '.join(missing)} (found: {found})")
            twice = [column for column in columns if header.count(column) > 1]
            if twice:
                raise InputError(f"{path}: column {', '.join(twice)} appears more than once")
            index = {column: header.index(column) for column in columns}
            for record in reader:
                line = reader.line_num
                if not any(cell.strip() for cell in record):
                    continue
                if len(record) != len(header):
                    raise InputError(
                        f"{path}: row {line}: {len(record)} values, the header has {len(header)}"
                    )
                values = {column: record[i].strip() for column, i in index.items()}
                empty = [column for column, value in values.items() if not value]
                if empty:
                    raise InputError(f"{path}: row {line}: empty {', '.join(empty)}")
                rows.append((line, values))
    except FileNotFoundError:
        raise InputError(f"{path}: no such file") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not UTF-8 text") from None
    except csv.Error as error:
        raise InputError(f"{path}: row {line + 1}: {error}") from None
    except OSError as error:
        raise InputError(f"{path}: cannot read: {error.strerror}") from None
    if not rows:
        raise InputError(f"{path}: no data rows under the header")
    if "participant" in columns:
        first_row: dict[str, int] = {}
        for line, values in rows:
            participant = values["participant"]
            if participant in first_row:
                raise InputError(
                    f"{path}: row {line}: participant {participant!r} is already on row "
                    f"{first_row[participant]} (a between-subjects study has one row per participant)"
                )
            first_row[participant] = line
    return rows


def parse_number(
    path: Path, line: int, column: str, text: str, limits: tuple[float, float] | None = None
) -> float:
    """A finite number from a cell, optionally within inclusive limits."""
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"{path}: row {line}: {column} {text!r} is not a number") from None
    if not math.isfinite(value):
        raise InputError(f"{path}: row {line}: {column} {text!r} is not a finite number")
    if limits is not None and not limits[0] <= value <= limits[1]:
        raise InputError(f"{path}: row {line}: {column} {text} is outside {limits[0]:g}..{limits[1]:g}")
    return value


def _label_key(name: str) -> str:
    """Labels match without case, with hyphens or underscores for spaces and runs of spaces collapsed:
    `cowardly-lion` (the preset's id) and `cowardly  lion` are `Cowardly Lion`."""
    return " ".join(name.replace("-", " ").replace("_", " ").split()).casefold()


def _preset_titles(labels: Sequence[str]) -> dict[str, str]:
    """The title of each label that names a preset (`Captain America (The Avengers)`) → that label."""
    from masquerade.persona.presets import find_preset

    found = ((label, find_preset(label)) for label in labels)
    return {_label_key(p.title): label for label, p in found if p is not None}


def resolve_labels(
    path: Path, rows: Sequence[Row], labels: Sequence[str] | None
) -> tuple[tuple[str, ...], dict[str, str]]:
    """The personas of a recognition study, and each accepted spelling (as `_label_key`) → label.

    - `labels` given: exactly those, in that order;
    - otherwise, when any answer names one of the six `CHARACTERS` (or an alias: the S5 option
      text, the figure's two-letter code), the study is the paper's and its labels are the six,
      so a misspelt character is caught, not taken for a seventh;
    - otherwise the labels are those in the file, sorted.

    A `shown` or `chosen` outside the labels is an unknown persona: an `InputError` naming its row.
    """
    names = [values[column] for _, values in rows for column in ("shown", "chosen")]
    paper = {_label_key(alias): c.label for c in PAPER_CHARACTERS for alias in c.aliases}
    paper |= {_label_key(label): label for label in CHARACTERS}
    paper |= _preset_titles(CHARACTERS)
    if labels is not None:
        declared = tuple(" ".join(label.split()) for label in labels)
        canonical = {_label_key(label): label for label in declared}
        if not all(canonical) or len(canonical) != len(declared):
            raise InputError(f"labels must be distinct and non-empty: {', '.join(labels)}")
        canonical = _preset_titles(declared) | canonical
        hint = "the labels given"
    elif any(_label_key(name) in paper for name in names):
        declared, canonical = CHARACTERS, paper
        hint = "the paper's six characters (name other personas with --labels)"
    else:
        canonical = {}
        for name in names:
            canonical.setdefault(_label_key(name), " ".join(name.split()))
        declared = tuple(sorted(canonical.values()))
        hint = "the labels in the file"
    for line, values in rows:
        for column in ("shown", "chosen"):
            if _label_key(values[column]) not in canonical:
                raise InputError(
                    f"{path}: row {line}: unknown persona {values[column]!r} in column {column}; "
                    f"known: {', '.join(declared)} ({hint})"
                )
    return declared, canonical


@dataclass(frozen=True, slots=True)
class Answer:
    """One participant's answers: the persona shown (g_k), the one chosen (c_k), the fit s_f(k)."""

    participant: str
    shown: str
    chosen: str
    fit: float


@dataclass(frozen=True, slots=True)
class ConfusionMatrix:
    """T[i][j]: fit-weighted share of participants shown label j who chose label i.

    A column whose persona nobody was shown (or only with fit 0) is undefined: None.
    """

    labels: tuple[str, ...]
    matrix: tuple[tuple[float | None, ...], ...]
    accuracy: float
    weighted_accuracy: float | None
    participants: int

    def to_dict(self) -> dict[str, Any]:
        return {
            "labels": list(self.labels),
            "matrix": [list(row) for row in self.matrix],
            "accuracy": self.accuracy,
            "weighted_accuracy": self.weighted_accuracy,
            "participants": self.participants,
        }


def read_answers(path: Path, labels: Sequence[str] | None = None) -> tuple[list[Answer], tuple[str, ...]]:
    """The answers of a recognition study, with names in the labels' spelling, and the labels."""
    path = Path(path)
    rows = read_table(path, CONFUSION_COLUMNS)
    declared, canonical = resolve_labels(path, rows, labels)
    answers = [
        Answer(
            participant=values["participant"],
            shown=canonical[_label_key(values["shown"])],
            chosen=canonical[_label_key(values["chosen"])],
            fit=parse_number(path, line, "fit", values["fit"], FIT_RANGE),
        )
        for line, values in rows
    ]
    return answers, declared


def confusion_matrix(answers: Sequence[Answer], labels: Sequence[str]) -> ConfusionMatrix:
    """The paper's T_ij = Σ_k s_f(k)·1(c_k=c_i)·1(g_k=c_j) / Σ_k s_f(k)·1(g_k=c_j), row i = chosen.

    Accuracy is the share of participants who chose the persona shown; weighted accuracy is the
    mean of the defined diagonal entries (each shown persona counts once, whatever its numbers).
    Written with numpy: scikit-learn's weighted `confusion_matrix` would give the transpose, but
    it is a heavy dependency for one weighted count.
    """
    if not answers:
        raise ValueError("no answers")
    index = {label: i for i, label in enumerate(labels)}
    weights = np.zeros((len(labels), len(labels)))
    for answer in answers:
        weights[index[answer.chosen], index[answer.shown]] += answer.fit
    totals = weights.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        shares = np.where(totals > 0, weights / totals, np.nan)
    diagonal = np.diag(shares)[totals > 0]
    return ConfusionMatrix(
        labels=tuple(labels),
        matrix=tuple(tuple(None if math.isnan(v) else float(v) for v in row) for row in shares),
        accuracy=sum(answer.chosen == answer.shown for answer in answers) / len(answers),
        weighted_accuracy=float(diagonal.mean()) if diagonal.size else None,
        participants=len(answers),
    )


def study_confusion(path: Path, labels: Sequence[str] | None = None) -> ConfusionMatrix:
    """Read a recognition study CSV and compute its confusion matrix."""
    answers, declared = read_answers(path, labels)
    return confusion_matrix(answers, declared)


def plot_confusion(result: ConfusionMatrix, path: Path) -> None:
    """Write the confusion matrix as a PNG heat map (matplotlib's Agg canvas: no display needed)."""
    require_extra("matplotlib", "evaluation", "the study")
    from matplotlib import colormaps
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    values = np.array([[np.nan if v is None else v for v in row] for row in result.matrix])
    size = len(result.labels)
    figure = Figure(figsize=(2.5 + 1.1 * size, 2.0 + 0.9 * size))
    FigureCanvasAgg(figure)
    axes = figure.add_subplot()
    image = axes.imshow(
        np.ma.masked_invalid(values), cmap=colormaps["Blues"].with_extremes(bad="0.85"), vmin=0.0, vmax=1.0
    )
    for (i, j), value in np.ndenumerate(values):
        text = "–" if math.isnan(value) else f"{value:.2f}"
        colour = "white" if value > 0.6 else "black"
        axes.text(j, i, text, ha="center", va="center", color=colour, fontsize=9)
    axes.set_xticks(range(size), result.labels, rotation=30, ha="right")
    axes.set_yticks(range(size), result.labels)
    axes.set_xlabel("persona shown")
    axes.set_ylabel("persona chosen")
    weighted = "–" if result.weighted_accuracy is None else f"{result.weighted_accuracy:.1%}"
    axes.set_title(
        f"fit-weighted confusion, {result.participants} participants\n"
        f"accuracy {result.accuracy:.1%}, weighted {weighted}",
        fontsize=10,
    )
    figure.colorbar(image, ax=axes, fraction=0.046, pad=0.04)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=150)
    atomic_write_bytes(path, buffer.getvalue())


def read_ratings(path: Path) -> pandas.DataFrame:
    """A personality study CSV as a DataFrame, checked to be a complete two-way design."""
    pandas = require_extra("pandas", "evaluation", "the study")
    path = Path(path)
    rows = read_table(path, RATING_COLUMNS)
    records = [
        {
            "participant": values["participant"],
            **{factor: values[factor] for factor in FACTORS},
            **{score: parse_number(path, line, score, values[score]) for score in SCORES},
        }
        for line, values in rows
    ]
    frame = pandas.DataFrame.from_records(records)
    for factor in FACTORS:
        levels = sorted(frame[factor].unique())
        if len(levels) < 2:
            raise InputError(f"{path}: {factor} has the one level {levels[0]!r}; a two-way ANOVA needs two")
    counts = frame.groupby(list(FACTORS)).size()
    for first in sorted(frame[FACTORS[0]].unique()):
        for second in sorted(frame[FACTORS[1]].unique()):
            if (first, second) not in counts.index:
                raise InputError(
                    f"{path}: no participant has {FACTORS[0]}={first!r} and {FACTORS[1]}={second!r}; "
                    "the two-way design needs every combination"
                )
    if len(frame) <= len(counts):
        raise InputError(f"{path}: {len(frame)} participants in {len(counts)} groups leave no residual")
    return frame


def _finite(value: Any) -> float | None:
    number = float(value)
    return number if math.isfinite(number) else None


def _term(name: str) -> str:
    """statsmodels' term `C(extroversion, Sum):C(agreeableness, Sum)` → `extroversion:agreeableness`."""
    return ":".join(part.removeprefix("C(").split(",")[0] for part in name.split(":"))


_DESIGN = " * ".join(f"C({factor}, Sum)" for factor in FACTORS)


def two_way_anova(
    frame: pandas.DataFrame, score: str, ss_type: int = 3
) -> dict[str, dict[str, float | None]]:
    """F, p and partial η² of each factor and their interaction on one score.

    Sum of squares type III by default, with sum-to-zero contrasts: each main effect is tested
    averaged over the levels of the other factor whatever the group sizes, which is the question
    the study asks ("is the extroverted persona rated more extroverted, agreeable or not?") and
    what SPSS reports by default. With a balanced design (the paper's 13 per group) types II and
    III agree; type II (`ss_type=2`) is more powerful when there is no interaction.
    Partial η² = SS_effect / (SS_effect + SS_residual).
    """
    if ss_type not in SS_TYPES:
        raise InputError(f"sum of squares type {ss_type} is not one of {', '.join(map(str, SS_TYPES))}")
    require_extra("statsmodels", "evaluation", "the study")
    from statsmodels.formula.api import ols
    from statsmodels.stats.anova import anova_lm

    table = anova_lm(ols(f"{score} ~ {_DESIGN}", data=frame).fit(), typ=ss_type)
    residual = table.loc["Residual"]
    effects: dict[str, dict[str, float | None]] = {}
    for name, row in table.drop(index=["Residual", "Intercept"], errors="ignore").iterrows():
        effects[_term(str(name))] = {
            "F": _finite(row["F"]),
            "p": _finite(row["PR(>F)"]),
            "partial_eta2": _finite(row["sum_sq"] / (row["sum_sq"] + residual["sum_sq"])),
            "df": float(row["df"]),
            "df_residual": float(residual["df"]),
        }
    return effects


_MANOVA_STATISTICS = {
    "Wilks' lambda": "wilks_lambda",
    "Pillai's trace": "pillai_trace",
    "Hotelling-Lawley trace": "hotelling_lawley_trace",
    "Roy's greatest root": "roys_greatest_root",
}


def two_way_manova(
    frame: pandas.DataFrame, scores: Sequence[str] = MANOVA_SCORES
) -> dict[str, dict[str, dict[str, float | None]]]:
    """The four multivariate tests of each factor and the interaction on the scores together.

    statsmodels tests each term given all the others (with the sum-to-zero contrasts used here,
    the multivariate analogue of type III).
    """
    require_extra("statsmodels", "evaluation", "the study")
    from statsmodels.multivariate.manova import MANOVA

    tests = MANOVA.from_formula(f"{' + '.join(scores)} ~ {_DESIGN}", data=frame).mv_test()
    effects: dict[str, dict[str, dict[str, float | None]]] = {}
    for name, result in tests.results.items():
        if name == "Intercept":
            continue
        stat = result["stat"]
        effects[_term(name)] = {
            key: {
                "value": _finite(stat.loc[label, "Value"]),
                "F": _finite(stat.loc[label, "F Value"]),
                "num_df": _finite(stat.loc[label, "Num DF"]),
                "den_df": _finite(stat.loc[label, "Den DF"]),
                "p": _finite(stat.loc[label, "Pr > F"]),
            }
            for label, key in _MANOVA_STATISTICS.items()
        }
    return effects


def study_anova(path: Path, ss_type: int = 3) -> dict[str, Any]:
    """Read a personality study CSV: a two-way ANOVA per score and the two-way MANOVA, as a dict."""
    path = Path(path)
    frame = read_ratings(path)
    anova = {score: two_way_anova(frame, score, ss_type) for score in SCORES}
    try:
        manova = two_way_manova(frame)
    except np.linalg.LinAlgError as error:
        raise InputError(
            f"{path}: the MANOVA of {', '.join(MANOVA_SCORES)} cannot be computed: {error}"
        ) from None
    groups = frame.groupby(list(FACTORS)).size()
    return {
        "participants": len(frame),
        "groups": {f"{first}, {second}": int(count) for (first, second), count in groups.items()},
        "sum_of_squares": f"type {'II' if ss_type == 2 else 'III'}",
        "anova": anova,
        "manova": {"dependent": list(MANOVA_SCORES), "effects": manova},
    }
