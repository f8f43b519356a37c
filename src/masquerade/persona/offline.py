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

import math
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from masquerade.behavior.database import (
    BehaviorDatabase,
    NextState,
    Persona,
    Provenance,
    State,
    VocabularyRef,
)
from masquerade.persona.appraisal import (
    FACE_WEIGHTS,
    MINOR,
    Appraisal,
    Character,
    Cues,
    MotionNotes,
    annotate,
    appraise,
    data_digest,
    mean_affect,
    wanted_affect,
)
from masquerade.persona.traits import TRAITS, CueHit, Reading, find_cues, read_text
from masquerade.vocabulary import NOBODY, Vocabulary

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
