"""Body features → the five observation factors of the paper (section III-D), per person and frame.

The paper's features, with two things it leaves out and a person would expect:

- hysteresis: each factor changes only when its measure crosses the threshold by half a band, so a
  person standing at t_d does not flicker between close and far;
- missing keypoints: a factor that cannot be computed this frame keeps its last value for
  `hold_seconds`, then falls back to its default (0 hands, far, no_gaze, not_waving, static);
- filtered depth: distance and approach come from the torso's distance through a one-euro filter,
  since a camera's depth of a body (from its size, or a depth image) jitters by decimetres while
  the person stands still, and approach differentiates it.

A wave, as people read one: a raised hand (wrist near nose level and above the elbow) whose hand
(fingertips, else the wrist) moves fast about the elbow and to and fro, so neither the arm swing of
a walker, nor a bow, nor the single stroke of raising a hand counts.

Everything is measured in the robot base frame (REP-103) and all time comes from the caller. Plain
`math` on tuples instead of numpy: a person is a handful of 3-vectors, where numpy's call overhead
would dominate the per-person budget.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass

from masquerade.perception.config import PerceptionConfig
from masquerade.perception.skeleton import Point

HANDS = ("left", "right")
_HAND_KEYPOINTS = tuple((f"{side}_wrist", f"{side}_elbow", f"{side}_hand") for side in HANDS)

__all__ = ["Features", "PerceptionConfig", "PersonFeatures", "gaze_function", "hysteresis"]


@dataclass(frozen=True, slots=True)
class Features:
    """One person's discrete factors and the continuous measures behind them (curiosity uses those)."""

    raised_hands: int
    close: bool
    gaze: bool
    waving: bool
    approaching: str  # approach | static | leave
    distance: float  # m, horizontal, from the robot's z axis (inf when never seen)
    hands_raised: tuple[bool, bool]  # left, right
    hand_speeds: tuple[float, float]  # m/s relative to the torso, left, right
    gaze_value: float  # g(p) in [-1, 1], 0 when unknown
    approach_velocity: float  # m/s toward the robot (negative: away), 0 when unknown

    def factor_values(self) -> dict[str, str]:
        """The paper's factors as vocabulary values."""
        return {
            "raised_hands": str(self.raised_hands),
            "distance": "close" if self.close else "far",
            "gaze": "gaze" if self.gaze else "no_gaze",
            "hand_velocity": "waving" if self.waving else "not_waving",
            "approaching": self.approaching,
        }


def hysteresis(value: float, threshold: float, band: float, previous: bool) -> bool:
    """value > threshold, changing only once the value is half a band past the threshold."""
    if value > threshold + band / 2:
        return True
    if value < threshold - band / 2:
        return False
    return previous


def gaze_function(nose: Point, left_eye: Point, right_eye: Point, camera: Point) -> float | None:
    """g(p): cosine between the normal of the nose-eyes plane (out of the face) and nose → camera.

    The paper's position vector of the nose runs from the camera; we use its opposite, so that 1 means
    the face points at the camera. None when the three points or the camera are degenerate.
    """
    ax, ay, az = left_eye[0] - nose[0], left_eye[1] - nose[1], left_eye[2] - nose[2]
    bx, by, bz = right_eye[0] - nose[0], right_eye[1] - nose[1], right_eye[2] - nose[2]
    # (left − nose) × (right − nose) points out of the face for a right-handed frame.
    nx, ny, nz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    cx, cy, cz = camera[0] - nose[0], camera[1] - nose[1], camera[2] - nose[2]
    norm = math.sqrt((nx * nx + ny * ny + nz * nz) * (cx * cx + cy * cy + cz * cz))
    if norm < 1e-12:
        return None
    return (nx * cx + ny * cy + nz * cz) / norm


class OneEuro:
    """The one-euro filter (Casiez et al., CHI 2012): smooth at rest, quick when the value moves.

    Written here rather than taken from a package: a scalar per person and frame, where a library's
    object overhead would dominate the per-person budget (see the module docstring).
    """

    __slots__ = ("_beta", "_cutoff", "_d", "_t", "value")

    def __init__(self, cutoff: float, beta: float) -> None:
        self._cutoff, self._beta = cutoff, beta
        self._t = -math.inf
        self._d = 0.0
        self.value: float | None = None

    def update(self, t: float, x: float) -> float:
        if self.value is None or t - self._t > 1.0:  # first reading, or after a gap: start afresh
            self.value, self._d, self._t = x, 0.0, t
            return x
        dt = t - self._t
        if dt <= 0:
            return self.value
        self._t = t
        self._d += _alpha(dt, 1.0) * ((x - self.value) / dt - self._d)
        self.value += _alpha(dt, self._cutoff + self._beta * abs(self._d)) * (x - self.value)
        return self.value

    def reset(self) -> None:
        self.value = None


