"""The persona infuser (paper, section III-B): persona text + vocabulary → behaviour database.

With a language model it runs the paper's hierarchy of steps: motion selection, expression
integration (a face for each motion), the initial state, and the next state for every
(state, observation). `paper` mode asks one question per pair, as the paper did
(2 + |s| + |s|·|O| calls); `batched` mode asks one question per state and all faces at once
(|s| + 3 calls). With `samples` K > 1, K answers per pair become a probability row. Every answer is
checked against the vocabulary and sent back with the error when it is wrong; every answer is
cached, so a rerun is free and an interrupted build resumes. Without a model (`offline`) the
appraisal model of `offline.py` builds the database.
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import math
from collections import Counter
from collections.abc import Callable, Coroutine, Sequence
from dataclasses import dataclass, field, replace
from functools import cache
from importlib import resources
from string import Template
from typing import Any, Literal, TypeVar

from masquerade.behavior.database import (
    BehaviorDatabase,
    NextState,
    Persona,
    Provenance,
    State,
    VocabularyRef,
)
from masquerade.io import InputError
from masquerade.persona.cache import AnswerCache
from masquerade.persona.llm import LLM, Completion, LLMError, Request, parse_json_answer
from masquerade.persona.offline import Explanation, build_offline, probability_row
from masquerade.persona.presets import PRESETS, preset
from masquerade.vocabulary import NOBODY_KEY, Vocabulary

Mode = Literal["paper", "batched"]
MODES: tuple[Mode, ...] = ("paper", "batched")
BACKENDS = ("offline", "openai")
PROMPTS = ("system", "motions", "face", "faces", "initial", "transition", "transitions", "repair")
T = TypeVar("T")


class InvalidAnswer(ValueError):
    """An answer that breaks the vocabulary or the question's shape; its text goes back to the model."""


@cache
def prompt(name: str) -> Template:
    return Template(
        (resources.files("masquerade.persona") / "prompts" / f"{name}.txt").read_text(encoding="utf-8")
    )


def prompt_hashes() -> dict[str, str]:
    return {name: hashlib.sha256(prompt(name).template.encode()).hexdigest()[:16] for name in PROMPTS}


@dataclass(frozen=True, slots=True)
class InfuseOptions:
    mode: Mode = "batched"
    samples: int = 1
    temperature: float = 0.0
    seed: int | None = None
    concurrency: int = 4
    repairs: int = 2  # how often an invalid answer is sent back before the step fails

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise InputError(f"unknown mode {self.mode!r}; one of: {', '.join(MODES)}")
        if self.samples < 1:
            raise InputError(f"--samples must be at least 1, not {self.samples}")
        if self.concurrency < 1:
            raise InputError(f"--concurrency must be at least 1, not {self.concurrency}")
        if not 0 <= self.temperature <= 2:
            raise InputError(f"--temperature must be within 0..2, not {self.temperature}")


@dataclass(frozen=True, slots=True)
class Summary:
    """What a build cost: calls made (cache hits are not calls), retries, repairs, tokens, seconds."""

    calls: int
    cached: int
    retries: int
    repairs: int
    tokens_in: int
    tokens_out: int
    seconds: float
    states: tuple[str, ...]

    def as_dict(self) -> dict[str, object]:
        return {
            "calls": self.calls,
            "cached": self.cached,
            "retries": self.retries,
            "repairs": self.repairs,
            "tokens_in": self.tokens_in,
            "tokens_out": self.tokens_out,
            "seconds": round(self.seconds, 3),
            "states": list(self.states),
        }


@dataclass(frozen=True, slots=True)
class Infusion:
    database: BehaviorDatabase
    summary: Summary
    explanation: Explanation | None = None


Progress = Callable[[str, int, int], None]  # (step, questions answered, questions planned)


def resolve_persona(text: str) -> Persona:
    """A preset name gives the preset; anything else is a free-text persona named by its first words."""
    if text in {p.name for p in PRESETS}:
        chosen = preset(text)
        return Persona(name=chosen.title, description=chosen.description)
    text = text.strip()
    if not text:
        raise InputError("the persona is empty: give a preset name or a description")
    head = text.split(":")[0].split(".")[0].strip()
    return Persona(name=head if len(head) <= 60 else head[:57] + "...", description=text)


