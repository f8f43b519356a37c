"""Reading a persona text: its affect and Big Five traits, and the behaviour cues it names.

Two data files written for masquerade drive it (their headers state source and licence):

- `lexicon.txt`: words and multi-word expressions with valence, arousal, dominance and the Big Five,
  in groups that share one profile ("cheerful jolly merry …");
- `cues.yaml`: phrases that name or paraphrase a motion of the vocabulary ("bow", "waves … over",
  "pushes … away"), and phrases that name the situation a cue belongs to ("whenever anyone gets near").

Words are matched by their Snowball stems, so inflections need no entries; an expression may have
up to two other words between its own ("waves the children over"). Negation ("not", "never",
"n't") turns the next hits of its clause around and weakens them, intensifiers ("very") and
softeners ("a bit") scale them, a contrast ("kind but shy") gives the part after it more weight, and
what an attitude is about ("tired of noisy children") counts less than the persona's own words.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import TypeVar

import snowballstemmer
import yaml

DIMENSIONS = (
    "valence",
    "arousal",
    "dominance",
    "openness",
    "conscientiousness",
    "extraversion",
    "agreeableness",
    "neuroticism",
)
TRAITS = DIMENSIONS[3:]
_CODES = dict(zip("vadOCEAN", DIMENSIONS, strict=True))
NEGATIONS = frozenset({"not", "no", "never", "nor", "without", "hardly", "neither"})
NEGATED_SHARE = -0.5  # "not shy" is a little outgoing, not the opposite of shy
NEGATION_SCOPE = 3  # hits after a negation that it turns around
INTENSIFIERS = {
    "very": 1.5, "really": 1.4, "so": 1.3, "extremely": 1.8, "incredibly": 1.7, "terribly": 1.6,
    "deeply": 1.6, "utterly": 1.7, "totally": 1.5, "truly": 1.3, "super": 1.5, "awfully": 1.5,
    "always": 1.3, "constantly": 1.4, "forever": 1.3, "most": 1.3, "too": 1.3, "painfully": 1.7,
    "completely": 1.6, "hugely": 1.6, "wildly": 1.5, "endlessly": 1.4, "perpetually": 1.4,
    "slightly": 0.5, "somewhat": 0.6, "bit": 0.5, "little": 0.7, "mildly": 0.5, "fairly": 0.8,
    "rather": 0.8, "quite": 1.1, "barely": 0.3, "occasionally": 0.6, "sometimes": 0.7,
}  # fmt: skip
CONTRASTS = frozenset({"but", "yet", "however", "though", "although", "secretly"})
BEFORE_CONTRAST, AFTER_CONTRAST = 0.8, 1.2
# an attitude's object ("terrified of crocodiles", "gentle with children") says what the persona
# feels about, not what it is like: its words count for OBJECT_SHARE, up to the end of the segment
_ATTITUDE_TEXT = (
    "afraid scared terrified frightened fearful petrified wary suspicious nervous shy jealous envious "
    "fond proud ashamed tired sick bored obsessed crazy mad angry furious annoyed worried protective "
    "kind gentle rude cruel mean patient impatient good great"
)
ATTITUDES = frozenset(_ATTITUDE_TEXT.split())
OBJECT_PREPOSITIONS = frozenset({"of", "by", "about", "around", "with", "at", "to", "towards", "toward"})
OBJECT_SHARE = 0.3
SATURATION = 0.9  # tanh gain: one clear word makes a trait of about ±0.6, two of about ±0.9
MAX_GAP = 2  # other words allowed between the words of an expression
_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")
T = TypeVar("T")

_stemmer = snowballstemmer.stemmer("english")


@cache
def stem(word: str) -> str:
    return str(_stemmer.stemWord(word.lower().strip("'")))


def _phrase(text: str) -> tuple[str, ...]:
    return tuple(stem(word) for word in _WORD.findall(text.lower().replace("_", " ").replace("-", " ")))


@dataclass(frozen=True, slots=True)
class Token:
    word: str
    stem: str
    scale: float  # intensity, negation and contrast folded into one factor
    boundary: bool = False  # "and", "then", "but": where the description of one behaviour ends


_STOPWORD_TEXT = (
    "a an the i am is are be been being was were it its he his him she her they them their this that "
    "who whom which what to of in on at for with by from as or than there here do does did has have had "
    "will would can could should may might must shall one any some every each all"
)
STOPWORDS = frozenset(_STOPWORD_TEXT.split())  # words a negation passes over
SEGMENT_BREAKS = frozenset({"and", "then", "while", "whereas", "but", "yet", "however", "though"})


IDIOMS = {  # negations that mean the opposite of a negation
    r"\b(?:can't|cannot|can not|couldn't) wait\b": "eagerly wants",
    r"\b(?:can't|cannot|couldn't) stop\b": "keeps",
    r"\b(?:can't|cannot) stand\b": "hates",
    r"\bcouldn't care less\b": "indifferent",
    r"\bnever stops\b": "keeps",
}


def _clauses(text: str) -> list[list[Token]]:
    """Clauses (split at punctuation) of tokens, each carrying the scale its modifiers give it."""
    text = re.sub(r"'s\b", "", text.lower().replace("’", "'").replace("-", " "))
    for idiom, meaning in IDIOMS.items():
        text = re.sub(idiom, meaning, text)
    clauses = []
    for sentence in re.split(r"[.!?;\n]+", text):
        weight = BEFORE_CONTRAST if CONTRASTS & set(_WORD.findall(sentence)) else 1.0
        for part in re.split(r"[,:()\"]", sentence):
            tokens: list[Token] = []
            negated, boost, share, previous = 0, 1.0, 1.0, ""
            for word in _WORD.findall(part):
                boundary = word in SEGMENT_BREAKS or word in CONTRASTS
                if word in CONTRASTS:
                    weight = AFTER_CONTRAST
                if boundary:
                    negated, share = 0, 1.0
                elif previous in ATTITUDES and word in OBJECT_PREPOSITIONS:
                    share = OBJECT_SHARE
                previous = word
                scale = weight * boost * share
                if negated and word not in STOPWORDS and not boundary:
                    scale *= NEGATED_SHARE
                    negated -= 1
                tokens.append(Token(word, stem(word), scale, boundary))
                if word in NEGATIONS or word.endswith("n't"):
                    negated = NEGATION_SCOPE
                if word in INTENSIFIERS:
                    boost *= INTENSIFIERS[word]
                elif word not in STOPWORDS:
                    boost = 1.0
            if tokens:
                clauses.append(tokens)
    return clauses


def match(clause: Sequence[Token], pattern: tuple[str, ...], start: int) -> int | None:
    """The index after `pattern` when it starts at `start` (gaps of up to MAX_GAP words), else None."""
    if clause[start].stem != pattern[0]:
        return None
    position = start + 1
    for part in pattern[1:]:
        for offset in range(MAX_GAP + 1):
            if position + offset < len(clause) and clause[position + offset].stem == part:
                position += offset + 1
                break
        else:
            return None
    return position


@dataclass(frozen=True, slots=True)
class Hit:
    """A lexicon entry found in the text, with the scale its clause gave it."""

    words: str
    scale: float
    profile: tuple[float, ...]


@dataclass(frozen=True, slots=True)
class Lexicon:
    entries: dict[tuple[str, ...], tuple[float, ...]]
    by_first: dict[str, list[tuple[str, ...]]]


@cache
def shipped_lexicon() -> Lexicon:
    """`lexicon.txt`: `v+.8 a+.5 E+.6 | cheerful jolly full_of_life …` lines, parsed once."""
    text = (resources.files("masquerade.persona") / "lexicon.txt").read_text(encoding="utf-8")
    return parse_lexicon(text)


def parse_lexicon(text: str) -> Lexicon:
    entries: dict[tuple[str, ...], tuple[float, ...]] = {}
    for number, line in enumerate(text.splitlines(), 1):
        line = line.split("#")[0].strip()
        if not line:
            continue
        codes, bar, words = line.partition("|")
        profile = dict.fromkeys(DIMENSIONS, 0.0)
        for code, value in re.findall(r"([vadOCEAN])([+-]?\d*\.?\d+)", codes):
            profile[_CODES[code]] = float(value)
        if not bar or not words.split():
            raise ValueError(f"lexicon line {number}: expected 'codes | words', got {line!r}")
        for entry in words.split():
            key = _phrase(entry)
            if key:
                entries[key] = tuple(profile.values())
    by_first: dict[str, list[tuple[str, ...]]] = {}
    for key in sorted(entries, key=len, reverse=True):
        by_first.setdefault(key[0], []).append(key)
    return Lexicon(entries, by_first)


def find_hits(clauses: list[list[Token]], lexicon: Lexicon) -> Iterator[Hit]:
    """Longest expressions first; a word used by an expression is not read again on its own."""
    for clause in clauses:
        used: set[int] = set()
        for start in range(len(clause)):
            if start in used or clause[start].boundary:  # "secretly" marks a contrast, not a secret
                continue
            for key in lexicon.by_first.get(clause[start].stem, ()):
                end = match(clause, key, start)
                if end is None:
                    continue
                span = range(start, end)
                if len(key) > 1:
                    used.update(i for i in span if clause[i].stem in key)
                yield Hit(
                    " ".join(t.word for t in clause[start:end]), clause[start].scale, lexicon.entries[key]
                )
                break


@dataclass(frozen=True, slots=True)
class Reading:
    """Affect and traits in [-1, 1] (0 = the text says nothing) and the words behind them."""

    scores: dict[str, float]
    hits: tuple[Hit, ...] = field(default=())

    def __getattr__(self, name: str) -> float:
        if name in DIMENSIONS:
            return self.scores[name]
        raise AttributeError(name)

    def as_dict(self) -> dict[str, float]:
        return {name: round(self.scores[name], 3) for name in DIMENSIONS}

    def evidence(self, dimension: str) -> list[str]:
        index = DIMENSIONS.index(dimension)
        return [f"{h.words} {h.scale * h.profile[index]:+.2f}" for h in self.hits if h.profile[index]]


def read_text(text: str, lexicon: Lexicon | None = None) -> Reading:
    """Sum each dimension over the text's hits, squashed into [-1, 1] by tanh."""
    hits = tuple(find_hits(_clauses(text), lexicon or shipped_lexicon()))
    sums = [sum(h.scale * h.profile[i] for h in hits) for i in range(len(DIMENSIONS))]
    return Reading({name: math.tanh(SATURATION * s) for name, s in zip(DIMENSIONS, sums, strict=True)}, hits)


