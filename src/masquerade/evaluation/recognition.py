"""Can personas be told apart from behaviour alone? The paper's character study, without people.

Every persona runs through a scenario suite on the simulated clock: shipped scenarios with several
seeds (noise and stochastic rows differ) and randomised crowds generated from a seed. Each run is
recorded as a `Trace`: what the robot decided in answer to which observation, and how long it
showed each motion and face with or without people in view.

- **Behaviour observer**: a nearest-centroid classifier (Euclidean distance to each persona's mean
  feature vector) on trace features: for every observation factor value, the distribution of the
  motions and faces the robot chose in answer to it, plus the time shares of motions and faces
  with people present and with nobody. It trains on one half of the suite and is tested on the
  other: different shipped scenarios *and* different seeds (training uses even seeds, testing odd).
  Nearest centroid is written with numpy: scikit-learn is not a dependency, and the rule is two lines.
- **LLM observer**: each test run told in words (what people did, what the robot did, with the
  vocabulary's descriptions), the model picks the most similar of the paper's six characters and
  rates the fit 0-100, the study's questions S5 and S6.

Both go through the study's fit-weighted confusion matrix (`study.confusion_matrix`); the
behaviour observer answers with fit 100, so its matrix is the plain column-normalised count.

- **Trait check** of the four personality presets, in every scenario (seeds averaged), on two
  engagement measures over the time someone is in view:
  `addressing`: share of time the robot's motion is a gesture addressed to the person (waves,
  beckoning, bow, teasing, pushing away), rather than one turned to itself (reading, yawning,
  standing still, looking around, crossing the arms, hiding, crying); extroverted > introverted.
  `welcoming`: mean of the share of time in a welcoming motion (waves, beckoning, bow) and the share
  with a friendly face (smile, excited, yes, nodding); cooperative > uncooperative.
  These cue sets are written here from the vocabulary's descriptions, independently of the offline
  infuser's annotations, so the check does not grade the infuser with its own key.
"""

from __future__ import annotations

import asyncio
import math
from collections import Counter, defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from masquerade.evaluation.study import CHARACTERS, Answer, ConfusionMatrix, confusion_matrix
from masquerade.events import DecisionEvent, Event, FaceEvent, FrameEvent
from masquerade.io import InputError
from masquerade.perception.sources.scenario import (
    Enter,
    Leave,
    Look,
    Noise,
    RaiseHand,
    Scenario,
    SimSource,
    TurnAway,
    Visitor,
    WalkTo,
    Wave,
    load_scenario,
)
from masquerade.vocabulary import NOBODY_KEY, Observation, Vocabulary

if TYPE_CHECKING:
    from masquerade.actions.library import ActionLibrary
    from masquerade.persona.llm import LLM, Request

CHARACTER_PRESETS: dict[str, str] = {
    "cowardly-lion": "Cowardly Lion",
    "minion": "Minion",
    "scrooge": "Scrooge",
    "spock": "Spock",
    "captain-america": "Captain America",
    "sloth": "Sloth",
}
PERSONALITY_PRESETS = (
    "extroverted-cooperative",
    "introverted-cooperative",
    "extroverted-uncooperative",
    "introverted-uncooperative",
)
SHIPPED = ("greeting", "two_people", "crowd", "shy_visitor", "cafe")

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
CROWD_SECONDS = 60.0
_MAX_FRAME_GAP = 0.1  # s: time credited per frame at most, so a camera gap is not counted as shown


def label_of(persona: str) -> str:
    """The study's name of a character preset (`cowardly-lion` → `Cowardly Lion`), else the name itself."""
    return CHARACTER_PRESETS.get(persona, persona)


# ---------------------------------------------------------------- the scenario suite