def motion_bounds(vocabulary: Vocabulary) -> tuple[int, int]:
    """Between ceil(M/4) and floor(M/2) motions (the paper's 0.25M and 0.5M), at least one."""
    count = len(vocabulary.motion_names)
    upper = max(1, math.floor(0.5 * count))
    return min(math.ceil(0.25 * count), upper), upper


def planned_calls(mode: Mode, states: int, observations: int, samples: int = 1) -> int:
    """Calls of a build from scratch with valid answers: the paper's 2 + |s| + |s|·|O|, or |s| + 3."""
    if mode == "paper":
        return 2 + states + samples * states * observations
    return 3 + samples * states


def infuse(
    persona: Persona | str,
    vocabulary: Vocabulary,
    *,
    llm: LLM | None = None,
    options: InfuseOptions | None = None,
    cache: AnswerCache | None = None,
    on_progress: Progress | None = None,
    clock: Callable[[], float] | None = None,
) -> Infusion:
    """Build a behaviour database; with no `llm`, offline.

    `clock` (e.g. `time.perf_counter`) only measures the build's seconds for the summary; without
    one they are reported as 0, so the core never reads the wall clock by itself.
    """
    clock = clock or (lambda: 0.0)
    if isinstance(persona, str):
        persona = resolve_persona(persona)
    options = options or InfuseOptions()
    started = clock()
    if llm is None:
        database, explanation = build_offline(persona, vocabulary, temperature=options.temperature)
        seconds = clock() - started
        database.provenance.seconds = round(seconds, 4)
        summary = Summary(0, 0, 0, 0, 0, 0, seconds, tuple(s.name for s in database.states))
        return Infusion(database, summary, explanation)
    answers = cache if cache is not None else AnswerCache(None)

    async def build() -> tuple[BehaviorDatabase, Summary]:
        try:
            return await infuse_async(persona, vocabulary, llm, options, answers, on_progress)
        finally:
            await llm.aclose()  # this loop's connections; the backend opens new ones when reused

    database, summary = _run(build())
    seconds = clock() - started
    database.provenance.seconds = round(seconds, 3)
    return Infusion(database, replace(summary, seconds=seconds))


def _run(coroutine: Coroutine[Any, Any, T]) -> T:
    try:
        asyncio.get_running_loop()
    except RuntimeError:
        return asyncio.run(coroutine)
    coroutine.close()
    raise RuntimeError("infuse() runs its own event loop; from async code await infuse_async()")


async def infuse_async(
    persona: Persona,
    vocabulary: Vocabulary,
    llm: LLM,
    options: InfuseOptions,
    cache: AnswerCache,
    on_progress: Progress | None = None,
) -> tuple[BehaviorDatabase, Summary]:
    """The language-model build inside a running event loop (seconds left 0 for the caller to fill)."""
    session = _Session(persona, vocabulary, llm, options, cache, on_progress)
    database = await session.build()
    return database, session.summary(0.0, [s.name for s in database.states])


def _schema(properties: dict[str, Any]) -> dict[str, Any]:
    return {
        "type": "object",
        "properties": properties,
        "required": list(properties),
        "additionalProperties": False,
    }


def _one_of(value: object, allowed: Sequence[str], what: str) -> str:
    if not isinstance(value, str) or value not in allowed:
        shown = repr(value) if isinstance(value, str) else json.dumps(value)
        raise InvalidAnswer(f"{what} {shown} is not one of: {', '.join(allowed)}")
    return value


def _field(answer: object, name: str) -> Any:
    if not isinstance(answer, dict) or name not in answer:
        raise InvalidAnswer(f'expected a JSON object with the key "{name}"')
    return answer[name]


def describe_observation(key: str) -> str:
    return "nobody is there" if key == NOBODY_KEY else ", ".join(key.split(";"))


