"""The embedded persona model: persona text → behaviour database with no network and no model file.

1. *Reading* (`traits.py`): the text's affect and Big Five traits from a curated lexicon, and the
   behaviour cues it names ("bows to every guest", "hides whenever anyone gets near"), each tied to
   the situations the text links it to.
2. *Appraisal*: every observation of the vocabulary is read as a social situation (greeting,
   approaching, attending, ignoring, leaving, crowding in, nobody), near or far.
3. *Plan*: for each situation, each motion scores its fit to the affect this persona would show
   there (valence, arousal, approach, dominance; `annotations.yaml`) plus the cues the text names
   for it and the persona's curiosity (openness); the best motion is the plan's reaction.
4. *States*: the plan's motions (4 to 6: the best runner-up fills a minor situation when the text
   names fewer, the least used give way when it names more), each with the face, among those that
   go with its motion, nearest to the affect of the situations it answers.
5. *Transitions*: every (state, observation) follows the plan, except where the current state holds
   as it would for the character (hiding while someone is close, reading while ignored) or is
   nearly as good and the persona is steady; an unpredictable persona gets stochastic rows.

Deterministic for a given text and vocabulary; `Explanation` says what was understood and why.
"""

from __future__ import annotations

import hashlib
import math
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

import yaml

from masquerade.behavior.database import (
    BehaviorDatabase,
    NextState,
    Persona,
    Provenance,
    State,
    VocabularyRef,
)
from masquerade.persona.traits import TRAITS, CueHit, Reading, find_cues, read_text
from masquerade.vocabulary import NOBODY, Observation, Vocabulary

AXES = ("valence", "arousal", "approach", "dominance")
AXIS_WEIGHTS = (1.0, 1.0, 1.2, 0.8)  # approach/avoid is what a passer-by reads first in a motion
FACE_WEIGHTS = (1.3, 0.8, 0.8, 1.2)  # and pleasant/unpleasant in a face
MINOR = ("greeting_close", "attending", "attending_close", "ignoring_close", "leaving_close")
DEFAULT_AGREEABLENESS = 0.3  # a robot the text says nothing about is polite
CUE_TIED = 1.6  # a motion the text names for this situation
CUE_USUAL = 1.1  # a motion the text names, in the situations it usually answers
CUE_ELSEWHERE = 0.15  # and a little everywhere else: it is this character's habit
CUE_NEGATED = -1.5  # "never cries"
CURIOSITY = 0.5  # openness makes looking around the way to pass time; closedness, standing still
POINTLESS = 1.5  # a gesture with nobody to address, or beckoning someone already near
HOLD_MARGIN = 1.0  # a holding state stays unless another fits this much better
STEADINESS = 0.35  # how much better another motion must fit before a steady persona changes
RESTLESS, VARIETY_MARGIN = 0.15, 0.35  # below this steadiness, a nearly as good motion follows a repeat
MIN_PROBABILITY = 0.05  # a stochastic row drops next states less likely than this
LITTLE_EVIDENCE = 2  # fewer lexicon words and cues than this: the text says too little
MIN_STATES, MAX_STATES = 4, 6


@dataclass(frozen=True, slots=True)
class Affect:
    valence: float = 0.0
    arousal: float = 0.0
    approach: float = 0.0
    dominance: float = 0.0

    def distance(self, other: Affect, weights: tuple[float, ...] = AXIS_WEIGHTS) -> float:
        return math.sqrt(
            sum(w * (getattr(self, a) - getattr(other, a)) ** 2 for a, w in zip(AXES, weights, strict=True))
        )

    def blend(self, other: Affect, share: float) -> Affect:
        """This affect moved `share` of the way toward `other`."""
        return Affect(*(getattr(self, a) + share * (getattr(other, a) - getattr(self, a)) for a in AXES))

    def __str__(self) -> str:
        return ", ".join(f"{a} {getattr(self, a):+.2f}" for a in AXES)


def mean_affect(affects: Sequence[Affect]) -> Affect:
    return Affect(*(sum(getattr(x, a) for x in affects) / len(affects) for a in AXES))


@dataclass(frozen=True, slots=True)
class Appraisal:
    """What an observation means socially: how much contact the person seeks (bid < 0: going),
    how far they invade the robot's space, and how strong the signal is."""

    situation: str
    bid: float
    intrusion: float
    intensity: float
    close: bool = False

    @property
    def place(self) -> str:
        """The situation, split into near and far where the two call for different answers."""
        split = self.close and self.situation in {"greeting", "attending", "ignoring", "leaving"}
        return f"{self.situation}_close" if split else self.situation


