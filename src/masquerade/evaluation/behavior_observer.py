"""The behaviour observer: nearest centroid on trace features.

For every observation factor value, the distribution of the motions and faces the robot chose in
answer to it, plus the time shares of motions and faces with people present and with nobody. It
trains on one half of the suite and is tested on the other: different shipped scenarios *and*
different seeds. Nearest centroid is written with numpy: scikit-learn is not a dependency, and
the rule is two lines.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from masquerade.evaluation.recognition import Recognition, label_of, study_labels
from masquerade.evaluation.study import Answer, confusion_matrix
from masquerade.evaluation.traces import Trace, run_name
from masquerade.io import InputError
from masquerade.vocabulary import NOBODY_KEY, Observation, Vocabulary


def _distribution(counts: Counter[str], names: Sequence[str]) -> np.ndarray:
    total = sum(counts[name] for name in names)
    return np.array([counts[name] / total for name in names]) if total else np.zeros(len(names))


def trace_features(trace: Trace, vocabulary: Vocabulary) -> np.ndarray:
    """The features of a trace (fixed order given the vocabulary), all shares in [0, 1].

    For each factor value (and `nobody`): the motion and face distribution of the decisions whose
    observation has that value, backed off to the trace's overall distribution when there were
    none; then the time shares of motions and faces with people present, and of motions alone.
    """
    motions, faces = vocabulary.motion_names, vocabulary.face_names
    overall_motions = Counter(choice.motion for choice in trace.choices)
    overall_faces = Counter(choice.face for choice in trace.choices)
    by_value: dict[str, tuple[Counter[str], Counter[str]]] = {}
    for choice in trace.choices:
        observation = Observation.parse(choice.observation)
        keys = [f"{f}={v}" for f, v in observation.values] or [NOBODY_KEY]
        for key in keys:
            motion_counts, face_counts = by_value.setdefault(key, (Counter(), Counter()))
            motion_counts[choice.motion] += 1
            face_counts[choice.face] += 1
    values = [
        f"{factor}={value}" for factor, options in vocabulary.factor_values.items() for value in options
    ]
    parts = []
    for key in [*values, NOBODY_KEY]:
        motion_counts, face_counts = by_value.get(key, (overall_motions, overall_faces))
        parts += [_distribution(motion_counts, motions), _distribution(face_counts, faces)]

    def shares(shown: dict[str, float], kind: str, names: Sequence[str], seconds: float) -> np.ndarray:
        return np.array([shown.get(f"{kind}:{name}", 0.0) / seconds if seconds else 0.0 for name in names])

    parts += [
        shares(trace.shown_with_people, "motion", motions, trace.seconds_with_people),
        shares(trace.shown_with_people, "face", faces, trace.seconds_with_people),
        shares(trace.shown_alone, "motion", motions, trace.seconds_alone),
    ]
    return np.concatenate(parts)


@dataclass(frozen=True, slots=True)
class NearestCentroid:
    """Each class is its training mean; a sample belongs to the nearest mean (Euclidean)."""

    labels: tuple[str, ...]
    centroids: np.ndarray

    @classmethod
    def fit(cls, features: np.ndarray, labels: Sequence[str]) -> NearestCentroid:
        names = tuple(dict.fromkeys(labels))
        array = np.asarray(labels)
        return cls(names, np.stack([features[array == name].mean(axis=0) for name in names]))

    def predict(self, features: np.ndarray) -> list[str]:
        distances = np.linalg.norm(features[:, None, :] - self.centroids[None, :, :], axis=2)
        return [self.labels[i] for i in distances.argmin(axis=1)]


def behavior_observer(traces: Sequence[Trace], vocabulary: Vocabulary) -> Recognition:
    """Train the nearest-centroid observer on the training runs, answer for the test runs."""
    train = [t for t in traces if t.case.split == "train"]
    test = [t for t in traces if t.case.split == "test"]
    if not train or not test:
        raise InputError("the suite needs runs to train on and runs to test on: give two scenarios or more")
    model = NearestCentroid.fit(
        np.stack([trace_features(t, vocabulary) for t in train]), [label_of(t.persona) for t in train]
    )
    predicted = model.predict(np.stack([trace_features(t, vocabulary) for t in test]))
    answers = tuple(
        Answer(run_name(t), label_of(t.persona), chosen, 100.0)
        for t, chosen in zip(test, predicted, strict=True)
    )
    return Recognition(
        "behavior", answers, confusion_matrix(answers, study_labels(traces)), len(train), len(test)
    )
