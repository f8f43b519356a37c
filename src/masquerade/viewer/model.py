"""What the view shows, computed from events alone: no browser, no server, no wall clock.

The viser front end (`viser_view.py`) only draws what these functions and classes give, so the
logic is tested without a socket: throttling on the runtime's clock, the skeleton's bones, the
people's colours and labels, the curiosity history and the panel's markdown.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from masquerade.events import DecisionEvent, PersonFrame
from masquerade.vocabulary import Observation

# The skeleton format's keypoints (DESIGN.md) joined into a stick figure; a bone is drawn only when
# the source gave both of its ends.
BONES: tuple[tuple[str, str], ...] = (
    ("nose", "left_eye"),
    ("nose", "right_eye"),
    ("left_eye", "left_ear"),
    ("right_eye", "right_ear"),
    ("nose", "neck"),
    ("neck", "left_shoulder"),
    ("neck", "right_shoulder"),
    ("left_shoulder", "right_shoulder"),
    ("left_shoulder", "left_elbow"),
    ("left_elbow", "left_wrist"),
    ("right_shoulder", "right_elbow"),
    ("right_elbow", "right_wrist"),
    ("left_shoulder", "left_hip"),
    ("right_shoulder", "right_hip"),
    ("left_hip", "right_hip"),
    ("neck", "pelvis"),
    ("pelvis", "left_hip"),
    ("pelvis", "right_hip"),
)

# Saturated colours at well-separated hues (at least 30° apart, so two visitors never look alike),
# away from the robot's greys, the face screen's cyan and the person-of-interest marker's gold.
PALETTE: tuple[tuple[int, int, int], ...] = (
    (46, 204, 64),  # green, 127°
    (255, 65, 54),  # red, 3°
    (0, 116, 217),  # blue, 208°
    (240, 18, 190),  # magenta, 312°
    (140, 70, 255),  # violet, 262°
    (170, 220, 0),  # lime, 74°
    (0, 190, 140),  # sea green, 164°
)


class RateLimiter:
    """Lets an update through at most `rate` times a second of event time (the runtime's clock).

    Counting on the events' own time stamps keeps the view deterministic and independent of how
    fast the runtime runs; a clock that goes back (a new session, a replay restarted) starts over.
    """

    def __init__(self, rate: float) -> None:
        if rate <= 0:
            raise ValueError(f"rate must be positive, got {rate}")
        self.period = 1.0 / rate
        self._last = -math.inf

    def due(self, t: float) -> bool:
        if t < self._last or t - self._last >= self.period - 1e-9:
            self._last = t
            return True
        return False


class PersonColours:
    """A fixed colour for each person id, in the order people first appear."""

    def __init__(self) -> None:
        self._assigned: dict[str, tuple[int, int, int]] = {}

    def __call__(self, person: str) -> tuple[int, int, int]:
        if person not in self._assigned:
            self._assigned[person] = PALETTE[len(self._assigned) % len(PALETTE)]
        return self._assigned[person]


def skeleton_segments(keypoints: Mapping[str, Sequence[float]]) -> np.ndarray:
    """The person's bones as an (N, 2, 3) array of segment ends, metres in the robot base frame."""
    segments = [(keypoints[a], keypoints[b]) for a, b in BONES if a in keypoints and b in keypoints]
    return np.asarray(segments, dtype=np.float32).reshape(-1, 2, 3)


HEAD_RADIUS = 0.11  # metres: the sphere drawn for a head


def head_position(keypoints: Mapping[str, Sequence[float]]) -> np.ndarray | None:
    """Where the head's centre is: the middle of the ears and eyes the source gave, else the nose,
    else the neck."""
    around = [keypoints[k] for k in ("left_ear", "right_ear", "left_eye", "right_eye") if k in keypoints]
    if around:
        return np.mean(np.asarray(around, dtype=float), axis=0)
    for name in ("nose", "neck"):
        if name in keypoints:
            return np.asarray(keypoints[name], dtype=float)
    return None


def nose_tip(keypoints: Mapping[str, Sequence[float]], head: np.ndarray) -> np.ndarray | None:
    """A point on the head's sphere where the nose points: it shows where the person looks. None when
    the source gave no nose, or only the nose (no direction to tell)."""
    if "nose" not in keypoints:
        return None
    direction = np.asarray(keypoints["nose"], dtype=float) - head
    length = float(np.linalg.norm(direction))
    return head + direction / length * HEAD_RADIUS if length > 1e-6 else None


def above_head(keypoints: Mapping[str, Sequence[float]], height: float) -> np.ndarray:
    """`height` metres above the highest keypoint: where the person's label and marker go."""
    points = np.asarray(list(keypoints.values()), dtype=float).reshape(-1, 3)
    top = points[np.argmax(points[:, 2])] if len(points) else np.zeros(3)
    return top + np.array([0.0, 0.0, height])


def label_position(keypoints: Mapping[str, Sequence[float]]) -> np.ndarray:
    """Where a person's label is pinned: below their head, at the height of their lowest keypoint
    (the bottom of the body drawn; sources often give no legs). The view looks at the robot from the
    visitors' side and above, so anything above a visitor's head is drawn over the robot behind them
    (its head and face screen); a label rising from the bottom of the body (the view anchors it by
    its bottom-right corner, running left, away from the panel on the right) stays on its person."""
    points = np.asarray(list(keypoints.values()), dtype=float).reshape(-1, 3)
    head = head_position(keypoints)
    if head is None:
        return np.zeros(3)
    return np.array([head[0], head[1], points[:, 2].min()])


def observation_text(key: str) -> str:
    """An observation key as a person reads it: `hands 1 · close · gaze · waving · approach`."""
    observation = Observation.parse(key)
    if observation.is_nobody:
        return key
    return " · ".join(f"{name} {value}" if value.isdigit() else value for name, value in observation.values)


def person_label(person: PersonFrame, of_interest: bool) -> str:
    marker = "★ " if of_interest else ""
    return (
        f"{marker}{person.id}  curiosity {person.curiosity:.2f} (refined {person.refined_curiosity:.2f})\n"
        f"{observation_text(person.observation)}"
    )


class CuriosityHistory:
    """Refined curiosity of each person over the last `window` seconds, for the plot."""

    def __init__(self, window: float = 60.0) -> None:
        self.window = window
        self._samples: deque[tuple[float, dict[str, float]]] = deque()

    def add(self, t: float, people: Iterable[PersonFrame]) -> None:
        if self._samples and t < self._samples[-1][0]:
            self._samples.clear()
        self._samples.append((t, {p.id: p.refined_curiosity for p in people}))
        while self._samples and self._samples[0][0] < t - self.window:
            self._samples.popleft()

    def series(self) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """Sample times and, per person (first appearance first), values with NaN where absent."""
        times = np.asarray([t for t, _ in self._samples], dtype=float)
        ids = list(dict.fromkeys(person for _, values in self._samples for person in values))
        values = {
            person: np.asarray([v.get(person, math.nan) for _, v in self._samples], dtype=float)
            for person in ids
        }
        return times, values


def plot_top(series: Iterable[np.ndarray]) -> float:
    """The top of the curiosity axis: 1, or the largest value rounded up to a half."""
    finite = [v[np.isfinite(v)] for v in series]
    largest = max((float(v.max()) for v in finite if v.size), default=0.0)
    return max(1.0, math.ceil(largest * 2.0) / 2.0)


@dataclass(frozen=True, slots=True)
class Status:
    """The panel's first lines: what runs, where the robot's behaviour is, what went wrong lately."""

    persona: str = ""
    source: str = ""
    state: str | None = None
    motion: str | None = None
    t: float = 0.0
    alerts: tuple[str, ...] = ()


def status_markdown(status: Status) -> str:
    lines = [
        f"**Persona** {status.persona or '—'}  ·  **source** `{status.source or '—'}`",
        f"**State** `{status.state or '—'}`  ·  **motion** {status.motion or '—'}  ·  t = {status.t:.1f} s",
        *(
            ["The scenario plays in a loop: `1.gus` is gus on its second pass, `2.gus` its third."]
            if status.source.startswith("loop:")
            else []
        ),
        *(f"⚠ {alert}" for alert in status.alerts),
    ]
    return "\n\n".join(lines)


def decision_markdown(decision: DecisionEvent | None, rest_face: tuple[float, str] | None = None) -> str:
    """The last decision and why; `rest_face` (time, face) is a face shown since without a decision
    (the runtime shows its idle face when the robot goes to rest), so the line names the face shown."""
    if decision is None:
        return "*No decision yet.*"
    person = decision.person if decision.person is not None else "nobody"
    since = (
        f"\n\n**At {rest_face[0]:.1f} s** the robot went to rest, face `{rest_face[1]}` (no decision)."
        if rest_face is not None
        else ""
    )
    return (
        f"**{decision.previous_state} → {decision.state}** at {decision.t:.1f} s "
        f"(motion `{decision.motion}`, face `{decision.face}`)\n\n"
        f"Trigger: {decision.trigger}; person {person}, {observation_text(decision.observation)}\n\n"
        # the key has no spaces, so it would run past the panel's edge: shown as words that wrap
        f"> {decision.reason.replace(decision.observation, observation_text(decision.observation))}"
        f"{since}"
    )


def next_state_counts(row: Mapping[str, Any]) -> dict[str, int]:
    """How many observations lead from one state to each next state (stochastic rows count each)."""
    counts: dict[str, int] = {}
    for target in row.values():
        for state in [target] if isinstance(target, str) else [s for s, p in target.items() if p > 0]:
            counts[state] = counts.get(state, 0) + 1
    return dict(sorted(counts.items(), key=lambda item: (-item[1], item[0])))


def graph_markdown(database: Mapping[str, Any], current: str | None, previous: str | None) -> str:
    """The behaviour database as a table, the current state highlighted and the edge just taken named."""
    transitions = database.get("transitions", {})
    rows = ["| | state | motion · face | leads to (observations) |", "|---|---|---|---|"]
    for state in database.get("states", []):
        name = state["name"]
        leads = ", ".join(f"{s} ({n})" for s, n in next_state_counts(transitions.get(name, {})).items())
        if name == current:
            came_from = f" ← from {previous}" if previous and previous != current else ""
            rows.append(f"| ▶ | **{name}**{came_from} | **{state['motion']} · {state['face']}** | {leads} |")
        else:
            initial = " (initial)" if name == database.get("initial_state") else ""
            rows.append(f"| | {name}{initial} | {state['motion']} · {state['face']} | {leads} |")
    return "\n".join(rows)