@dataclass(frozen=True, slots=True)
class MotionNotes:
    affect: Affect
    serves: tuple[str, ...]
    faces: tuple[str, ...]
    holds: str | None
    needs: str | None


@dataclass(frozen=True, slots=True)
class Cues:
    motions: dict[str, MotionNotes]
    faces: dict[str, Affect]


DATA_FILES = ("lexicon.txt", "cues.yaml", "annotations.yaml")


@cache
def data_digest() -> str:
    """Which lexicon, cues and annotations built a database (sha256 of the three files, shortened)."""
    digest = hashlib.sha256()
    for name in DATA_FILES:
        digest.update((resources.files("masquerade.persona") / name).read_bytes())
    return digest.hexdigest()[:16]


@cache
def _annotation_file() -> dict[str, Any]:
    text = (resources.files("masquerade.persona") / "annotations.yaml").read_text(encoding="utf-8")
    data: dict[str, Any] = yaml.safe_load(text)
    return data


def annotate(vocabulary: Vocabulary) -> Cues:
    """The notes on each cue of the vocabulary; unannotated cues are neutral, serve nothing, any face."""
    data = _annotation_file()

    def affect(entry: Mapping[str, Any]) -> Affect:
        return Affect(*(float(entry.get(axis, 0.0)) for axis in AXES))

    motions = {}
    for name in vocabulary.motion_names:
        entry = data["motions"].get(name, {})
        faces = tuple(f for f in entry.get("faces", ()) if f in vocabulary.face_names)
        motions[name] = MotionNotes(
            affect(entry),
            tuple(entry.get("serves", ())),
            faces or vocabulary.face_names,
            entry.get("holds"),
            entry.get("needs"),
        )
    return Cues(motions, {name: affect(data["faces"].get(name, {})) for name in vocabulary.face_names})


def appraise(observation: Observation) -> Appraisal:
    """Read an observation of the paper's factors as a social situation (missing factors are neutral)."""
    if observation.is_nobody:
        return Appraisal("nobody", 0.0, 0.0, 0.0)
    hands_text = observation.get("raised_hands") or "0"
    hands = int(hands_text) if hands_text.isdigit() else 0
    close = observation.get("distance") == "close"
    gaze = observation.get("gaze") == "gaze"
    waving = observation.get("hand_velocity") == "waving" and hands > 0
    moving = observation.get("approaching") or "static"
    if moving == "leave":
        return Appraisal("leaving", -0.5 + 0.5 * waving + 0.2 * gaze, 0.0, 0.3 + 0.2 * waving, close)
    if close and (moving == "approach" or hands == 2):
        bid = 0.4 + 0.2 * gaze + 0.2 * (hands > 0)
        return Appraisal("crowding_in", bid, 1.0, 0.8 + 0.1 * waving + 0.1 * (hands == 2), close)
    if hands and (waving or gaze):
        bid = 0.7 + 0.1 * (hands == 2) + 0.1 * waving + 0.1 * gaze
        # from afar a greeting asks for a bigger answer
        intensity = 0.4 + 0.2 * (hands == 2) + 0.2 * waving + 0.2 * (not close)
        return Appraisal("greeting", bid, 0.4 * close, intensity, close)
    if moving == "approach":
        return Appraisal("approaching", 0.5 + 0.2 * gaze + 0.1 * (hands > 0), 0.5, 0.5, close)
    if gaze or hands:
        return Appraisal("attending", 0.4 if gaze else 0.3, 0.3 * close, 0.3, close)
    return Appraisal("ignoring", 0.0, 0.3 * close, 0.1, close)


@dataclass(frozen=True, slots=True)
class Character:
    """The traits the plan works with: the text's reading with the polite default filled in."""

    openness: float
    conscientiousness: float
    extraversion: float
    agreeableness: float
    neuroticism: float
    valence: float
    arousal: float
    dominance: float

    @classmethod
    def of(cls, reading: Reading) -> Character:
        s = reading.scores
        agreeable = s["agreeableness"] + DEFAULT_AGREEABLENESS * (1 - abs(s["agreeableness"]))
        return cls(
            s["openness"],
            s["conscientiousness"],
            s["extraversion"],
            agreeable,
            s["neuroticism"],
            s["valence"],
            s["arousal"],
            s["dominance"],
        )

    @property
    def unpredictability(self) -> float:
        """Impulsive (low conscientiousness), imaginative and moody personas are hard to predict."""
        return (
            max(0.0, -self.conscientiousness) * 0.6
            + max(0.0, self.openness) * 0.2
            + max(0.0, self.neuroticism) * 0.25 * max(0.0, -self.conscientiousness + 0.5)
        )

    @property
    def steadiness(self) -> float:
        """Introverted, conscientious and calm personas keep what they are doing."""
        calm = max(0.0, -self.arousal)
        return max(0.0, (1 - self.extraversion) / 2 + 0.4 * max(self.conscientiousness, 0) + 0.3 * calm - 0.3)


