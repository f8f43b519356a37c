"""How the embedded persona model reads a situation: each observation as a social situation
(appraisal), the persona's traits (`Character`), and the affect it would show there.

The motions' and faces' own affect comes from `annotations.yaml`; `offline.py` plans with these.
"""

from __future__ import annotations

import hashlib
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

import yaml

from masquerade.persona.traits import Reading
from masquerade.vocabulary import Observation, Vocabulary

AXES = ("valence", "arousal", "approach", "dominance")
AXIS_WEIGHTS = (1.0, 1.0, 1.2, 0.8)  # approach/avoid is what a passer-by reads first in a motion
FACE_WEIGHTS = (1.3, 0.8, 0.8, 1.2)  # and pleasant/unpleasant in a face
MINOR = ("greeting_close", "attending", "attending_close", "ignoring_close", "leaving_close")
DEFAULT_AGREEABLENESS = 0.3  # a robot the text says nothing about is polite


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
