"""The persona infuser (paper, section III-B): persona text + vocabulary → behaviour database.

With a language model it runs the paper's hierarchy of steps: motion selection, expression
integration (a face for each motion), the initial state, and the next state for every
(state, observation). `paper` mode asks one question per pair, as the paper did
(2 + |s| + |s|·|O| calls); `batched` mode asks one question per state and all faces at once
(|s| + 3 calls). With `samples` K > 1, K answers per pair become a probability row. Every answer is
validated by its pydantic model (`answers.py`) and sent back with the error when it is wrong; each
valid answer is cached, so a rerun is free, an interrupted build resumes and a failed step is asked
again. Every prompt carries the persona and shows states as motion + face and observations in plain
words; observations the vocabulary marks impossible are not asked about, their rows are filled from
the observations that stand in for them. Without a model (`offline`) `offline.py` builds the database.
"""

from __future__ import annotations

import asyncio
import hashlib
import math
from collections import Counter
from collections.abc import Awaitable, Callable, Coroutine, Iterable, Sequence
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
from masquerade.persona import answers
from masquerade.persona.cache import AnswerCache
from masquerade.persona.llm import LLM, Completion, LLMError, Request
from masquerade.persona.offline import Explanation, build_offline, probability_row
from masquerade.persona.presets import find_preset
from masquerade.vocabulary import Cue, Vocabulary

Mode = Literal["paper", "batched"]
MODES: tuple[Mode, ...] = ("paper", "batched")
BACKENDS = ("offline", "openai", "manual")
PROMPTS = ("system", "motions", "face", "faces", "initial", "transition", "transitions", "repair")
T = TypeVar("T")


@cache
def prompt(name: str) -> Template:
    text = (resources.files("masquerade.persona") / "prompts" / f"{name}.txt").read_text(encoding="utf-8")
    return Template(text.strip())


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
    reasoning: dict[str, str] = field(default_factory=dict)  # a language model's, by step


Progress = Callable[[str, int, int], None]  # (step, questions answered, questions planned)


def resolve_persona(text: str) -> Persona:
    """A preset's id or title gives the preset; anything else is a free-text persona named by its
    first words."""
    chosen = find_preset(text)
    if chosen is not None:
        return Persona(name=chosen.title, description=chosen.description)
    text = text.strip()
    if not text:
        raise InputError("the persona is empty: give a preset name or a description")
    head = text.split(":")[0].split(".")[0].strip()
    return Persona(name=head if len(head) <= 60 else head[:57] + "...", description=text)


def persona_text(persona: Persona) -> str:
    """The persona as the prompts show it, its name once: a description that already names the
    character (`Ebenezer Scrooge from ...` for `Ebenezer Scrooge (A Christmas Carol)`) stands alone."""
    if not persona.description:
        return persona.name
    head = persona.name.split("(")[0].strip().casefold()
    if head and head in persona.description.casefold():
        return persona.description
    return f"{persona.name}: {persona.description}"


def _listing(cues: Iterable[Cue]) -> str:
    return "\n".join(f"- `{cue.name}`: {cue.description}" for cue in cues)


def motion_bounds(vocabulary: Vocabulary) -> tuple[int, int]:
    """Between ceil(M/4) and floor(M/2) motions (the paper's 0.25M and 0.5M), at least one."""
    count = len(vocabulary.motion_names)
    upper = max(1, math.floor(0.5 * count))
    return min(math.ceil(0.25 * count), upper), upper


