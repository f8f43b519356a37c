"""The offline persona infuser: persona text → behaviour database with no network and no model.

It reads the persona's Big Five traits from its text (`traits.py`), places every motion and face of
the vocabulary in an affect space (valence, arousal, approach, dominance; `annotations.yaml`) and
appraises every observation as one of a few social situations (greeting, approaching, attending,
ignoring, leaving, crowding in, nobody). For each observation the traits give the affect the persona
would want to show; the paper's steps then follow from distances in that space:

- motion selection: the motions that best cover those wanted affects (greedy facility location),
  of different meanings, between ceil(M/4) and floor(M/2) of them;
- expression integration: for each motion the face nearest to the motion blended with the persona's
  resting mood;
- initial state: the best motion when nobody is there;
- transitions: the nearest selected motion for each (state, observation), with a persona-dependent
  bonus for staying put; a temperature turns distances into probability rows.

Everything is deterministic and every choice can be explained (`Explanation.lines`).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Mapping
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
from masquerade.persona.traits import Traits, estimate_traits
from masquerade.vocabulary import NOBODY, Observation, Vocabulary

AXES = ("valence", "arousal", "approach", "dominance")
AXIS_WEIGHTS = (1.0, 1.0, 1.2, 0.8)  # approach/avoid is what a passer-by reads first in a motion
FACE_WEIGHTS = (1.3, 0.8, 0.8, 1.2)  # and pleasant/unpleasant in a face
MIN_GAIN = 0.02  # stop adding motions once one improves the fit by less than this share
MIN_PROBABILITY = 0.05  # a stochastic row drops next states less likely than this
SITUATIONS = ("greeting", "approaching", "attending", "ignoring", "leaving", "crowding_in", "nobody")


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


@dataclass(frozen=True, slots=True)
class Appraisal:
    """What an observation means socially: how much contact the person seeks (bid < 0: going),
    how far they invade the robot's space, and how strong the signal is."""

    situation: str
    bid: float
    intrusion: float
    intensity: float


@dataclass(frozen=True, slots=True)
class Cues:
    motions: dict[str, Affect]
    meanings: dict[str, str]
    faces: dict[str, Affect]


@cache
def _annotation_file() -> dict[str, Any]:
    text = (resources.files("masquerade.persona") / "annotations.yaml").read_text(encoding="utf-8")
    data: dict[str, Any] = yaml.safe_load(text)
    return data


def annotate(vocabulary: Vocabulary) -> Cues:
    """The affect of each cue of the vocabulary; unannotated cues are neutral with their own meaning."""
    data = _annotation_file()

    def affect(section: str, name: str) -> Affect:
        entry = data[section].get(name, {})
        return Affect(*(float(entry.get(axis, 0.0)) for axis in AXES))

    return Cues(
        motions={name: affect("motions", name) for name in vocabulary.motion_names},
        meanings={
            name: str(data["motions"].get(name, {}).get("meaning", name)) for name in vocabulary.motion_names
        },
        faces={name: affect("faces", name) for name in vocabulary.face_names},
    )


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
        return Appraisal("leaving", -0.5 + 0.5 * waving + 0.2 * gaze, 0.0, 0.3 + 0.2 * waving)
    if close and moving == "approach":
        return Appraisal(
            "crowding_in", 0.4 + 0.2 * gaze + 0.2 * (hands > 0), 1.0, 0.8 + 0.1 * waving + 0.1 * (hands == 2)
        )
    if hands and (waving or gaze):
        bid = 0.7 + 0.1 * (hands == 2) + 0.1 * waving + 0.1 * gaze
        return Appraisal(
            # from afar a greeting asks for a bigger answer
            "greeting",
            bid,
            0.4 * close,
            0.4 + 0.2 * (hands == 2) + 0.2 * waving + 0.2 * (not close),
        )
    if moving == "approach":
        return Appraisal("approaching", 0.5 + 0.2 * gaze + 0.1 * (hands > 0), 0.5, 0.5)
    if gaze or hands:
        return Appraisal("attending", 0.4 if gaze else 0.3, 0.3 * close, 0.3)
    return Appraisal("ignoring", 0.0, 0.3 * close, 0.1)