# -- behaviour cues -----------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class CueHit:
    """A motion (or face) the text names, where it said so, and the situations it tied it to."""

    kind: str  # "motion" | "face"
    names: tuple[str, ...]  # alternatives, e.g. a "wave" is a big or a small one
    words: str
    negated: bool
    situations: tuple[str, ...]  # empty: the text names no situation for it


@dataclass(frozen=True, slots=True)
class CueBook:
    phrases: list[tuple[tuple[str, ...], tuple[str, tuple[str, ...], tuple[str, ...]]]]
    # (stems, (kind, names, situations the phrase names)), longest first
    triggers: list[tuple[tuple[str, ...], tuple[str, ...]]]  # (stems, situations), longest first


@cache
def shipped_cues() -> CueBook:
    text = (resources.files("masquerade.persona") / "cues.yaml").read_text(encoding="utf-8")
    return parse_cues(yaml.safe_load(text))


def parse_cues(data: dict[str, dict[str, list[str]]]) -> CueBook:
    phrases: list[tuple[tuple[str, ...], tuple[str, tuple[str, ...], tuple[str, ...]]]] = []
    for kind in ("motion", "face"):
        for key, texts in data[f"{kind}s"].items():
            names, _, situations = key.partition("@")
            value = (kind, tuple(names.split("|")), tuple(situations.split("|")) if situations else ())
            phrases.extend((_phrase(text), value) for text in texts)
    triggers = [(_phrase(t), tuple(s.split("|"))) for s, texts in data["situations"].items() for t in texts]
    phrases.sort(key=lambda p: -len(p[0]))
    triggers.sort(key=lambda t: -len(t[0]))
    return CueBook(phrases, triggers)