# What anyone would show in each situation (the social script), as (valence, arousal, approach,
# dominance); a persona's traits move its answer away from it.
SCRIPTS = {
    "greeting": Affect(0.55, 0.2, 0.5, 0.0),  # a wave is answered
    "approaching": Affect(0.45, -0.1, 0.4, -0.1),  # someone coming is acknowledged
    "attending": Affect(0.4, 0.0, 0.35, 0.0),
    "crowding_in": Affect(0.1, -0.3, -0.1, 0.0),  # someone very near calls for restraint
    "ignoring": Affect(0.1, 0.0, 0.1, 0.1),  # one goes about one's business
    "leaving": Affect(0.45, 0.1, 0.4, 0.0),  # a goodbye
    "nobody": Affect(0.05, -0.3, 0.0, 0.05),
}


def wanted_affect(ch: Character, appraisal: Appraisal) -> Affect:
    """The affect this persona would show in this situation: the social script, moved by the traits.

    A social bid is answered warmly when agreeable and refused when not, eagerly when extraverted;
    an intrusion is a threat for the anxious, met with fear when submissive and with anger when
    dominant or disagreeable; someone leaving is called back by the extraverted and warm. The
    text's mood (valence, arousal, dominance) colours everything.
    """
    e, n, c = ch.extraversion, ch.neuroticism, ch.conscientiousness
    warmth = ch.agreeableness - DEFAULT_AGREEABLENESS  # 0 for a text that says nothing
    anxious = max(n, 0.0)
    fear = anxious * (1 + ch.agreeableness) / 2 * (1 - max(ch.dominance, 0.0)) + 0.3 * max(-ch.dominance, 0.0)
    hostility = max(-ch.agreeableness, 0.0)
    anger = anxious * (1 - ch.agreeableness) / 2 + 0.5 * hostility + 0.3 * max(ch.dominance, 0.0) * hostility
    social, going = max(appraisal.bid, 0.0), max(-appraisal.bid, 0.0)
    u, k = appraisal.intrusion, appraisal.intensity
    script = SCRIPTS[appraisal.situation]
    presence = 0.5 + 0.5 * max(u, social, going)  # a mood shows most in front of someone
    valence = (
        script.valence
        + presence * (0.5 * ch.valence + 0.4 * warmth + 0.15 * e - 0.1 * n)
        - 0.4 * u * (fear + anger)
    )
    arousal = (
        script.arousal
        + presence * (0.5 * ch.arousal * (1 - 0.6 * anxious) + 0.2 * n - 0.15 * c)  # nerves are no zest
        + 0.35 * max(e, 0.0) * (0.5 + k)
        + u * (0.4 * anxious + 0.3 * max(-e, 0.0))  # closeness stirs the anxious and the introverted
    )
    approach = (
        script.approach
        + social * (0.8 * warmth + 0.4 * e + 0.4 * min(ch.arousal, 0.0))  # the sleepy make no effort
        + (1 - social) * 0.3 * e
        + going * (0.4 * e + 0.3 * warmth)
        - u * (0.6 * fear + 0.8 * anger)
    )
    dominance = (
        script.dominance
        + presence * (0.5 * ch.dominance + 0.2 * e)
        + (0.3 + 0.35 * (u + social)) * (0.8 * anger - fear)
    )
    return Affect(*(max(-1.0, min(1.0, value)) for value in (valence, arousal, approach, dominance)))


@dataclass(frozen=True, slots=True)
class Explanation:
    summary: str  # one line: what was understood, or that the text said too little
    little_evidence: bool
    lines: tuple[str, ...]


@dataclass
class _Plan:
    """Scores of every motion in every place, the reaction chosen for each place, and why."""

    scores: dict[str, dict[str, float]]  # place → motion → score
    tied: dict[str, set[str]]  # place → motions the text names for it
    reasons: dict[str, dict[str, list[str]]]  # place → motion → cue evidence
    choice: dict[str, str]

    def best(self, place: str, among: Sequence[str]) -> str:
        return max(among, key=lambda m: (self.scores[place][m], m in self.tied[place], m))

    def gap(self, place: str, motion: str) -> float:
        """How much worse `motion` fits `place` than the chosen reaction."""
        return self.scores[place][self.choice[place]] - self.scores[place][motion]