def planned_calls(mode: Mode, states: int, observations: int, samples: int = 1) -> int:
    """Calls of a build from scratch with valid answers: the paper's 2 + |s| + |s|·|O|, or |s| + 3
    (|O| counts the observations asked about: the vocabulary's possible ones)."""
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
    kept = cache if cache is not None else AnswerCache(None)

    async def build() -> Infusion:
        try:
            return await _infuse_with(persona, vocabulary, llm, options, kept, on_progress)
        finally:
            await llm.aclose()  # this loop's connections; the backend opens new ones when reused

    infusion = _run(build())
    seconds = clock() - started
    infusion.database.provenance.seconds = round(seconds, 3)
    return replace(infusion, summary=replace(infusion.summary, seconds=seconds))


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
    infusion = await _infuse_with(persona, vocabulary, llm, options, cache, on_progress)
    return infusion.database, infusion.summary


async def _infuse_with(
    persona: Persona,
    vocabulary: Vocabulary,
    llm: LLM,
    options: InfuseOptions,
    cache: AnswerCache,
    on_progress: Progress | None,
) -> Infusion:
    session = _Session(persona, vocabulary, llm, options, cache, on_progress)
    database = await session.build()
    summary = session.summary(0.0, [s.name for s in database.states])
    return Infusion(database, summary, reasoning=dict(session.reasoning))


def _read(model: type[answers.Answer], completion: Completion) -> answers.Answer:
    if completion.finish_reason == "length":
        raise answers.InvalidAnswer("the answer was cut off; answer shorter, with the JSON only")
    return answers.read_answer(model, completion.text)


