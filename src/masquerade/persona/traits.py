"""Big Five traits estimated from a persona's text, with the words that gave them away.

The lexicon is derived from the public-domain IPIP-NEO-120 items (Johnson 2014, ipip.ori.org): each
content word of an item votes for its domain, with the item's key (+/-) and any negation in it.
`derive_lexicon` does the derivation; its output ships as `persona/lexicon.json`, together with a
short list of trait adjectives written for masquerade (persona texts say "shy", items don't).
"""

from __future__ import annotations

import json
import math
import re
from collections import defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

import snowballstemmer

TRAITS = ("openness", "conscientiousness", "extraversion", "agreeableness", "neuroticism")
DOMAINS = {
    "O": "openness",
    "C": "conscientiousness",
    "E": "extraversion",
    "A": "agreeableness",
    "N": "neuroticism",
}
NEGATIONS = frozenset(
    {"not", "no", "never", "rarely", "seldom", "hardly", "don't", "doesn't", "isn't", "nor"}
)
NEGATION_SCOPE = 3  # content words after a negation that it flips
CLAUSE_BREAKS = frozenset({"and", "but", "or", "yet", "while", "though", "although"})
_STOPWORD_TEXT = (
    "a an the i i'm am is are be been being my me myself mine he him his she her it its they them their "
    "to of in on at for with by from as that this than then what which who whom there things thing "
    "others other people person someone anyone everyone everything one ones do does did get gets "
    "very much more most so too can will would should could may might just only often always easily "
    "some any all each about into over how when where up out off under without what's many every "
    # verbs too general to carry a trait on their own
    "find take use look go going put say make feel keep try like love enjoy want"
)
STOPWORDS = frozenset(_STOPWORD_TEXT.split())
DOMINANCE = 0.6  # a word enters the lexicon for one domain when at least this share of its votes is there
SATURATION = 0.8  # tanh gain: about two clear words make a strong trait

_stemmer = snowballstemmer.stemmer("english")


def stem(word: str) -> str:
    return str(_stemmer.stemWord(word.lower().strip("'")))


_STOP_STEMS = frozenset(stem(word) for word in STOPWORDS)


def _clauses(text: str) -> list[list[str]]:
    """Lower-case word lists split at punctuation, so a negation never crosses a comma."""
    text = re.sub(r"['’]s\b", "", text.lower().replace("’", "'"))
    return [re.findall(r"[a-z]+(?:'[a-z]+)?", part) for part in re.split(r"[.,;:!?()\n]", text)]


def _signed_stems(text: str) -> Iterable[tuple[str, str, int]]:
    """(word, stem, +1|-1) for each content word; -1 inside the scope of a negation."""
    for words in _clauses(text):
        flip_left = 0
        for word in words:
            if word in NEGATIONS or word.endswith("n't"):
                flip_left = NEGATION_SCOPE
                continue
            if word in CLAUSE_BREAKS:
                flip_left = 0
                continue
            word_stem = stem(word)
            if word_stem not in _STOP_STEMS and len(word) > 2:
                yield word, word_stem, -1 if flip_left else 1
                flip_left = max(flip_left - 1, 0)


def derive_lexicon(items: Iterable[Mapping[str, Any]]) -> dict[str, dict[str, float]]:
    """Stem → {trait: weight in [-1, 1]} from IPIP items (`text`, `keyed` plus|minus, `domain` O|C|E|A|N)."""
    votes: dict[str, dict[str, float]] = defaultdict(lambda: defaultdict(float))
    counts: dict[str, dict[str, int]] = defaultdict(lambda: defaultdict(int))
    for item in items:
        key = 1 if item["keyed"] == "plus" else -1
        trait = DOMAINS[item["domain"]]
        for _word, word_stem, sign in _signed_stems(str(item["text"])):
            votes[word_stem][trait] += key * sign
            counts[word_stem][trait] += 1
    lexicon = {}
    for word_stem, by_trait in counts.items():
        total = sum(by_trait.values())
        trait, count = max(by_trait.items(), key=lambda pair: (pair[1], pair[0]))
        weight = votes[word_stem][trait] / total
        if count / total >= DOMINANCE and weight != 0:
            lexicon[word_stem] = {trait: round(weight, 3)}
    return dict(sorted(lexicon.items()))


@dataclass(frozen=True, slots=True)
class Evidence:
    word: str
    trait: str
    weight: float


@dataclass(frozen=True, slots=True)
class Traits:
    """Big Five scores in [-1, 1] (0 = nothing said), and the words behind them."""

    openness: float = 0.0
    conscientiousness: float = 0.0
    extraversion: float = 0.0
    agreeableness: float = 0.0
    neuroticism: float = 0.0
    evidence: tuple[Evidence, ...] = ()

    def as_dict(self) -> dict[str, float]:
        return {trait: round(getattr(self, trait), 3) for trait in TRAITS}


@cache
def shipped_lexicon() -> dict[str, dict[str, float]]:
    """The IPIP-derived stems merged with masquerade's trait adjectives (stemmed here)."""
    text = (resources.files("masquerade.persona") / "lexicon.json").read_text(encoding="utf-8")
    data = json.loads(text)
    merged: dict[str, dict[str, float]] = {s: dict(w) for s, w in data["ipip"].items()}
    for word, weights in data["terms"].items():
        entry = merged.setdefault(stem(word), {})
        for trait, weight in weights.items():
            entry[trait] = weight  # the adjective list is the more direct evidence
    return merged


def estimate_traits(text: str, lexicon: Mapping[str, Mapping[str, float]] | None = None) -> Traits:
    """Sum the signed lexicon weights of the text's words per trait, squashed into [-1, 1]."""
    lexicon = shipped_lexicon() if lexicon is None else lexicon
    sums = dict.fromkeys(TRAITS, 0.0)
    evidence = []
    for word, word_stem, sign in _signed_stems(text):
        for trait, weight in lexicon.get(word_stem, {}).items():
            sums[trait] += sign * weight
            evidence.append(Evidence(word if sign > 0 else f"not {word}", trait, sign * weight))
    scores = {trait: math.tanh(SATURATION * total) for trait, total in sums.items()}
    return Traits(**scores, evidence=tuple(evidence))
