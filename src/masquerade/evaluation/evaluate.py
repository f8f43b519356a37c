"""`masquerade evaluate`: the suite, the recognition by one observer, and the trait check."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING, Any

from masquerade.evaluation.behavior_observer import behavior_observer
from masquerade.evaluation.llm_observer import llm_observer
from masquerade.evaluation.recognition import CHARACTER_PRESETS, Recognition
from masquerade.evaluation.traces import Case, run_suite, suite
from masquerade.evaluation.trait_check import PERSONALITY_PRESETS, TraitCheck, trait_check
from masquerade.io import InputError
from masquerade.vocabulary import Vocabulary

if TYPE_CHECKING:
    from masquerade.actions.library import ActionLibrary
    from masquerade.persona.llm import LLM


class Observer(StrEnum):
    """Who names the character of a test run."""

    behavior = "behavior"
    llm = "llm"


SHIPPED = ("greeting", "two_people", "crowd", "shy_visitor", "cafe")


@dataclass(frozen=True, slots=True)
class Evaluation:
    recognition: Recognition | None
    traits: TraitCheck | None
    cases: tuple[Case, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        return {
            "suite": [{"scenario": c.name, "seed": c.seed, "split": c.split} for c in self.cases],
            "recognition": None if self.recognition is None else self.recognition.to_dict(),
            "traits": None if self.traits is None else self.traits.to_dict(),
        }


def evaluate(
    personas: Sequence[str] = tuple(CHARACTER_PRESETS),
    scenarios: Sequence[str] = SHIPPED,
    seeds: int = 2,
    *,
    crowds: int | None = None,
    observer: Observer = Observer.behavior,
    llm: LLM | None = None,
    traits: bool = True,
    library: ActionLibrary | None = None,
    vocabulary: Vocabulary | None = None,
    progress: Callable[[str], None] | None = None,
) -> Evaluation:
    """Run the suite for `personas` (and the personality presets for the trait check) and observe."""
    from masquerade.actions.library import load_library
    from masquerade.vocabulary import default_vocabulary

    if observer == Observer.llm and llm is None:
        raise InputError("the llm observer needs a language model: give --model and/or --base-url")
    vocab = vocabulary or default_vocabulary()
    library = library or load_library("default", motion_names=vocab.motion_names)
    cases = suite(scenarios, seeds, crowds)
    traces = run_suite(personas, cases, library, vocab, progress) if personas else []
    recognition = None
    if traces:
        recognition = (
            behavior_observer(traces, vocab)
            if observer == Observer.behavior
            else llm_observer(traces, vocab, llm)  # type: ignore[arg-type]
        )
    check = None
    if traits:
        extra = [p for p in PERSONALITY_PRESETS if p not in personas]
        check = trait_check([*traces, *run_suite(extra, cases, library, vocab, progress)])
    return Evaluation(recognition, check, tuple(cases))
