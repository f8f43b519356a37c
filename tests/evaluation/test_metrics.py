"""Behaviour metrics on event logs built by hand, whose answers are worked out in the comments."""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path

import pytest

from masquerade.evaluation.metrics import compute_metrics, jain_index, metrics_from_log
from masquerade.events import (
    DecisionEvent,
    Event,
    EventLog,
    FrameEvent,
    JointsEvent,
    ObservationChange,
    PersonFrame,
    PersonOfInterestChange,
    SessionStart,
    TransitionStart,
    WatchdogEvent,
    read_event_log,
)

CliRunner = Callable[[Sequence[str]], tuple[int, str, str]]  # fixture of conftest.py

WAVE = "raised_hands=1;distance=close;gaze=gaze;hand_velocity=waving;approaching=static"
STAND = "raised_hands=0;distance=close;gaze=gaze;hand_velocity=not_waving;approaching=static"
LEAVE = "raised_hands=0;distance=far;gaze=no_gaze;hand_velocity=not_waving;approaching=leave"


def frame(t: float, people: Sequence[str], person_of_interest: str | None = None) -> FrameEvent:
    return FrameEvent(t, tuple(PersonFrame(p, {}, STAND, 0.5, 0.5, 0.0) for p in people), person_of_interest)


def decision(
    t: float, state: str, person: str | None = None, observation: str = "nobody", previous: str = "idle"
) -> DecisionEvent:
    """A decision whose motion is named after its state."""
    return DecisionEvent(
        t, previous, state, state, "neutral", "observation", person, observation, "test", 0.0
    )


def joints(t: float) -> JointsEvent:
    return JointsEvent(t, ("waist",), (0.0,))


def start(t: float, to_motion: str, from_motion: str = "idle") -> TransitionStart:
    return TransitionStart(t, from_motion, to_motion, 0.5, 0)


def test_reaction_is_timed_to_the_transition_start_not_the_thinned_joints() -> None:
    events: list[Event] = [
        frame(1.0, ["a"]),
        PersonOfInterestChange(1.0, None, "a"),  # stimulus at 1.0
        decision(1.3, "greet", "a", STAND),  # decision latency 0.3
        joints(1.32),
        start(1.35, "greet"),  # reaction latency 0.35 (the joints at 1.32 are the old motion)
        joints(1.36),
    ]
    latency = compute_metrics(events).latency
    assert latency.decision.median == pytest.approx(0.3)
    assert latency.reaction.median == pytest.approx(0.35)
    assert latency.motion_start == {"transition_start": 1, "joints": 0}


def test_without_a_transition_the_first_joints_after_the_decision_count() -> None:
    events: list[Event] = [
        frame(0.0, ["a"], "a"),
        PersonOfInterestChange(0.0, None, "a"),
        decision(0.1, "greet", "a", STAND),
        start(0.1, "greet"),
        ObservationChange(2.0, "a", STAND, WAVE),  # stimulus at 2.0
        joints(1.99),
        decision(2.2, "greet", "a", WAVE, previous="greet"),  # same motion: no transition
        joints(2.24),  # first joints after it: 0.24
        joints(2.28),
        decision(3.0, "wave_back", None, "nobody", previous="greet"),  # answers nothing, closes the wait
    ]
    latency = compute_metrics(events).latency
    assert latency.reaction.count == 2  # 0.1 (transition at 0.1) and 0.24 (joints at 2.24)
    assert latency.reaction.median == pytest.approx(0.17)
    assert latency.reaction.max == pytest.approx(0.24)
    assert latency.motion_start == {"transition_start": 1, "joints": 1}


def test_a_superseded_observation_is_never_answered_even_if_it_comes_back() -> None:
    events: list[Event] = [
        frame(0.0, ["a"], "a"),
        PersonOfInterestChange(0.0, None, "a"),
        decision(0.2, "greet", "a", STAND),  # answers the person-of-interest change: 0.2
        start(0.2, "greet"),
        ObservationChange(1.0, "a", STAND, WAVE),  # superseded by 1.1 before any decision
        ObservationChange(1.1, "a", WAVE, LEAVE),
        ObservationChange(2.0, "a", LEAVE, WAVE),  # the wave again: latency from 2.0, not 1.0
        decision(2.5, "wave_back", "a", WAVE, previous="greet"),
        start(2.5, "wave_back", "greet"),
    ]
    latency = compute_metrics(events).latency
    assert latency.superseded == 2
    assert latency.decision.count == 2
    assert latency.decision.max == pytest.approx(0.5)
    assert latency.pending_at_end == 0


def test_only_the_person_of_interest_makes_stimuli() -> None:
    events: list[Event] = [
        frame(0.0, ["a", "b"], "a"),
        PersonOfInterestChange(0.0, None, "a"),
        decision(0.1, "greet", "a", STAND),
        start(0.1, "greet"),
        ObservationChange(1.0, "b", STAND, WAVE),  # b is not the person of interest
        decision(1.5, "wave_back", "b", WAVE, previous="greet"),
        start(1.5, "wave_back", "greet"),
    ]
    latency = compute_metrics(events).latency
    assert latency.decision.count == 1
    assert latency.superseded == 0 and latency.pending_at_end == 0