def _resolve(hit: CueHit, greeting: dict[str, float]) -> str | None:
    """One motion for a cue: among alternatives ("wave": big or small), the one that fits best."""
    known = [name for name in hit.names if name in greeting]
    return max(known, key=lambda m: (greeting[m], m)) if known else None


def _plan(
    character: Character,
    cues: Cues,
    hits: list[CueHit],
    places: dict[str, list[Appraisal]],
) -> _Plan:
    motions = list(cues.motions)
    scores: dict[str, dict[str, float]] = {}
    for place, appraisals in places.items():
        wanted = [wanted_affect(character, ap) for ap in appraisals]
        scores[place] = {
            m: -sum(w.distance(cues.motions[m].affect) for w in wanted) / len(wanted) for m in motions
        }
    for place, appraisals in places.items():  # a gesture needs someone there, an invitation someone far
        for m in motions:
            needs = cues.motions[m].needs
            if (needs == "someone" and place == "nobody") or (
                needs == "someone far" and (place == "nobody" or appraisals[0].close)
            ):
                scores[place][m] -= POINTLESS
    curious = CURIOSITY * character.openness
    for place in places:
        if place.split("_close")[0] in {"ignoring", "attending", "nobody"}:
            if "look_around" in scores[place]:
                scores[place]["look_around"] += curious
            if "standstill" in scores[place]:
                scores[place]["standstill"] -= curious
    tied: dict[str, set[str]] = defaultdict(set)
    reasons: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for hit in (h for h in hits if h.kind == "motion"):
        motion = _resolve(hit, scores.get("greeting", scores[next(iter(places))]))
        if motion is None:
            continue
        serves = cues.motions[motion].serves
        for place in places:
            situation = place.split("_close")[0]
            if hit.negated:
                bonus, why = CUE_NEGATED, f'"{hit.words}" (negated)'
            elif hit.situations:
                bonus = CUE_TIED if situation in hit.situations else CUE_ELSEWHERE
                why = f'"{hit.words}" when {"/".join(hit.situations)}'
            else:
                bonus = CUE_USUAL if situation in serves else CUE_ELSEWHERE
                why = f'"{hit.words}"'
            scores[place][motion] += bonus
            if bonus >= CUE_USUAL:
                tied[place].add(motion)
                reasons[place][motion].append(why)
    plan = _Plan(scores, tied, reasons, {})
    plan.choice = {place: plan.best(place, motions) for place in places}
    return plan


def _fit_state_count(plan: _Plan, motions: Sequence[str], lower: int, upper: int) -> list[str]:
    """Between `lower` and `upper` distinct reactions: the most used win, runners-up fill minor places."""
    chosen = list(dict.fromkeys(plan.choice.values()))
    while len(chosen) > upper:
        uses = {m: sum(c == m for c in plan.choice.values()) for m in chosen}
        drop = min(chosen, key=lambda m: (uses[m], sum(plan.scores[p][m] for p in plan.choice), m))
        chosen.remove(drop)
        plan.choice = {p: (c if c != drop else plan.best(p, chosen)) for p, c in plan.choice.items()}
    minor = [p for p in MINOR if p in plan.choice]
    while len(chosen) < lower:
        free = [p for p in minor if sum(c == plan.choice[p] for c in plan.choice.values()) > 1] or minor
        candidates = [m for m in motions if m not in chosen]
        if not candidates or not free:
            break
        motion, place = min(
            ((m, p) for m in candidates for p in free), key=lambda mp: (plan.gap(mp[1], mp[0]), mp)
        )
        plan.choice[place] = motion
        chosen.append(motion)
        minor.remove(place)
    return [m for m in motions if m in chosen]


def probability_row(weights: Mapping[str, float]) -> NextState:
    """Positive weights as a next-state row: one name when one state has it all, else probabilities
    rounded so that they still sum to 1."""
    total = sum(weights.values())
    kept = {m: w / total for m, w in weights.items() if w / total >= MIN_PROBABILITY}
    if len(kept) == 1:
        return next(iter(kept))
    kept_total = sum(kept.values())
    row = {m: round(w / kept_total, 6) for m, w in sorted(kept.items(), key=lambda item: (-item[1], item[0]))}
    top = next(iter(row))
    row[top] = round(row[top] + 1.0 - sum(row.values()), 6)
    return row


