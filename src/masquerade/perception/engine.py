"""The perception engine: one frame of skeletons in, the guests (observation, Φ, heading) out.

Tracking, features and curiosity for every person, with all time taken from `frame.t`, so a replay or
a simulation runs faster than real time and gives the same guests twice.
"""

from __future__ import annotations

import math

from masquerade.io import InputError
from masquerade.perception.config import PerceptionConfig
from masquerade.perception.curiosity import curiosity
from masquerade.perception.features import Features, PersonFeatures
from masquerade.perception.skeleton import Frame, Skeleton
from masquerade.perception.tracking import Tracker
from masquerade.vocabulary import Guest, Observation, Vocabulary, default_vocabulary

_EMPTY: dict[str, tuple[float, float, float]] = {}


class Perception:
    """Keeps the guest base and each guest's feature memory between frames."""

    def __init__(self, vocabulary: Vocabulary | None = None, config: PerceptionConfig | None = None) -> None:
        self.vocabulary = vocabulary or default_vocabulary()
        self.config = config or PerceptionConfig()
        self._factors = tuple(f.name for f in self.vocabulary.factors)
        known = {"raised_hands", "distance", "gaze", "hand_velocity", "approaching"}
        if not set(self._factors) <= known:
            unknown = ", ".join(sorted(set(self._factors) - known))
            raise InputError(
                f"vocabulary {self.vocabulary.name!r} has factors perception cannot measure: {unknown}"
            )
        self._tracker = Tracker(self.config)
        self._people: dict[str, PersonFeatures] = {}
        self._features: dict[str, Features] = {}
        self._skeletons: dict[str, Skeleton] = {}
        self._last_t = -math.inf
        self._observations: dict[tuple[int, bool, bool, bool, str], Observation] = {}

    def update(self, frame: Frame) -> tuple[Guest, ...]:
        """Fold in one frame; returns everyone in the guest base (seen within `remove_after`).

        A frame earlier than the last one (a replay that loops) starts a fresh guest base.
        """
        t = frame.t
        if t < self._last_t:
            self.reset()
        self._last_t = t
        low, high = self.config.head_height
        people = [
            s for s in frame.skeletons if "nose" not in s.keypoints or low <= s.keypoints["nose"][2] <= high
        ]
        tracked, removed = self._tracker.update(t, people)
        for person_id in removed:
            self._people.pop(person_id, None)
            self._features.pop(person_id, None)
            self._skeletons.pop(person_id, None)
        weights = self.config.curiosity
        guests = []
        for person in tracked:
            memory = self._people.get(person.id)
            if memory is None:
                memory = self._people[person.id] = PersonFeatures(self.config)
            if person.skeleton is not None:
                self._skeletons[person.id] = person.skeleton
                features = memory.update(t, person.skeleton.keypoints)
            else:
                features = memory.update(t, _EMPTY)
            self._features[person.id] = features
            x, y, _ = person.position
            guests.append(
                Guest(
                    id=person.id,
                    observation=self._observation(features),
                    curiosity=curiosity(features, t - person.first_seen, weights),
                    heading=math.atan2(y, x),
                    position=person.position,
                )
            )
        return tuple(guests)

    def skeleton(self, guest_id: str) -> Skeleton | None:
        """The guest's last seen keypoints (for the viewer and recorders), None when not in the guest base."""
        return self._skeletons.get(guest_id)

    def features(self, guest_id: str) -> Features | None:
        """The guest's last features, with the continuous measures behind the observation."""
        return self._features.get(guest_id)

    def reset(self) -> None:
        """Forget everyone."""
        self._tracker.reset()
        self._people.clear()
        self._features.clear()
        self._skeletons.clear()
        self._last_t = -math.inf

    def _observation(self, features: Features) -> Observation:
        # Cached by the discrete values: one dict look-up per person and frame.
        key = (features.raised_hands, features.close, features.gaze, features.waving, features.approaching)
        observation = self._observations.get(key)
        if observation is None:
            values = features.factor_values()
            observation = self.vocabulary.observation(**{name: values[name] for name in self._factors})
            self._observations[key] = observation
        return observation