def test_only_a_decision_for_that_person_and_observation_answers() -> None:
    events: list[Event] = [
        frame(0.0, ["a", "b"], "a"),
        ObservationChange(1.0, "a", STAND, WAVE),  # stimulus at 1.0
        decision(1.2, "wave_back", "b", WAVE),  # another person: no answer
        decision(1.4, "greet", "a", STAND, previous="wave_back"),  # an old observation: no answer
        decision(1.6, "wave_back", "a", WAVE, previous="greet"),  # the answer: 0.6
        start(1.6, "wave_back", "greet"),
    ]
    latency = compute_metrics(events).latency
    assert latency.decision.count == 1
    assert latency.decision.median == pytest.approx(0.6)
    assert latency.reaction.median == pytest.approx(0.6)


def test_a_decision_that_never_moves_the_robot_is_unexecuted() -> None:
    events: list[Event] = [
        PersonOfInterestChange(0.0, None, "a"),
        decision(0.5, "greet", "a", STAND),
        decision(0.51, "hide", None, "nobody", previous="greet"),  # no transition, no joints between
        ObservationChange(1.0, "b", None, STAND),  # not a stimulus (b is not of interest)
        PersonOfInterestChange(2.0, "a", "b"),  # still waiting at the end of the log
    ]
    latency = compute_metrics(events).latency
    assert latency.unexecuted == 1
    assert latency.reaction.count == 0
    assert latency.decision.count == 1
    assert latency.pending_at_end == 1


def test_latency_median_p95_and_max() -> None:
    """Twenty stimuli answered after 0.1, 0.2, ..., 2.0 s: median 1.05, p95 1.9 + 0.05·0.1, max 2.0."""
    events: list[Event] = []
    for k in range(1, 21):
        t0 = 10.0 * k
        person = f"p{k}"
        events += [
            PersonOfInterestChange(t0, None, person),
            decision(t0 + 0.1 * k, f"s{k}", person, STAND),
            start(t0 + 0.1 * k, f"s{k}"),
        ]
    reaction = compute_metrics(events).latency.reaction
    assert reaction.count == 20
    assert reaction.median == pytest.approx(1.05)
    assert reaction.p95 == pytest.approx(1.905)
    assert reaction.max == pytest.approx(2.0)


def test_diversity_of_a_three_minute_session() -> None:
    """States: A 0-10, B 10-20, C 20-130, A 130-180. Minutes: {A,B,C}, {C}, {C,A} → 2 per minute."""
    events: list[Event] = [
        frame(0.0, []),
        decision(10.0, "B", previous="A"),
        decision(20.0, "C", previous="B"),
        decision(70.0, "C", previous="C"),  # repeats motion C
        decision(130.0, "A", previous="C"),
        frame(180.0, []),
    ]
    diversity = compute_metrics(events).diversity
    assert diversity.states_visited == 3
    assert diversity.distinct_states_per_minute == pytest.approx(2.0)
    assert diversity.repeat_motion_share == pytest.approx(1 / 3)  # (B,C) (C,C) (C,A)
    shares = (60 / 180, 10 / 180, 110 / 180)  # A, B, C by time
    assert diversity.state_entropy_bits == pytest.approx(-sum(p * math.log2(p) for p in shares))


def test_a_robot_stuck_in_one_state_has_no_diversity() -> None:
    events: list[Event] = [
        frame(0.0, []),
        *(decision(t, "read", previous="read") for t in (5, 25, 45)),
        frame(50, []),
    ]
    diversity = compute_metrics(events).diversity
    assert diversity.distinct_states_per_minute == 1.0  # shorter than a minute: one window
    assert diversity.repeat_motion_share == 1.0
    assert diversity.state_entropy_bits == 0.0


def test_attention_fairness_uses_shares_of_shared_time() -> None:
    """a and b together 0-40 s (a of interest 0-30, b 30-40), then a alone until 100 s.

    Shares of the shared 40 s: a 0.75, b 0.25 → Jain (1.0)² / (2·(0.75² + 0.25²)) = 0.8.
    """
    events: list[Event] = [
        frame(0.0, ["a", "b"], "a"),
        frame(30.0, ["a", "b"], "b"),
        frame(40.0, ["a"], "a"),
        frame(100.0, ["a"], "a"),
    ]
    attention = compute_metrics(events).attention
    assert attention.shared_seconds == pytest.approx(40.0)
    assert attention.attention_share == pytest.approx({"a": 0.75, "b": 0.25})
    assert attention.jain_index == pytest.approx(0.8)
    assert attention.attended_seconds == pytest.approx({"a": 90.0, "b": 10.0})


