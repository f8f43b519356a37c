"""Can personas be told apart from behaviour alone? The paper's character study, without people.

Every persona runs through a scenario suite on the simulated clock (`traces`); an observer names
the character of each test run: the nearest-centroid `behavior_observer` or the `llm_observer`.
Both go through the study's fit-weighted confusion matrix (`study.confusion_matrix`); the
behaviour observer answers with fit 100, so its matrix is the plain column-normalised count. This
module holds what they share: the characters' names and the result, `Recognition`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from masquerade.evaluation.study import Answer, ConfusionMatrix
from masquerade.persona.presets import CHARACTERS

if TYPE_CHECKING:
    from masquerade.evaluation.traces import Trace

# preset name → the study's name of the character
CHARACTER_PRESETS: dict[str, str] = {c.preset: c.label for c in CHARACTERS}


def label_of(persona: str) -> str:
    """The study's name of a character preset (`cowardly-lion` → `Cowardly Lion`), else the name itself."""
    return CHARACTER_PRESETS.get(persona, persona)


@dataclass(frozen=True, slots=True)
class Recognition:
    """An observer's answers on the test runs and their confusion matrix."""

    observer: str
    answers: tuple[Answer, ...]
    confusion: ConfusionMatrix
    train_runs: int
    test_runs: int
    errors: tuple[str, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        return {
            "observer": self.observer,
            "train_runs": self.train_runs,
            "test_runs": self.test_runs,
            "chance": 1 / len(self.confusion.labels),
            **self.confusion.to_dict(),
            "answers": [
                {"run": a.participant, "shown": a.shown, "chosen": a.chosen, "fit": a.fit}
                for a in self.answers
            ],
            "errors": list(self.errors),
        }


def study_labels(traces: Sequence[Trace]) -> tuple[str, ...]:
    """The six characters when only they were shown, else the personas shown."""
    shown = tuple(dict.fromkeys(label_of(t.persona) for t in traces))
    labels = tuple(c.label for c in CHARACTERS)
    return labels if set(shown) <= set(labels) else shown