def _alpha(dt: float, cutoff: float) -> float:
    """The smoothing factor of a first-order low-pass at `cutoff` Hz for a step of dt seconds."""
    tau = 1.0 / (2.0 * math.pi * cutoff)
    return 1.0 / (1.0 + tau / dt)


def _torso(kp: Mapping[str, Point]) -> Point | None:
    """Where the body is on the floor for approach: the torso, since a nod or a bow moves the nose."""
    if "pelvis" in kp:
        return kp["pelvis"]
    for left, right in (("left_hip", "right_hip"), ("left_shoulder", "right_shoulder")):
        if left in kp and right in kp:
            a, b = kp[left], kp[right]
            return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2)
    return kp.get("neck") or kp.get("nose")


def _wave_reference(kp: Mapping[str, Point], elbow: Point | None) -> Point | None:
    """The body point a wave is measured against: the elbow the forearm turns about, else the torso.

    Relative motion, so that walking past or bowing (the whole arm moving with the body) is no wave.
    """
    if elbow is not None:
        return elbow
    if "neck" in kp:
        return kp["neck"]
    if "left_shoulder" in kp and "right_shoulder" in kp:
        a, b = kp["left_shoulder"], kp["right_shoulder"]
        return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2)
    return kp.get("pelvis")


class PersonFeatures:
    """The per-person memory that features need across frames (filters, histories, last values)."""

    __slots__ = (
        "_approaching",
        "_close",
        "_config",
        "_depth",
        "_distance",
        "_gaze",
        "_gaze_value",
        "_hand_filtered",
        "_hand_speed",
        "_hand_t",
        "_hand_velocity",
        "_hand_waving",
        "_raised",
        "_seen",
        "_track",
        "_velocity",
    )

    def __init__(self, config: PerceptionConfig) -> None:
        self._config = config
        self._close = False
        self._distance = math.inf
        self._depth = OneEuro(config.distance_cutoff, config.distance_beta)
        self._gaze = False
        self._gaze_value = 0.0
        self._raised = [False, False]
        self._hand_filtered: list[Point | None] = [None, None]
        self._hand_speed = [0.0, 0.0]
        self._hand_velocity: list[Point] = [(0.0, 0.0, 0.0), (0.0, 0.0, 0.0)]
        self._hand_t = [-math.inf, -math.inf]
        self._hand_waving = [False, False]
        self._approaching = "static"
        self._velocity = 0.0
        self._track: deque[tuple[float, float]] = deque()
        # When each measure was last computed: distance, gaze, raised (left, right), speed (left, right),
        # approach.
        self._seen = [-math.inf] * 7

    def update(self, t: float, kp: Mapping[str, Point]) -> Features:
        """Fold in this frame's keypoints (possibly empty) and return the factors at time t."""
        c = self._config
        seen = self._seen
        nose = kp.get("nose")

        # Distance on the floor plane (a tall person is not farther away), of the torso, filtered: the
        # paper's ‖p_nose‖ moves with every nod and bow; the nose stands in for a torso not seen.
        torso = _torso(kp)
        if torso is not None:
            distance = self._depth.update(t, math.hypot(torso[0], torso[1]))
            self._distance = distance
            self._close = not hysteresis(distance, c.close_distance, c.distance_band, not self._close)
            seen[0] = t
            self._update_approach(t, distance)

        left_eye, right_eye = kp.get("left_eye"), kp.get("right_eye")
        if nose is not None and left_eye is not None and right_eye is not None:
            g = gaze_function(nose, left_eye, right_eye, c.camera_position)
            if g is not None:
                self._gaze_value = g
                self._gaze = hysteresis(g, c.gaze_threshold, c.gaze_band, self._gaze)
                seen[1] = t

        for i, (wrist_key, elbow_key, hand_key) in enumerate(_HAND_KEYPOINTS):
            wrist = kp.get(wrist_key)
            if wrist is None:
                continue
            elbow = kp.get(elbow_key)
            if nose is not None:
                self._raised[i] = self._raise_test(wrist, elbow, nose, self._raised[i])
                seen[2 + i] = t
            reference = _wave_reference(kp, elbow)
            if reference is not None:
                # The hand when the source has it (a wave turns the hand about the wrist), else the wrist.
                moving = kp.get(hand_key) or wrist
                relative = (moving[0] - reference[0], moving[1] - reference[1], moving[2] - reference[2])
                self._update_hand_speed(i, t, relative)
                seen[4 + i] = t

        self._expire(t)
        raised, waving = self._raised, self._hand_waving
        return Features(
            raised_hands=raised[0] + raised[1],
            close=self._close,
            gaze=self._gaze,
            waving=(raised[0] and waving[0]) or (raised[1] and waving[1]),
            approaching=self._approaching,
            distance=self._distance,
            hands_raised=(raised[0], raised[1]),
            hand_speeds=(self._hand_speed[0], self._hand_speed[1]),
            gaze_value=self._gaze_value,
            approach_velocity=self._velocity,
        )

    def _raise_test(self, wrist: Point, elbow: Point | None, nose: Point, previous: bool) -> bool:
        c = self._config
        above_nose = hysteresis(wrist[2] - nose[2], -c.raise_margin, c.raise_band, previous)
        if elbow is None:
            return above_nose
        return above_nose and hysteresis(wrist[2] - elbow[2], c.raise_above_elbow, c.raise_band, previous)

    def _update_hand_speed(self, i: int, t: float, relative: Point) -> None:
        c = self._config
        previous = self._hand_filtered[i]
        dt = t - self._hand_t[i]  # since this hand was last seen, not the last frame
        if previous is None or dt <= 0:
            if previous is None:
                self._hand_filtered[i], self._hand_t[i] = relative, t
            return
        self._hand_t[i] = t
        alpha = 1.0 - math.exp(-dt / c.hand_smoothing)
        filtered = (
            previous[0] + alpha * (relative[0] - previous[0]),
            previous[1] + alpha * (relative[1] - previous[1]),
            previous[2] + alpha * (relative[2] - previous[2]),
        )
        self._hand_filtered[i] = filtered
        # Only a raised hand's motion counts: the stroke that brings a hand up (to clasp them before a
        # bow, say) is not a wave, and neither is the arm swing of walking.
        if self._raised[i]:
            velocity = (
                (filtered[0] - previous[0]) / dt,
                (filtered[1] - previous[1]) / dt,
                (filtered[2] - previous[2]) / dt,
            )
        else:
            velocity = (0.0, 0.0, 0.0)
        beta = 1.0 - math.exp(-dt / c.speed_smoothing)
        speed = self._hand_speed[i] = self._hand_speed[i] + beta * (
            math.hypot(*velocity) - self._hand_speed[i]
        )
        m = self._hand_velocity[i]
        m = self._hand_velocity[i] = (
            m[0] + beta * (velocity[0] - m[0]),
            m[1] + beta * (velocity[1] - m[1]),
            m[2] + beta * (velocity[2] - m[2]),
        )
        # A wave goes back and forth: its mean velocity stays small next to its mean speed, while the
        # single stroke of raising or lowering a hand has both alike.
        to_and_fro = math.hypot(*m) < c.wave_straightness * speed
        fast = hysteresis(speed, c.wave_speed, c.wave_band, self._hand_waving[i])
        self._hand_waving[i] = fast and (to_and_fro or self._hand_waving[i])

    def _update_approach(self, t: float, distance: float) -> None:
        c = self._config
        track = self._track
        if track and t <= track[-1][0]:
            return
        track.append((t, distance))
        while len(track) > 2 and track[1][0] <= t - c.approach_window:
            track.popleft()
        t0, d0 = track[0]
        if t - t0 < c.approach_window / 2:
            return  # not enough history yet: keep the last reading
        self._velocity = (d0 - distance) / (t - t0)
        self._seen[6] = t
        v, threshold, band = self._velocity, c.approach_speed, c.approach_band
        state = self._approaching
        if hysteresis(v, threshold, band, state == "approach"):
            self._approaching = "approach"
        elif hysteresis(-v, threshold, band, state == "leave"):
            self._approaching = "leave"
        else:
            self._approaching = "static"

    def _expire(self, t: float) -> None:
        """Fall back to the defaults for measures not computed for longer than hold_seconds."""
        limit = t - self._config.hold_seconds
        seen = self._seen
        if min(seen) >= limit:
            return  # everything measured recently (the usual frame)
        if seen[0] < limit:
            self._close, self._distance = False, math.inf
            self._depth.reset()
            self._track.clear()
        if seen[1] < limit:
            self._gaze, self._gaze_value = False, 0.0
        for i in range(2):
            if seen[2 + i] < limit:
                self._raised[i] = False
        for i in range(2):
            if seen[4 + i] < limit:
                self._hand_filtered[i] = None
                self._hand_speed[i] = 0.0
                self._hand_velocity[i] = (0.0, 0.0, 0.0)
                self._hand_waving[i] = False
        if seen[6] < limit:
            self._approaching, self._velocity = "static", 0.0