def _holds(notes: MotionNotes, appraisal: Appraisal) -> bool:
    if notes.holds == "close":
        return appraisal.close and appraisal.situation != "leaving"
    if notes.holds == "away":
        return appraisal.situation in {"ignoring", "leaving", "nobody"}
    if notes.holds == "unbidden":  # nobody asks for it: far off, not waving, not coming
        return not appraisal.close and appraisal.situation in {"ignoring", "attending", "leaving", "nobody"}
    return False


def _next_state(
    plan: _Plan,
    cues: Cues,
    character: Character,
    states: list[str],
    current: str,
    appraisal: Appraisal,
    temperature: float,
) -> NextState:
    place = appraisal.place
    scores = plan.scores[place]
    target = plan.choice[place]
    notes = cues.motions[current]
    if current != target and appraisal.situation != "nobody":  # alone, it goes back to its rest
        if notes.holds is None:  # a steady persona keeps a motion that fits nearly as well,
            stays = plan.gap(place, current) < STEADINESS * character.steadiness * (1 - appraisal.intensity)
            # but not a gesture once its addressee no longer attends
            stays = stays and not (notes.needs and appraisal.situation in {"ignoring", "leaving"})
        else:  # a holding motion holds while its condition lasts, and only then
            stays = _holds(notes, appraisal) and target not in plan.tied[place]
            stays = stays and plan.gap(place, current) < HOLD_MARGIN
        if stays:
            target = current
    elif character.steadiness < RESTLESS and appraisal.situation != "nobody":
        others = [s for s in states if s != current]  # an expressive persona does not repeat itself
        if others and plan.gap(place, plan.best(place, others)) < VARIETY_MARGIN:
            target = plan.best(place, others)
    if temperature > 0:
        low = max(scores[s] for s in states)
        return probability_row({s: math.exp((scores[s] - low) / temperature) for s in states})
    share = min(0.4, 0.5 * character.unpredictability)
    others = [s for s in states if s != target]
    if share >= 0.15 and others:
        second = plan.best(place, others)
        if scores[target] - scores[second] < 1.0:
            return probability_row({target: 1 - share, second: share})
    return target


def _make_reachable(
    transitions: dict[str, dict[str, NextState]], initial: str, plan: _Plan, appraisals: dict[str, Appraisal]
) -> None:
    """Where steadiness kept every way into a state closed, the strongest signal for it opens one."""

    def reachable() -> set[str]:
        seen, todo = {initial}, [initial]
        while todo:
            for entry in transitions[todo.pop()].values():
                for target in [entry] if isinstance(entry, str) else entry:
                    if target not in seen:
                        seen.add(target)
                        todo.append(target)
        return seen

    while missing := [s for s in transitions if s not in reachable()]:
        state, seen = missing[0], reachable()
        doors = [
            (appraisals[key].intensity, current, key)
            for current in transitions
            if current in seen
            for key in transitions[current]
            if plan.choice[appraisals[key].place] == state
        ]
        _, current, key = max(doors)  # the plan answers `state` somewhere: it is one of its choices
        transitions[current][key] = state


def _faces(
    plan: _Plan,
    cues: Cues,
    character: Character,
    states: list[str],
    places: dict[str, list[Appraisal]],
    hits: list[CueHit],
) -> dict[str, str]:
    """For each state, among the faces that go with its motion, the one nearest to the affect of the
    places it answers (a face the text names wins where it may)."""
    named = {name for h in hits if h.kind == "face" and not h.negated for name in h.names}
    faces = {}
    for state in states:
        served = [p for p, m in plan.choice.items() if m == state] or list(places)
        wanted = mean_affect([wanted_affect(character, ap) for p in served for ap in places[p]])
        target = wanted.blend(cues.motions[state].affect, 0.5)
        allowed = cues.motions[state].faces
        preferred = [f for f in allowed if f in named] or list(allowed)
        faces[state] = min(preferred, key=lambda f: (target.distance(cues.faces[f], FACE_WEIGHTS), f))
    return faces