async def _settle(coroutines: Sequence[Awaitable[T]]) -> list[T]:
    """Await them all, then raise the first failure: every answer that can arrive is cached first."""
    results = await asyncio.gather(*coroutines, return_exceptions=True)
    for result in results:
        if isinstance(result, BaseException):
            raise result
    return results  # type: ignore[return-value]  # no exceptions left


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
    reasoning: dict[str, str] = field(default_factory=dict)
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
        lower, upper = motion_bounds(vocab)
        self.planned = 1  # grows once the number of states is known
        motions = await self._select_motions(lower, upper)
        faces_calls = len(motions) if options.mode == "paper" else 1
        per_state = len(vocab.possible_keys) if options.mode == "paper" else 1
        self.planned = 2 + faces_calls + options.samples * per_state * len(motions)
        faces = await self._faces(motions)
        states = [State(name=m, motion=m, face=faces[m]) for m in motions]
        # the initial state and the rows need only the states: asked together
        steps: list[Awaitable[Any]] = [
            self._initial(states),
            *(self._transitions(m, states) for m in motions),
        ]
        initial, *rows = await _settle(steps)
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
        vocab = self.vocabulary
        text = prompt("motions").substitute(lower=lower, upper=upper, motions=_listing(vocab.motions))
        answer = await self._ask("motions", text, answers.motions_answer(vocab.motion_names, lower, upper))
        return list(answer.motions)

    async def _faces(self, motions: list[str]) -> dict[str, str]:
        vocab = self.vocabulary
        faces = _listing(vocab.faces)
        cues = {m.name: m for m in vocab.motions}
        if self.options.mode == "paper":
            model = answers.face_answer(vocab.face_names)

            async def face(motion: str) -> str:
                text = prompt("face").substitute(
                    faces=faces, motion=motion, description=cues[motion].description
                )
                answer = await self._ask(f"face for {motion}", text, model)
                return str(answer.face)

            return dict(zip(motions, await _settle([face(m) for m in motions]), strict=True))
        text = prompt("faces").substitute(faces=faces, motions=_listing(cues[m] for m in motions))
        answer = await self._ask("faces", text, answers.faces_answer(tuple(motions), vocab.face_names))
        return answers.as_mapping(answer.faces)

    async def _initial(self, states: list[State]) -> str:
        names = tuple(s.name for s in states)
        text = prompt("initial").substitute(states=self._states_listing(states))
        answer = await self._ask("initial state", text, answers.initial_answer(names))
        return str(answer.initial_state)

    async def _transitions(self, state: str, states: list[State]) -> dict[str, NextState]:
        vocab = self.vocabulary
        keys = vocab.possible_keys
        names = tuple(s.name for s in states)
        common = {"states": self._states_listing(states), "state": state}
        answers_by_sample: list[dict[str, str]]
        if self.options.mode == "paper":
            model = answers.next_state_answer(names)

            async def pair(key: str, sample: int) -> str:
                text = prompt("transition").substitute(common, observation=vocab.describe(key), key=key)
                answer = await self._ask(f"{state} + {key}", text, model, sample)
                return str(answer.next_state)

            samples = [[pair(k, s) for k in keys] for s in range(self.options.samples)]
            nexts = await _settle([c for sample in samples for c in sample])
            answers_by_sample = [
                dict(zip(keys, nexts[i * len(keys) : (i + 1) * len(keys)], strict=True))
                for i in range(self.options.samples)
            ]
        else:
            observations = "\n".join(f"- `{key}`: {vocab.describe(key)}" for key in keys)
            text = prompt("transitions").substitute(common, observations=observations)
            model = answers.transitions_answer(names, keys)
            replies = await _settle(
                [self._ask(f"transitions of {state}", text, model, s) for s in range(self.options.samples)]
            )
            answers_by_sample = [answers.as_mapping(reply.transitions) for reply in replies]
        row = {key: probability_row(Counter(a[key] for a in answers_by_sample)) for key in keys}
        return vocab.complete_row(row)

    # -- asking ----------------------------------------------------------------------------

    def _states_listing(self, states: list[State]) -> str:
        motions = {m.name: m.description for m in self.vocabulary.motions}
        faces = {f.name: f.description for f in self.vocabulary.faces}
        return "\n".join(
            f"- `{s.name}`: motion {s.motion} ({motions[s.motion]}) with the face {s.face} ({faces[s.face]})"
            for s in states
        )

    async def _ask(self, step: str, question: str, model: type[answers.Answer], sample: int = 0) -> Any:
        """Ask until the answer is valid, sending each invalid one back with its error.

        Only a valid answer is cached, under the question's key: a rerun reuses it without a call,
        and a rerun of a step that failed asks again.
        """
        system = prompt("system").substitute(persona=persona_text(self.persona))
        conversation: tuple[tuple[str, str], ...] = (("system", system), ("user", question))
        schema = answers.json_schema(model)

        def request(messages: tuple[tuple[str, str], ...]) -> Request:
            return Request(
                messages=messages,
                schema_name=model.__name__,
                schema=schema,
                sketch=answers.sketch(model),
                temperature=self.options.temperature,
                seed=self.options.seed,
                sample=sample,
            )

        key = request(conversation).cache_key(self.llm.model)
        hit = self.cache.get(key)
        if hit is not None:
            try:
                answer = _read(model, hit)
            except answers.InvalidAnswer:
                pass  # kept by another version of the pipeline: ask again
            else:
                self.cached += 1
                return self._answered(step, answer)
        error = ""
        for attempt in range(self.options.repairs + 1):
            if attempt:
                self.repairs += 1
            completion = await self._complete(request(conversation))
            try:
                answer = _read(model, completion)
            except answers.InvalidAnswer as bad:
                error = str(bad)
                repair = prompt("repair").substitute(error=error)
                conversation += (("assistant", completion.text), ("user", repair))
                continue
            self.cache.put(key, self.llm.model, completion)
            return self._answered(step, answer)
        raise LLMError(
            f"{self.llm.model}: {step}: no valid answer after {self.options.repairs + 1} tries ({error})"
        )

    def _answered(self, step: str, answer: answers.Answer) -> answers.Answer:
        self.reasoning[step] = answer.reasoning
        self.answered += 1
        if self.on_progress is not None:
            self.on_progress(step, self.answered, max(self.planned, self.answered))
        return answer

    async def _complete(self, request: Request) -> Completion:
        async with self._slots:
            completion = await self.llm.complete(request)
        self.calls += 1
        self.tokens_in += completion.tokens_in
        self.tokens_out += completion.tokens_out
        return completion