def random_visitor(
    rng: np.random.Generator, enter_at: float, leave_at: float | None, end: float, person_id: str
) -> Visitor:
    """Someone who walks in, does random things (look, turn away, wave, raise a hand, walk
    somewhere) with pauses between, and leaves at `leave_at` (None: still there at `end`)."""

    def spot() -> dict[str, float]:
        return {"distance": float(rng.uniform(0.8, 3.6)), "heading": float(rng.uniform(-50.0, 50.0))}

    enter = float(rng.uniform(2.0, 4.0))
    timeline: list[Any] = [
        Enter(
            do="enter", at=enter_at, side="left" if rng.random() < 0.5 else "right", duration=enter, **spot()
        )
    ]
    t = enter_at + enter + float(rng.uniform(0.2, 2.0))
    stop = (leave_at if leave_at is not None else end) - 0.5
    while True:
        kind = rng.choice(
            ["look", "turn_away", "wave", "raise_hand", "walk_to"], p=[0.3, 0.2, 0.2, 0.15, 0.15]
        )
        duration = float(rng.uniform(1.5, 4.0))
        if t + duration >= stop:
            break
        hand = str(rng.choice(["left", "right", "both"]))
        if kind == "look":
            timeline.append(Look(do="look", at=t))
        elif kind == "turn_away":
            timeline.append(
                TurnAway(do="turn_away", at=t, angle=float(rng.choice([-1, 1]) * rng.uniform(60, 180)))
            )
        elif kind == "wave":
            timeline.append(Wave(do="wave", at=t, hand=hand, duration=duration))
        elif kind == "raise_hand":
            timeline.append(RaiseHand(do="raise_hand", at=t, hand=hand, duration=duration))
        else:
            timeline.append(WalkTo(do="walk_to", at=t, duration=duration, **spot()))
        t += duration + float(rng.uniform(0.3, 3.0))
    if leave_at is not None:
        side = "left" if rng.random() < 0.5 else "right"
        timeline.append(
            Leave(do="leave", at=max(leave_at, t), side=side, duration=float(rng.uniform(2.0, 4.0)))
        )
    return Visitor(id=person_id, height=float(rng.uniform(1.2, 1.95)), timeline=tuple(timeline))