def wanted_affect(traits: Traits, appraisal: Appraisal) -> Affect:
    """The affect this persona would show in this situation.

    Alone, extraverts seek company and introverts turn inward; a social bid pulls the answer toward
    warmth and contact when agreeable, toward refusal when not; an intrusion is a threat for the
    neurotic, met with fear when agreeable and with anger when not; someone leaving is called back
    by the extraverted and cooperative.
    """
    e, a, n, c = traits.extraversion, traits.agreeableness, traits.neuroticism, traits.conscientiousness
    anxious = max(n, 0.0)
    fear = anxious * (1 + a) / 2
    anger = anxious * (1 - a) / 2 + 0.5 * max(-a, 0.0)
    social, going = max(appraisal.bid, 0.0), max(-appraisal.bid, 0.0)
    u, k = appraisal.intrusion, appraisal.intensity
    alone = 0.5 * e - 0.2
    valence = 0.5 * a + 0.2 * e - 0.3 * n + 0.3 * social * a - u * 0.3 * (fear + anger)
    arousal = -0.3 + 0.4 * e + 0.25 * n - 0.2 * c + k * (0.4 + 0.4 * e) + u * 0.4 * anxious
    approach = (
        (1 - social) * alone
        + social * (0.6 * a + 0.3 * e + 0.1)
        + going * (0.5 * e + 0.3 * a)
        - u * (0.4 + fear + 0.8 * anger)  # someone near needs no inviting closer
    )
    dominance = 0.4 * e + 0.2 * c + (0.3 + 0.35 * (u + social)) * (0.8 * anger - fear)
    return Affect(*(max(-1.0, min(1.0, value)) for value in (valence, arousal, approach, dominance)))


def inertia(traits: Traits, appraisal: Appraisal) -> float:
    """How much closer another motion must fit before the persona leaves its current one:
    introverted and conscientious personas stay put, and strong signals overcome it. With nobody
    there, nothing holds the robot in its reaction: it goes back to its resting behaviour."""
    if appraisal.situation == "nobody":
        return 0.0
    calm_signal = 1 - appraisal.intensity
    return 0.25 * calm_signal * (1 - traits.extraversion) / 2 + 0.1 * calm_signal * max(
        traits.conscientiousness, 0
    )


@dataclass(frozen=True, slots=True)
class Explanation:
    traits: Traits
    mood: Affect
    lines: tuple[str, ...]


def select_motions(wanted: list[Affect], cues: Cues, lower: int, upper: int) -> list[str]:
    """Greedy facility location: add the motion that most lowers Σ_o min_m distance, distinct meanings."""
    chosen: list[str] = []
    best = [math.inf] * len(wanted)
    while len(chosen) < upper:
        used = {cues.meanings[m] for m in chosen}
        candidates = [m for m in cues.motions if m not in chosen and cues.meanings[m] not in used]
        candidates = candidates or [m for m in cues.motions if m not in chosen]
        if not candidates:
            break

        def cost(motion: str, best: list[float] = best) -> float:
            affect = cues.motions[motion]
            return sum(min(b, w.distance(affect)) for b, w in zip(best, wanted, strict=True))

        def regret(motion: str, best: list[float] = best) -> float:
            affect = cues.motions[motion]
            return sum(max(0.0, w.distance(affect) - b) for b, w in zip(best, wanted, strict=True))

        current = sum(best)
        pick = min(candidates, key=lambda m: (cost(m), regret(m), m))
        if current - cost(pick) < MIN_GAIN * current:
            if len(chosen) >= lower:
                break
            pick = min(candidates, key=lambda m: (regret(m), m))  # fill up with the closest runner-up
        chosen.append(pick)
        best = [min(b, w.distance(cues.motions[pick])) for b, w in zip(best, wanted, strict=True)]
    return chosen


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