def build_offline(
    persona: Persona, vocabulary: Vocabulary, *, temperature: float = 0.0
) -> tuple[BehaviorDatabase, Explanation]:
    """Build the persona's behaviour database; deterministic for a given text and vocabulary."""
    text = persona.description or persona.name
    reading = read_text(text)
    hits = find_cues(text)
    character = Character.of(reading)
    cues = annotate(vocabulary)
    # only what can occur is planned; the impossible observations take their stand-ins' rows
    possible = set(vocabulary.possible_keys)
    appraisals = {o.key: appraise(o) for o in [*vocabulary.observations, NOBODY] if o.key in possible}
    places: dict[str, list[Appraisal]] = defaultdict(list)
    for appraisal in appraisals.values():
        places[appraisal.place].append(appraisal)
    plan = _plan(character, cues, hits, places)
    count = len(vocabulary.motion_names)
    upper = max(1, min(MAX_STATES, math.floor(0.5 * count)))
    lower = min(MIN_STATES, math.ceil(0.25 * count), upper)
    states = _fit_state_count(plan, list(cues.motions), lower, upper)
    faces = _faces(plan, cues, character, states, places, hits)
    initial = plan.choice["nobody"]
    transitions = {
        current: {
            key: _next_state(plan, cues, character, states, current, appraisal, temperature)
            for key, appraisal in appraisals.items()
        }
        for current in states
    }
    _make_reachable(transitions, initial, plan, appraisals)
    transitions = {current: vocabulary.complete_row(row) for current, row in transitions.items()}
    database = BehaviorDatabase(
        persona=persona,
        vocabulary=VocabularyRef(name=vocabulary.name, sha256=vocabulary.sha256),
        states=[State(name=m, motion=m, face=faces[m]) for m in states],
        initial_state=initial,
        transitions=transitions,
        provenance=Provenance(
            backend="offline",
            model="masquerade.persona.offline",
            mode="embedded",
            data=data_digest(),
            temperature=temperature,
            traits={t: round(getattr(character, t), 3) for t in TRAITS},
        ),
    )
    return database, _explain(text, reading, hits, character, plan, states, faces, initial)


KEY_PLACES = {
    "greeting": "waved at",
    "approaching": "approached",
    "crowding_in": "crowded",
    "ignoring": "ignored",
    "leaving": "left",
    "nobody": "alone",
}


def _explain(
    text: str,
    reading: Reading,
    hits: list[CueHit],
    character: Character,
    plan: _Plan,
    states: list[str],
    faces: dict[str, str],
    initial: str,
) -> Explanation:
    strong = sorted(
        ((name, value) for name, value in reading.scores.items() if abs(value) >= 0.3),
        key=lambda item: -abs(item[1]),
    )
    motion_hits = [h for h in hits if h.kind == "motion"]
    little = len(reading.hits) + len(hits) < LITTLE_EVIDENCE
    traits = ", ".join(f"{name} {value:+.2f}" for name, value in strong[:4]) or "no clear trait"
    named = (
        ", ".join(f'{"not " if h.negated else ""}{"/".join(h.names)} ("{h.words}")' for h in motion_hits)
        or "no motion named"
    )
    reactions = "; ".join(f"{label}: {plan.choice[p]}" for p, label in KEY_PLACES.items() if p in plan.choice)
    if little:
        words = ", ".join(f'"{h.words}"' for h in reading.hits) or "no word it knows"
        summary = (
            f"little evidence in the text ({words}); built a polite, mildly curious default ({reactions})"
        )
    else:
        summary = f"understood: {traits}; {named}; so {reactions}"
    lines = [summary, "affect and traits (-1 .. +1, 0 = the text says nothing), from:"]
    for name, value in reading.scores.items():
        lines.append(f"  {name:<17} {value:+.2f}  {', '.join(reading.evidence(name)) or '-'}")
    lines.append("cues the text names:")
    for h in hits:
        where = f" when {'/'.join(h.situations)}" if h.situations else ""
        lines.append(
            f'  "{h.words}" → {h.kind} {"/".join(h.names)}{" (negated)" if h.negated else ""}{where}'
        )
    if not hits:
        lines.append("  none")
    lines.append("reaction in each situation (and why):")
    for place, motion in plan.choice.items():
        why = "; ".join(plan.reasons[place][motion]) or "fits the persona's affect best"
        lines.append(f"  {place:<16} → {motion:<16} {why}")
    lines.append(f"states ({len(states)}), with faces that go with their motion:")
    lines.extend(f"  {state:<16} face {faces[state]}" for state in states)
    lines.append(
        f"initial state: {initial} (what it does alone); steadiness {character.steadiness:.2f}, "
        f"unpredictability {character.unpredictability:.2f}"
    )
    return Explanation(summary=summary, little_evidence=little, lines=tuple(lines))
