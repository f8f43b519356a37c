"""The LLM observer: each test run told in words (what people did, what the robot did, with the
vocabulary's descriptions); the model picks the most similar of the paper's six characters and
rates the fit 0-100, the study's questions S5 and S6."""

from __future__ import annotations

import asyncio
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from masquerade.evaluation.recognition import Recognition, label_of
from masquerade.evaluation.study import CHARACTERS, Answer, confusion_matrix
from masquerade.evaluation.traces import Trace, run_name
from masquerade.io import InputError
from masquerade.persona.presets import CHARACTERS as PAPER_CHARACTERS
from masquerade.vocabulary import NOBODY_KEY, Observation, Vocabulary

if TYPE_CHECKING:
    from masquerade.persona.llm import LLM, Request

# ---------------------------------------------------------------- the LLM observer

_SYSTEM = (
    "You watched a robot in a public space. It has no voice: it shows a persona through body motions "
    "and a face on a screen. You will read what people did and how the robot answered."
)
_QUESTION = (
    "{story}\n\nWhich of the following characters does the robot's behaviour seem most similar to?\n"
    "{choices}\n\nAnswer with the character's name exactly as listed, and rate from 0 to 100 how well the "
    "robot imitates the personality of the character you chose."
)
_MAX_LINES = 60


def _describe_person(observation: str) -> str:
    if observation == NOBODY_KEY:
        return "nobody is in view"
    values = dict(Observation.parse(observation).values)
    hands = {"0": "no hand raised", "1": "one hand raised", "2": "both hands raised"}.get(
        values.get("raised_hands", "")
    )
    words = [
        {"close": "close to the robot", "far": "far from the robot"}.get(values.get("distance", ""), ""),
        {"gaze": "looking at the robot", "no_gaze": "looking elsewhere"}.get(values.get("gaze", ""), ""),
        hands or "",
        "waving" if values.get("hand_velocity") == "waving" else "",
        {"approach": "walking toward the robot", "leave": "walking away", "static": "standing"}.get(
            values.get("approaching", ""), ""
        ),
    ]
    return ", ".join(word for word in words if word)


def tell(trace: Trace, vocabulary: Vocabulary) -> str:
    """The run in words: each change of what the robot does, with what the person it answered did.

    Only changes are told (a decision that keeps the same motion and face and answers the same
    situation adds nothing), and at most 60 lines, as a person would remember a minute or two.
    """
    motions = {cue.name: cue.description for cue in vocabulary.motions}
    faces = {cue.name: cue.description for cue in vocabulary.faces}
    lines: list[str] = []
    last: tuple[str, str, str] | None = None
    for choice in trace.choices:
        now = (choice.observation, choice.motion, choice.face)
        if now == last:
            continue
        last = now
        who = (
            "nobody is in view"
            if choice.person is None
            else f"a person {_describe_person(choice.observation)}"
        )
        lines.append(
            f'- at {choice.t:.0f} s, {who}: the robot does "{motions.get(choice.motion, choice.motion)}" '
            f'with the face "{faces.get(choice.face, choice.face)}"'
        )
    if len(lines) > _MAX_LINES:
        lines = [*lines[: _MAX_LINES - 1], f"- ... and {len(lines) - _MAX_LINES + 1} more changes like these"]
    people = {c.person for c in trace.choices if c.person is not None}
    seconds = trace.seconds_with_people + trace.seconds_alone
    head = f"The scene lasted about {seconds:.0f} s; {len(people)} people came by."
    return head + "\n" + ("\n".join(lines) if lines else "- the robot never changed what it did")


def llm_request(trace: Trace, vocabulary: Vocabulary) -> Request:
    from masquerade.persona.llm import Request

    choices = "\n".join(f"- {c.label}: {c.summary}" for c in PAPER_CHARACTERS)
    schema = {
        "type": "object",
        "properties": {
            "character": {"type": "string", "enum": list(CHARACTERS)},
            "fit": {"type": "integer", "minimum": 0, "maximum": 100},
        },
        "required": ["character", "fit"],
        "additionalProperties": False,
    }
    question = _QUESTION.format(story=tell(trace, vocabulary), choices=choices)
    return Request((("system", _SYSTEM), ("user", question)), "character_guess", schema, max_tokens=200)


def parse_guess(text: str) -> tuple[str, float]:
    """(character, fit) from a model's answer; a ValueError says what is wrong with it."""
    from masquerade.persona.llm import parse_json_answer

    answer = parse_json_answer(text)
    if not isinstance(answer, dict) or "character" not in answer or "fit" not in answer:
        raise ValueError('expected a JSON object with "character" and "fit"')
    named = " ".join(str(answer["character"]).split()).casefold()
    character = next((c for c in CHARACTERS if named == c.casefold() or named.startswith(c.casefold())), None)
    if character is None:
        raise ValueError(f"{answer['character']!r} is not one of the six characters")
    fit = float(answer["fit"])
    if not 0.0 <= fit <= 100.0:
        raise ValueError(f"fit {answer['fit']!r} is outside 0..100")
    return character, fit


async def _ask_all(llm: LLM, requests: Sequence[Request], concurrency: int) -> list[Any]:
    limit = asyncio.Semaphore(concurrency)

    async def ask(request: Request) -> Any:
        async with limit:
            return await llm.complete(request)

    try:
        return await asyncio.gather(*(ask(r) for r in requests), return_exceptions=True)
    finally:
        await llm.aclose()


def llm_observer(
    traces: Sequence[Trace], vocabulary: Vocabulary, llm: LLM, concurrency: int = 4
) -> Recognition:
    """Ask the model about every test run; an unusable answer is reported and left out of the matrix."""
    test = [t for t in traces if t.case.split == "test"]
    if not test:
        raise InputError("the suite has no test runs: give two scenarios or more")
    completions = asyncio.run(_ask_all(llm, [llm_request(t, vocabulary) for t in test], concurrency))
    answers, errors = [], []
    for trace, completion in zip(test, completions, strict=True):
        try:
            if isinstance(completion, BaseException):
                raise ValueError(str(completion))
            chosen, fit = parse_guess(completion.text)
        except ValueError as error:
            errors.append(f"{run_name(trace)}: {error}")
            continue
        answers.append(Answer(run_name(trace), label_of(trace.persona), chosen, fit))
    if not answers:
        raise InputError(f"the model gave no usable answer; first problem: {errors[0]}")
    # the model chooses among the six; personas shown that are not among them get their own columns
    labels = tuple(dict.fromkeys([*CHARACTERS, *(a.shown for a in answers)]))
    return Recognition("llm", tuple(answers), confusion_matrix(answers, labels), 0, len(test), tuple(errors))