def test_fairness_is_undefined_for_one_person_and_perfect_for_equal_turns() -> None:
    alone = compute_metrics([frame(0.0, ["a"], "a"), frame(60.0, ["a"], "a")]).attention
    assert alone.jain_index is None and alone.shared_seconds == 0.0
    turns = [frame(10.0 * k, ["a", "b", "c"], "abc"[k % 3]) for k in range(31)]
    assert compute_metrics(turns).attention.jain_index == pytest.approx(1.0)
    ignored = [frame(0.0, ["a", "b"], None), frame(10.0, ["a", "b"], None)]
    assert compute_metrics(ignored).attention.jain_index is None


def test_jain_index_bounds() -> None:
    assert jain_index([1.0, 1.0, 1.0, 1.0]) == pytest.approx(1.0)
    assert jain_index([1.0, 0.0, 0.0, 0.0]) == pytest.approx(0.25)
    assert jain_index([0.0, 0.0]) is None


def test_time_to_first_engagement() -> None:
    events: list[Event] = [
        frame(0.0, []),
        decision(1.0, "read"),  # nobody there: not an engagement
        frame(5.0, ["a"]),  # the first person appears
        decision(5.5, "read", None, previous="read"),
        decision(7.0, "greet", "a", STAND, previous="read"),  # 7.0 - 5.0
    ]
    assert compute_metrics(events).time_to_first_engagement == pytest.approx(2.0)
    assert compute_metrics(events[:4]).time_to_first_engagement is None


def test_watchdog_events_are_counted_and_empty_the_scene() -> None:
    events: list[Event] = [
        frame(0.0, ["a", "b"], "a"),
        WatchdogEvent(10.0, "lost", "no frame for 0.5 s"),
        WatchdogEvent(20.0, "resumed", ""),
        frame(20.0, ["a", "b"], "a"),
        WatchdogEvent(25.0, "lost", "no frame for 0.5 s"),
        frame(30.0, [], None),
    ]
    report = compute_metrics(events)
    assert report.watchdog == {"lost": 2, "resumed": 1}
    assert report.attention.shared_seconds == pytest.approx(15.0)  # 0-10 and 20-25


def session(path: Path) -> list[Event]:
    """A short session written through the real `EventLog`, which thins joints to 25 Hz."""
    events: list[Event] = [
        SessionStart(0.0, "Scrooge", "robot.urdf", "replay", {}),
        frame(0.0, []),
        frame(1.0, ["a"], "a"),
        ObservationChange(1.0, "a", None, STAND),
        PersonOfInterestChange(1.0, None, "a"),
        joints(1.30),  # written
        decision(1.305, "greet", "a", STAND),
        joints(1.31),  # written though 0.01 s after the last one: the first after a decision
        joints(1.33),  # dropped by the 25 Hz thinning
        joints(1.35),  # written: a thinning period after the last one
        frame(2.0, ["a"], "a"),
    ]
    log = EventLog(path)
    for event in events:
        log.on_event(event)
    log.close()
    return events


def test_metrics_from_a_written_log_equal_the_live_ones_though_joints_are_thinned(tmp_path: Path) -> None:
    path = tmp_path / "session.jsonl"
    events = session(path)
    live = compute_metrics(events)
    assert live.latency.reaction.median == pytest.approx(1.31 - 1.0)
    assert metrics_from_log(path) == live
    assert [e.t for e in read_event_log(path) if isinstance(e, JointsEvent)] == [1.30, 1.31, 1.35]


def test_cli_metrics_json_and_table(tmp_path: Path, run_cli: CliRunner) -> None:
    path = tmp_path / "session.jsonl"
    session(path)
    code, out, _ = run_cli(["metrics", str(path), "--json"])
    assert code == 0
    data = json.loads(out)
    assert data["latency"]["reaction"]["median"] == pytest.approx(0.31)
    assert data["decisions"] == 1 and data["people"] == 1
    assert data["time_to_first_engagement"] == pytest.approx(0.305)
    code, out, _ = run_cli(["metrics", str(path)])
    assert code == 0 and "reaction latency" in out


def test_cli_metrics_bad_log_names_the_line(tmp_path: Path, run_cli: CliRunner) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_text(
        '{"kind": "frame", "t": 0.0, "people": [], "person_of_interest": null}\n{"kind": "dance"}\n'
    )
    code, out, err = run_cli(["metrics", str(path)])
    assert (code, out) == (1, "")
    assert f"{path}:2: unknown event kind 'dance'" in err


def test_a_log_cut_off_mid_line_is_read_up_to_it(tmp_path: Path, run_cli: CliRunner) -> None:
    path = tmp_path / "session.jsonl"
    session(path)
    whole = path.read_bytes()
    code, expected, _ = run_cli(["metrics", str(path), "--json"])
    path.write_bytes(whole + b'{"kind":"frame","t":2.04,"peo')
    code, out, err = run_cli(["metrics", str(path), "--json"])
    assert code == 0 and out == expected
    assert "the last line is cut off" in err