def random_crowd(
    rng: np.random.Generator,
    *,
    name: str,
    duration: float = CROWD_SECONDS,
    max_people: int = 4,
    mean_stay: float = 30.0,
    gaps: bool = False,
) -> Scenario:
    """People arriving and leaving at random for `duration` s, never more than `max_people` at once.

    The arrival rate changes every two minutes (from quiet to busy), so a long crowd has empty
    stretches and full ones; stays are exponential with mean `mean_stay` s. Keypoint noise and
    dropouts are drawn per crowd; with `gaps`, a few camera hiccups of 0.2-2 s are added.
    """
    visitors: list[Visitor] = []
    leaving: list[float] = []  # when each present visitor will have left
    t = 0.0
    block = 120.0
    while t < duration:
        block_end = min(t + block, duration)
        rate = float(rng.uniform(0.0, 1.5 * max_people / mean_stay))
        while rate > 0:
            t += float(rng.exponential(1.0 / rate))
            if t >= block_end:
                break
            leaving = [end for end in leaving if end > t]
            if len(leaving) >= max_people:
                continue
            stay = float(rng.exponential(mean_stay)) + 5.0
            leave_at = t + stay if t + stay + 10.0 < duration else None
            visitor = random_visitor(rng, t, leave_at, duration, f"p{len(visitors) + 1}")
            last = visitor.timeline[-1]
            visitors.append(visitor)
            leaving.append(last.at + last.duration if isinstance(last, Leave) else math.inf)
        t = block_end
    hiccups: list[dict[str, float]] = []
    if gaps:
        for start in np.sort(rng.uniform(0.0, duration - 3.0, size=max(1, int(duration // 600)))):
            hiccups.append({"start": float(start), "end": float(start + rng.uniform(0.2, 2.0))})
    return Scenario.model_validate(
        {
            "name": name,
            "description": f"a random crowd of up to {max_people} people for {duration:g} s",
            "duration": duration,
            "noise": Noise(sigma=float(rng.uniform(0.003, 0.02)), dropout=float(rng.uniform(0.0, 0.08))),
            "gaps": hiccups,
            "visitors": visitors,
        }
    )


@dataclass(frozen=True, slots=True)
class Case:
    """One run of the suite: a scenario, its name, the seed, and the half it belongs to."""

    scenario: Scenario
    name: str
    seed: int
    split: str  # "train" | "test"


def suite(scenarios: Sequence[str], seeds: int, crowds: int | None = None) -> list[Case]:
    """The shipped scenarios split alternately (1st, 3rd, ... train; 2nd, 4th, ... test), each run
    with `seeds` seeds (even for training, odd for testing), and `crowds` random crowds per half
    (default `seeds`; a crowd's layout comes from its seed)."""
    if seeds < 1:
        raise InputError(f"--seeds must be at least 1, not {seeds}")
    cases = []
    for i, argument in enumerate(scenarios):
        split = "train" if i % 2 == 0 else "test"
        offset = 0 if split == "train" else 1
        name = Path(argument).stem if argument.endswith((".yaml", ".yml", ".json")) else argument
        scenario = load_scenario(argument)
        cases += [Case(scenario, name, 2 * k + offset, split) for k in range(seeds)]
    for k in range(seeds if crowds is None else crowds):
        for split, seed in (("train", 2 * k), ("test", 2 * k + 1)):
            crowd = random_crowd(np.random.default_rng([7, seed]), name=f"random-{seed}")
            cases.append(Case(crowd, crowd.name, seed, split))
    return cases


# ---------------------------------------------------------------- traces


@dataclass(frozen=True, slots=True)
class Choice:
    """One decision: the observation it answered and the motion and face it chose."""

    t: float
    observation: str
    person: str | None
    motion: str
    face: str


@dataclass(frozen=True, slots=True)
class Trace:
    persona: str
    case: Case
    choices: tuple[Choice, ...]
    shown_with_people: dict[str, float]  # "motion:NAME" / "face:NAME" → seconds shown with someone in view
    shown_alone: dict[str, float]  # the same with nobody in view
    seconds_with_people: float
    seconds_alone: float


class TraceRecorder:
    """A subscriber keeping a run's decisions and how long each cue was shown, with people or alone."""

    def __init__(self) -> None:
        self.choices: list[Choice] = []
        self.with_people: defaultdict[str, float] = defaultdict(float)
        self.alone: defaultdict[str, float] = defaultdict(float)
        self._motion: str | None = None
        self._face: str | None = None
        self._last_frame: float | None = None

    def on_event(self, event: Event) -> None:
        if isinstance(event, DecisionEvent):
            self.choices.append(Choice(event.t, event.observation, event.person, event.motion, event.face))
            self._motion = event.motion
        elif isinstance(event, FaceEvent):
            self._face = event.face
        elif isinstance(event, FrameEvent):
            if self._last_frame is not None:
                elapsed = min(event.t - self._last_frame, _MAX_FRAME_GAP)
                counter = self.with_people if event.people else self.alone
                counter["seconds"] += elapsed
                if self._motion is not None:
                    counter[f"motion:{self._motion}"] += elapsed
                if self._face is not None:
                    counter[f"face:{self._face}"] += elapsed
            self._last_frame = event.t

    def trace(self, persona: str, case: Case) -> Trace:
        def shown(counter: dict[str, float]) -> dict[str, float]:
            return {key: value for key, value in counter.items() if key != "seconds"}

        return Trace(
            persona,
            case,
            tuple(self.choices),
            shown(self.with_people),
            shown(self.alone),
            self.with_people["seconds"],
            self.alone["seconds"],
        )


def run_trace(persona: str, case: Case, library: ActionLibrary, vocabulary: Vocabulary) -> Trace:
    """Run one persona through one case on the simulated clock."""
    from masquerade.session import open_runtime

    source = SimSource(case.scenario, np.random.default_rng(case.seed))
    runtime = open_runtime(
        persona,
        source,
        seed=case.seed,
        library=library,
        vocabulary=vocabulary,
        source_name=f"sim:{case.name}",
    )
    recorder = TraceRecorder()
    runtime.bus.subscribe(recorder)
    try:
        runtime.run()
    finally:
        runtime.driver.close()
        runtime.source.close()
    return recorder.trace(persona, case)


def run_suite(
    personas: Sequence[str],
    cases: Sequence[Case],
    library: ActionLibrary,
    vocabulary: Vocabulary,
    progress: Callable[[str], None] | None = None,
) -> list[Trace]:
    traces = []
    for persona in personas:
        for case in cases:
            if progress is not None:
                progress(f"{persona} in {case.name} (seed {case.seed})")
            traces.append(run_trace(persona, case, library, vocabulary))
    return traces


# ---------------------------------------------------------------- the behaviour observer


def _distribution(counts: Counter[str], names: Sequence[str]) -> np.ndarray:
    total = sum(counts[name] for name in names)
    return np.array([counts[name] / total for name in names]) if total else np.zeros(len(names))


def trace_features(trace: Trace, vocabulary: Vocabulary) -> np.ndarray:
    """The features of a trace (fixed order given the vocabulary), all shares in [0, 1].

    For each factor value (and `nobody`): the motion and face distribution of the decisions whose
    observation has that value, backed off to the trace's overall distribution when there were
    none; then the time shares of motions and faces with people present, and of motions alone.
    """
    motions, faces = vocabulary.motion_names, vocabulary.face_names
    overall_motions = Counter(choice.motion for choice in trace.choices)
    overall_faces = Counter(choice.face for choice in trace.choices)
    by_value: dict[str, tuple[Counter[str], Counter[str]]] = {}
    for choice in trace.choices:
        observation = Observation.parse(choice.observation)
        keys = [f"{f}={v}" for f, v in observation.values] or [NOBODY_KEY]
        for key in keys:
            motion_counts, face_counts = by_value.setdefault(key, (Counter(), Counter()))
            motion_counts[choice.motion] += 1
            face_counts[choice.face] += 1
    values = [
        f"{factor}={value}" for factor, options in vocabulary.factor_values.items() for value in options
    ]
    parts = []
    for key in [*values, NOBODY_KEY]:
        motion_counts, face_counts = by_value.get(key, (overall_motions, overall_faces))
        parts += [_distribution(motion_counts, motions), _distribution(face_counts, faces)]

    def shares(shown: dict[str, float], kind: str, names: Sequence[str], seconds: float) -> np.ndarray:
        return np.array([shown.get(f"{kind}:{name}", 0.0) / seconds if seconds else 0.0 for name in names])

    parts += [
        shares(trace.shown_with_people, "motion", motions, trace.seconds_with_people),
        shares(trace.shown_with_people, "face", faces, trace.seconds_with_people),
        shares(trace.shown_alone, "motion", motions, trace.seconds_alone),
    ]
    return np.concatenate(parts)


@dataclass(frozen=True, slots=True)
class NearestCentroid:
    """Each class is its training mean; a sample belongs to the nearest mean (Euclidean)."""

    labels: tuple[str, ...]
    centroids: np.ndarray

    @classmethod
    def fit(cls, features: np.ndarray, labels: Sequence[str]) -> NearestCentroid:
        names = tuple(dict.fromkeys(labels))
        array = np.asarray(labels)
        return cls(names, np.stack([features[array == name].mean(axis=0) for name in names]))

    def predict(self, features: np.ndarray) -> list[str]:
        distances = np.linalg.norm(features[:, None, :] - self.centroids[None, :, :], axis=2)
        return [self.labels[i] for i in distances.argmin(axis=1)]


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


def _run_name(trace: Trace) -> str:
    return f"{trace.persona}@{trace.case.name}#{trace.case.seed}"


def _labels(traces: Sequence[Trace]) -> tuple[str, ...]:
    """The six characters when only they were shown, else the personas shown."""
    shown = tuple(dict.fromkeys(label_of(t.persona) for t in traces))
    return CHARACTERS if set(shown) <= set(CHARACTERS) else shown


def behavior_observer(traces: Sequence[Trace], vocabulary: Vocabulary) -> Recognition:
    """Train the nearest-centroid observer on the training runs, answer for the test runs."""
    train = [t for t in traces if t.case.split == "train"]
    test = [t for t in traces if t.case.split == "test"]
    if not train or not test:
        raise InputError("the suite needs runs to train on and runs to test on: give two scenarios or more")
    model = NearestCentroid.fit(
        np.stack([trace_features(t, vocabulary) for t in train]), [label_of(t.persona) for t in train]
    )
    predicted = model.predict(np.stack([trace_features(t, vocabulary) for t in test]))
    answers = tuple(
        Answer(_run_name(t), label_of(t.persona), chosen, 100.0)
        for t, chosen in zip(test, predicted, strict=True)
    )
    return Recognition("behavior", answers, confusion_matrix(answers, _labels(traces)), len(train), len(test))


# ---------------------------------------------------------------- the LLM observer

_CHARACTER_TEXT = {
    "Cowardly Lion": "The Cowardly Lion from The Wizard of Oz: timid, fearful, hides or cries, kind.",
    "Minion": "A Minion from Despicable Me: playful, mischievous, excited, teases people.",
    "Scrooge": "Ebenezer Scrooge from A Christmas Carol: grumpy, cold, irritable, wants people gone.",
    "Captain America": "Captain America from The Avengers: brave, confident, warm, greets everyone.",
    "Sloth": "Flash the sloth from Zootopia: extremely slow, sleepy, friendly and patient.",
    "Spock": "Spock from Star Trek: calm, logical, reserved, keeps a neutral face.",
}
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

    choices = "\n".join(f"- {name}: {_CHARACTER_TEXT[name]}" for name in CHARACTERS)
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
            errors.append(f"{_run_name(trace)}: {error}")
            continue
        answers.append(Answer(_run_name(trace), label_of(trace.persona), chosen, fit))
    if not answers:
        raise InputError(f"the model gave no usable answer; first problem: {errors[0]}")
    # the model chooses among the six; personas shown that are not among them get their own columns
    labels = tuple(dict.fromkeys([*CHARACTERS, *(a.shown for a in answers)]))
    return Recognition("llm", tuple(answers), confusion_matrix(answers, labels), 0, len(test), tuple(errors))


# ---------------------------------------------------------------- the trait check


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


# ---------------------------------------------------------------- the whole evaluation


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
    observer: str = "behavior",
    llm: LLM | None = None,
    traits: bool = True,
    library: ActionLibrary | None = None,
    vocabulary: Vocabulary | None = None,
    progress: Callable[[str], None] | None = None,
) -> Evaluation:
    """Run the suite for `personas` (and the personality presets for the trait check) and observe."""
    from masquerade.actions.library import load_library
    from masquerade.vocabulary import default_vocabulary

    if observer not in ("behavior", "llm"):
        raise InputError(f"unknown observer {observer!r}; one of: behavior, llm")
    if observer == "llm" and llm is None:
        raise InputError("the llm observer needs a language model: give --model and/or --base-url")
    vocab = vocabulary or default_vocabulary()
    library = library or load_library("default", motion_names=vocab.motion_names)
    cases = suite(scenarios, seeds, crowds)
    traces = run_suite(personas, cases, library, vocab, progress) if personas else []
    recognition = None
    if traces:
        recognition = (
            behavior_observer(traces, vocab) if observer == "behavior" else llm_observer(traces, vocab, llm)  # type: ignore[arg-type]
        )
    check = None
    if traits:
        extra = [p for p in PERSONALITY_PRESETS if p not in personas]
        check = trait_check([*traces, *run_suite(extra, cases, library, vocab, progress)])
    return Evaluation(recognition, check, tuple(cases))
