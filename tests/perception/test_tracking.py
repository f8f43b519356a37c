from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masquerade.perception.config import PerceptionConfig
from masquerade.perception.skeleton import Skeleton
from masquerade.perception.tracking import Tracker, _pair


def body(x: float, y: float, pid: str | None = None, height: float = 1.7) -> Skeleton:
    return Skeleton.from_points(pid, [("pelvis", (x, y, 0.95)), ("nose", (x, y, height - 0.12))])


def ids(tracked: list) -> dict[str, tuple[float, float]]:
    return {t.id: t.position[:2] for t in tracked if t.skeleton is not None}


IMMEDIATE = PerceptionConfig(confirm_seconds=0)  # every detection is a person at once


def test_people_without_ids_keep_theirs_when_they_cross_paths_slowly() -> None:
    tracker = Tracker(IMMEDIATE)
    first, _ = tracker.update(0.0, [body(2, -1), body(2, 1)])
    a, b = sorted(ids(first), key=lambda i: ids(first)[i][1])
    for k in range(1, 40):
        y = -1 + k * 0.05  # they walk toward each other, 5 cm a frame, and swap sides
        tracked, _ = tracker.update(k / 30, [body(2, y), body(2, -y)])
        positions = ids(tracked)
        assert positions[a][1] == y and positions[b][1] == -y


def test_source_ids_are_kept_and_removal_is_after_half_a_second() -> None:
    tracker = Tracker()
    tracker.update(0.0, [body(2, 0, "7")])
    tracked, removed = tracker.update(0.4, [])
    assert [t.id for t in tracked] == ["7"] and tracked[0].skeleton is None and removed == []
    tracked, removed = tracker.update(0.6, [])
    assert tracked == [] and removed == ["7"]


def test_reentry_near_the_exit_gets_the_old_id_back() -> None:
    tracker = Tracker(PerceptionConfig(reentry_seconds=5.0))
    tracker.update(0.0, [body(2, 3, "4")])
    tracker.update(1.0, [])  # gone: removed from the guest base
    tracked, _ = tracker.update(3.0, [body(2.2, 2.8, "9")])  # the camera gives them a new id
    assert [t.id for t in tracked] == ["4"]
    # The source keeps using its new id; we keep answering with the old one.
    tracked, _ = tracker.update(3.1, [body(2.3, 2.7, "9")])
    assert [t.id for t in tracked] == ["4"]


def test_someone_else_at_the_same_door_or_too_late_is_new() -> None:
    tracker = Tracker(PerceptionConfig(reentry_seconds=5.0))
    tracker.update(0.0, [body(2, 3, "4")])
    tracker.update(1.0, [])
    tracked, _ = tracker.update(2.0, [body(2, 3, "5", height=1.2)])  # a child, not the adult who left
    assert [t.id for t in tracked] == ["5"]
    tracker.update(2.0 + 1.0, [])
    tracked, _ = tracker.update(20.0, [body(2, 3, "6", height=1.2)])  # long after: a new visit
    assert [t.id for t in tracked] == ["6"]


def test_time_going_back_starts_afresh() -> None:
    tracker = Tracker(IMMEDIATE)
    tracker.update(5.0, [body(2, 0)])
    tracked, _ = tracker.update(0.0, [body(-3, 0)])
    assert len(tracked) == 1


def test_a_detection_without_an_id_becomes_a_person_only_when_it_persists() -> None:
    tracker = Tracker(PerceptionConfig(confirm_seconds=0.2))
    flash, _ = tracker.update(0.0, [body(6, 0)])  # one frame of a ghost, then nothing
    gone, removed = tracker.update(0.9, [])
    assert flash == [] and gone == [] and removed == []
    seen = [tracker.update(1.0 + k / 30, [body(2, 0)])[0] for k in range(10)]
    assert [len(tracked) for tracked in seen[:6]] == [0] * 6  # under 0.2 s: not yet
    assert all(len(tracked) == 1 for tracked in seen[7:])
    assert seen[-1][0].first_seen == 1.0
    assert [t.id for t in tracker.update(2.0, [body(2, 0, "7")])[0]] == ["7"]  # a source's track: at once


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-5, 5), st.floats(-5, 5)), min_size=1, max_size=1),
    st.lists(st.tuples(st.floats(-5, 5), st.floats(-5, 5)), min_size=1, max_size=6),
)
def test_single_row_shortcut_is_the_optimal_assignment(rows: list, columns: list) -> None:
    as_points = [(x, y, 0.0) for x, y in rows], [(x, y, 0.0) for x, y in columns]
    for first, second in (as_points, as_points[::-1]):
        pairs = _pair(first, second, gate=3.0)
        a = np.array([p[:2] for p in first])
        b = np.array([p[:2] for p in second])
        cost = np.hypot(*(a[:, None, :] - b[None, :, :]).transpose(2, 0, 1))
        best = cost.min()
        if best <= 3.0:
            assert len(pairs) == 1 and cost[pairs[0]] == pytest.approx(best)
        else:
            assert pairs == []