def _spans(
    tokens: Sequence[Token], patterns: Sequence[tuple[tuple[str, ...], T]], taken: set[int]
) -> Iterator[tuple[int, int, T]]:
    """Non-overlapping matches of `patterns` (longest first) among the tokens not yet `taken`."""
    for start in range(len(tokens)):
        if start in taken:
            continue
        for pattern, value in patterns:
            end = match(tokens, pattern, start)
            if end is not None and not taken & set(range(start, end)):
                taken.update(range(start, end))
                yield start, end, value
                break


def _segments(clause: list[Token]) -> Iterator[list[Token]]:
    segment: list[Token] = []
    for token in clause:
        if token.boundary:
            yield segment
            segment = []
        else:
            segment.append(token)
    yield segment


def find_cues(text: str, book: CueBook | None = None) -> list[CueHit]:
    """The cues of each part of a clause ("… and …"), tied to the situations named in that part."""
    book = book or shipped_cues()
    found = []
    for clause in _clauses(text):
        for segment in _segments(clause):
            taken: set[int] = set()
            cues = list(_spans(segment, [p for p in book.phrases if p[1][0] == "motion"], taken))
            cues += _spans(segment, [p for p in book.phrases if p[1][0] == "face"], set())  # a face beside
            situations: list[str] = []
            for _start, _end, named in _spans(segment, book.triggers, taken):
                situations.extend(s for s in named if s not in situations)
            for start, end, (kind, names, named) in cues:
                words = " ".join(t.word for t in segment[start:end])
                tied = tuple(dict.fromkeys((*named, *situations)))
                found.append(CueHit(kind, names, words, segment[start].scale < 0, tied))
    return found