@dataclass
class _Session:
    persona: Persona
    vocabulary: Vocabulary
    llm: LLM
    options: InfuseOptions
    cache: AnswerCache
    on_progress: Progress | None
    calls: int = 0
    cached: int = 0
    repairs: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    answered: int = 0
    planned: int = 0
    _slots: asyncio.Semaphore = field(init=False)
    _retries_before: int = field(init=False)

    def __post_init__(self) -> None:
        self._slots = asyncio.Semaphore(self.options.concurrency)
        self._retries_before = self.llm.retries

    def summary(self, seconds: float, states: list[str]) -> Summary:
        return Summary(
            self.calls,
            self.cached,
            self.llm.retries - self._retries_before,
            self.repairs,
            self.tokens_in,
            self.tokens_out,
            seconds,
            tuple(states),
        )

    # -- the steps -------------------------------------------------------------------------

    async def build(self) -> BehaviorDatabase:
        vocab, options = self.vocabulary, self.options
        observations = vocab.observation_keys
        lower, upper = motion_bounds(vocab)
        self.planned = 1  # grows once the number of states is known
        motions = await self._select_motions(lower, upper)
        faces_calls = len(motions) if options.mode == "paper" else 1
        per_state = len(observations) if options.mode == "paper" else 1
        self.planned = 2 + faces_calls + options.samples * per_state * len(motions)
        faces = await self._faces(motions)
        states = [State(name=m, motion=m, face=faces[m]) for m in motions]
        initial = await self._initial(motions)
        rows = await asyncio.gather(*(self._transitions(m, motions) for m in motions))
        transitions = dict(zip(motions, rows, strict=True))
        return BehaviorDatabase(
            persona=self.persona,
            vocabulary=VocabularyRef(name=vocab.name, sha256=vocab.sha256),
            states=states,
            initial_state=initial,
            transitions=transitions,
            provenance=Provenance(
                backend=self.llm.backend,
                model=self.llm.model,
                mode=options.mode,
                calls=self.calls,
                tokens_in=self.tokens_in,
                tokens_out=self.tokens_out,
                cached=self.cached,
                retries=self.llm.retries - self._retries_before,
                repairs=self.repairs,
                samples=options.samples,
                temperature=options.temperature,
                seed=options.seed,
                structured_output=self.llm.structured,
                prompts=prompt_hashes(),
            ),
        )

    async def _select_motions(self, lower: int, upper: int) -> list[str]:
        names = self.vocabulary.motion_names
        listing = "\n".join(f"- {m.name}: {m.description}" for m in self.vocabulary.motions)
        schema = _schema(
            {
                "motions": {
                    "type": "array",
                    "items": {"type": "string", "enum": list(names)},
                    "minItems": lower,
                    "maxItems": upper,
                }
            }
        )

        def check(answer: object) -> list[str]:
            chosen = _field(answer, "motions")
            if not isinstance(chosen, list):
                raise InvalidAnswer('"motions" must be a list of motion names')
            picked = [_one_of(m, names, "motion") for m in chosen]
            if len(set(picked)) != len(picked):
                raise InvalidAnswer("each motion may be chosen only once")
            if not lower <= len(picked) <= upper:
                raise InvalidAnswer(f"choose between {lower} and {upper} motions, not {len(picked)}")
            return picked

        text = prompt("motions").substitute(lower=lower, upper=upper, motions=listing)
        return await self._ask("motions", text, schema, check)

    async def _faces(self, motions: list[str]) -> dict[str, str]:
        names = self.vocabulary.face_names
        listing = "\n".join(f"- {f.name}: {f.description}" for f in self.vocabulary.faces)
        if self.options.mode == "paper":
            schema = _schema({"face": {"type": "string", "enum": list(names)}})

            def check_one(answer: object) -> str:
                return _one_of(_field(answer, "face"), names, "face")

            answers = await asyncio.gather(
                *(
                    self._ask(
                        f"face for {m}", prompt("face").substitute(faces=listing, motion=m), schema, check_one
                    )
                    for m in motions
                )
            )
            return dict(zip(motions, answers, strict=True))
        schema = _schema({"faces": _schema({m: {"type": "string", "enum": list(names)} for m in motions})})

        def check_all(answer: object) -> dict[str, str]:
            given = _field(answer, "faces")
            if not isinstance(given, dict):
                raise InvalidAnswer('"faces" must map each state to a face')
            missing = [m for m in motions if m not in given]
            if missing:
                raise InvalidAnswer(f"faces missing for: {', '.join(missing)}")
            return {m: _one_of(given[m], names, f"face of {m}") for m in motions}

        text = prompt("faces").substitute(faces=listing, motions=", ".join(motions))
        return await self._ask("faces", text, schema, check_all)

    async def _initial(self, motions: list[str]) -> str:
        schema = _schema({"initial_state": {"type": "string", "enum": motions}})

        def check(answer: object) -> str:
            return _one_of(_field(answer, "initial_state"), motions, "state")

        text = prompt("initial").substitute(states=", ".join(motions), persona=self._persona_text())
        return await self._ask("initial state", text, schema, check)

    async def _transitions(self, state: str, motions: list[str]) -> dict[str, NextState]:
        keys = self.vocabulary.observation_keys
        samples = range(self.options.samples)
        factors = "\n".join(
            f"- {f.name} ({f.description}): {' | '.join(f.values)}" for f in self.vocabulary.factors
        )
        common = {"states": ", ".join(motions), "factors": factors, "state": state}
        answers: list[dict[str, str]]
        if self.options.mode == "paper":
            schema = _schema({"next_state": {"type": "string", "enum": motions}})

            def check_one(answer: object) -> str:
                return _one_of(_field(answer, "next_state"), motions, "next state")

            async def pair(key: str, sample: int) -> tuple[str, str]:
                text = prompt("transition").substitute(common, observation=describe_observation(key))
                return key, await self._ask(f"{state} + {key}", text, schema, check_one, sample)

            pairs = await asyncio.gather(*(pair(k, s) for s in samples for k in keys))
            answers = [{} for _ in samples]
            for index, (key, next_state) in enumerate(pairs):
                answers[index // len(keys)][key] = next_state
        else:
            schema = _schema({"transitions": _schema({k: {"type": "string", "enum": motions} for k in keys})})

            def check_all(answer: object) -> dict[str, str]:
                given = _field(answer, "transitions")
                if not isinstance(given, dict):
                    raise InvalidAnswer('"transitions" must map each observation to a next state')
                missing = [k for k in keys if k not in given]
                if missing:
                    shown = ", ".join(missing[:3]) + (
                        f" and {len(missing) - 3} more" if len(missing) > 3 else ""
                    )
                    raise InvalidAnswer(f"next states missing for {len(missing)} observations: {shown}")
                return {k: _one_of(given[k], motions, f"next state for {k}") for k in keys}

            text = prompt("transitions").substitute(common, observations="\n".join(keys))
            answers = list(
                await asyncio.gather(
                    *(self._ask(f"transitions of {state}", text, schema, check_all, s) for s in samples)
                )
            )
        return {key: probability_row(Counter(a[key] for a in answers)) for key in keys}

    # -- asking ----------------------------------------------------------------------------

    def _persona_text(self) -> str:
        if self.persona.description:
            return f"{self.persona.name}: {self.persona.description}"
        return self.persona.name

    async def _ask(
        self, step: str, question: str, schema: dict[str, Any], check: Callable[[object], T], sample: int = 0
    ) -> T:
        """Ask until the answer passes `check`, sending each invalid answer back with its error."""
        system = prompt("system").substitute(persona=self._persona_text())
        conversation: list[tuple[str, str]] = [("system", system), ("user", question)]
        error = ""
        for attempt in range(self.options.repairs + 1):
            if attempt:
                self.repairs += 1
            request = Request(
                messages=tuple(conversation),
                schema_name=step.split()[0],
                schema=schema,
                temperature=self.options.temperature,
                seed=self.options.seed,
                sample=sample,
            )
            answer = await self._complete(request)
            try:
                if answer.finish_reason == "length":
                    raise InvalidAnswer("the answer was cut off; answer shorter, with the JSON only")
                try:
                    value = parse_json_answer(answer.text)
                except ValueError as bad:
                    raise InvalidAnswer(str(bad)) from None
                result = check(value)
            except InvalidAnswer as bad:
                error = str(bad)
                repair = prompt("repair").substitute(error=error)
                conversation += [("assistant", answer.text), ("user", repair)]
                continue
            self.answered += 1
            if self.on_progress is not None:
                self.on_progress(step, self.answered, max(self.planned, self.answered))
            return result
        raise LLMError(
            f"{self.llm.model}: {step}: no valid answer after {self.options.repairs + 1} tries ({error})"
        )

    async def _complete(self, request: Request) -> Completion:
        key = request.cache_key(self.llm.model)
        hit = self.cache.get(key)
        if hit is not None:
            self.cached += 1
            return hit
        async with self._slots:
            completion = await self.llm.complete(request)
        self.calls += 1
        self.tokens_in += completion.tokens_in
        self.tokens_out += completion.tokens_out
        self.cache.put(key, self.llm.model, completion)
        return completion
