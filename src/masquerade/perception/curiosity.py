"""Curiosity Φ(p), equation (5) of the paper: how interesting a person is to the robot right now.

Φ(p) = Θ(t) · (w_0 + w_d ‖p_nose‖ + w_h (h_r + h_l) + w_v (v̂_r + v̂_l) + w_g g(p) + w_a v̂_nose)

Beyond the paper: the bias w_0 and a negative w_d make Φ fall with distance yet stay positive in a
room, and Φ is clipped at 0, so turn-taking's multiplicative refinement (eq. 6) keeps its meaning.
Only raised hands contribute hand speed (a walker's arm swing is not interest). Θ(t) = 1 − exp(−t_seen/τ)
is the habituation factor: someone who just appeared, or flickers in and out, counts for little.
"""

from __future__ import annotations

import math

from masquerade.perception.config import CuriosityWeights
from masquerade.perception.features import Features


def habituation(seconds_seen: float, weights: CuriosityWeights) -> float:
    """Θ(t): 0 for someone just seen, → 1 for someone seen for a while."""
    return 1.0 - math.exp(-max(seconds_seen, 0.0) / weights.habituation_seconds)


def curiosity(features: Features, seconds_seen: float, weights: CuriosityWeights) -> float:
    """Φ(p) ≥ 0 for one person."""
    distance = features.distance
    if not math.isfinite(distance):
        return 0.0  # nothing measured yet (or for too long): not a candidate
    left, right = features.hands_raised
    speeds = features.hand_speeds
    hand_speed = (speeds[0] if left else 0.0) + (speeds[1] if right else 0.0)
    score = (
        weights.bias
        + weights.distance * distance
        + weights.raised_hand * (left + right)
        + weights.hand_speed * hand_speed
        + weights.gaze * features.gaze_value
        + weights.approach * features.approach_velocity
    )
    return max(score, 0.0) * habituation(seconds_seen, weights)
