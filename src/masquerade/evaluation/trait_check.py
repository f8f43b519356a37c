"""The trait check of the four personality presets, in every scenario (seeds averaged), on two
engagement measures over the time someone is in view.

`addressing`: share of time the robot's motion is a gesture addressed to the person (waves,
beckoning, bow, teasing, pushing away), rather than one turned to itself (reading, yawning,
standing still, looking around, crossing the arms, hiding, crying); extroverted > introverted.
`welcoming`: mean of the share of time in a welcoming motion (waves, beckoning, bow) and the share
with a friendly face (smile, excited, yes, nodding); cooperative > uncooperative.
These cue sets are written here from the vocabulary's descriptions, independently of the offline
infuser's annotations, so the check does not grade the infuser with its own key.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from masquerade.evaluation.traces import Trace

PERSONALITY_PRESETS = (
    "extroverted-cooperative",
    "introverted-cooperative",
    "extroverted-uncooperative",
    "introverted-uncooperative",
)
ADDRESSING_MOTIONS = frozenset(
    {"wave_hand_big", "wave_hand_small", "attract_closer", "small_bow", "teasing", "push_away"}
)
WELCOMING_MOTIONS = frozenset({"wave_hand_big", "wave_hand_small", "attract_closer", "small_bow"})
FRIENDLY_FACES = frozenset({"smile", "excited", "yes", "nod_head"})

# (more engaging persona, less engaging persona, measure): the trait check's comparisons.
TRAIT_COMPARISONS = (
    ("extroverted-cooperative", "introverted-cooperative", "addressing"),
    ("extroverted-uncooperative", "introverted-uncooperative", "addressing"),
    ("extroverted-cooperative", "extroverted-uncooperative", "welcoming"),
    ("introverted-cooperative", "introverted-uncooperative", "welcoming"),
)


def engagement(trace: Trace) -> dict[str, float | None]:
    """The two engagement measures of a run (see the module docstring); None with nobody in view."""
    seconds = trace.seconds_with_people
    if seconds <= 0:
        return {"addressing": None, "welcoming": None}

    def share(prefix: str, names: frozenset[str]) -> float:
        return sum(trace.shown_with_people.get(f"{prefix}:{name}", 0.0) for name in names) / seconds

    welcoming = 0.5 * (share("motion", WELCOMING_MOTIONS) + share("face", FRIENDLY_FACES))
    return {"addressing": share("motion", ADDRESSING_MOTIONS), "welcoming": welcoming}


@dataclass(frozen=True, slots=True)
class TraitCheck:
    """Per scenario: each personality preset's measures (mean over seeds) and each comparison."""

    measures: dict[str, dict[str, dict[str, float]]]  # scenario → persona → measure → value
    comparisons: tuple[dict[str, Any], ...]

    @property
    def passed(self) -> bool:
        return all(c["passed"] for c in self.comparisons)

    def to_dict(self) -> dict[str, Any]:
        return {
            "passed": self.passed,
            "passed_comparisons": sum(c["passed"] for c in self.comparisons),
            "comparisons": list(self.comparisons),
            "measures": self.measures,
        }


def trait_check(traces: Sequence[Trace]) -> TraitCheck:
    """Compare the personality presets in every scenario; a tie does not pass ("more than")."""
    grouped: dict[str, dict[str, dict[str, list[float]]]] = {}
    for trace in traces:
        if trace.persona not in PERSONALITY_PRESETS:
            continue
        scenario = "random crowds" if trace.case.name.startswith("random-") else trace.case.name
        for measure, value in engagement(trace).items():
            if value is not None:
                grouped.setdefault(scenario, {}).setdefault(trace.persona, {}).setdefault(measure, []).append(
                    value
                )
    measures = {
        scenario: {
            persona: {measure: float(np.mean(values)) for measure, values in by_measure.items()}
            for persona, by_measure in by_persona.items()
        }
        for scenario, by_persona in grouped.items()
    }
    comparisons = []
    for scenario, by_persona in measures.items():
        for more, less, measure in TRAIT_COMPARISONS:
            if measure not in by_persona.get(more, {}) or measure not in by_persona.get(less, {}):
                continue
            a, b = by_persona[more][measure], by_persona[less][measure]
            comparisons.append(
                {
                    "scenario": scenario,
                    "measure": measure,
                    "more": more,
                    "less": less,
                    "values": [a, b],
                    "passed": a > b,
                }
            )
    return TraitCheck(measures, tuple(comparisons))