def _row(scores: dict[str, float], temperature: float) -> NextState:
    """The lowest score wins; with a temperature, a softmax over the scores."""
    if temperature <= 0:
        return min(scores, key=lambda m: (scores[m], m))
    low = min(scores.values())
    return probability_row({m: math.exp(-(s - low) / temperature) for m, s in scores.items()})


def build_offline(
    persona: Persona, vocabulary: Vocabulary, *, temperature: float = 0.0
) -> tuple[BehaviorDatabase, Explanation]:
    """Build the persona's behaviour database; deterministic for a given text and vocabulary."""
    traits = estimate_traits(persona.description or persona.name)
    cues = annotate(vocabulary)
    observations = [*vocabulary.observations, NOBODY]
    appraisals = [appraise(o) for o in observations]
    wanted = [wanted_affect(traits, ap) for ap in appraisals]
    count = len(vocabulary.motion_names)
    lower, upper = math.ceil(0.25 * count), max(math.floor(0.5 * count), 1)
    motions = select_motions(wanted, cues, min(lower, upper), upper)

    mood = wanted_affect(traits, appraise(NOBODY))
    faces = {
        m: min(
            cues.faces,
            key=lambda f: (cues.motions[m].blend(mood, 0.4).distance(cues.faces[f], FACE_WEIGHTS), f),
        )
        for m in motions
    }
    states = [State(name=m, motion=m, face=faces[m]) for m in motions]
    initial = min(motions, key=lambda m: (mood.distance(cues.motions[m]), m))

    transitions: dict[str, dict[str, NextState]] = {}
    for current in motions:
        row: dict[str, NextState] = {}
        for observation, appraisal, affect in zip(observations, appraisals, wanted, strict=True):
            stay = inertia(traits, appraisal)
            scores = {m: affect.distance(cues.motions[m]) - (stay if m == current else 0.0) for m in motions}
            row[observation.key] = _row(scores, temperature)
        transitions[current] = row

    database = BehaviorDatabase(
        persona=persona,
        vocabulary=VocabularyRef(name=vocabulary.name, sha256=vocabulary.sha256),
        states=states,
        initial_state=initial,
        transitions=transitions,
        provenance=Provenance(
            backend="offline",
            model="masquerade.persona.offline",
            mode="appraisal",
            temperature=temperature,
            traits=traits.as_dict(),
        ),
    )
    return database, _explain(traits, mood, cues, motions, faces, initial, appraisals, wanted)


def _explain(
    traits: Traits,
    mood: Affect,
    cues: Cues,
    motions: list[str],
    faces: dict[str, str],
    initial: str,
    appraisals: list[Appraisal],
    wanted: list[Affect],
) -> Explanation:
    lines = ["traits (-1 .. +1, 0 = the text says nothing):"]
    for trait, score in traits.as_dict().items():
        words = [f"{e.word} {e.weight:+.2f}" for e in traits.evidence if e.trait == trait]
        lines.append(f"  {trait:<17} {score:+.2f}  {', '.join(words) if words else '-'}")
    lines.append(f"resting mood: {mood}")
    lines.append(
        f"motions ({len(motions)} of {len(cues.motions)}), each the best fit of the wanted affect for:"
    )
    for motion in motions:
        won = Counter(
            ap.situation
            for ap, affect in zip(appraisals, wanted, strict=True)
            if min(motions, key=lambda m: (affect.distance(cues.motions[m]), m)) == motion
        )
        where = (
            ", ".join(f"{s} ×{won[s]}" for s in SITUATIONS if won[s])
            or "no observation alone (kept for coverage)"
        )
        lines.append(f"  {motion:<16} ({cues.meanings[motion]}; {cues.motions[motion]}): {where}")
    lines.append("faces, nearest to the motion blended with the resting mood:")
    lines.extend(f"  {motion:<16} → {faces[motion]}" for motion in motions)
    lines.append(f"initial state: {initial} (nearest to the resting mood, as when nobody is there)")
    return Explanation(traits=traits, mood=mood, lines=tuple(lines))
