"""Replaying an event log: paced by its time stamps on an injected clock, with pause and speed."""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
from viewer_synthetic import decision, face, frame, joints, session_start

from masquerade.actions.faces import BLEND_SECONDS, face_shape
from masquerade.events import Event, EventLog, SessionStart
from masquerade.io import InputError
from masquerade.session import open_runtime
from masquerade.viewer import Replay, RuntimeControls, open_viewer, replay_log
from masquerade.viewer.face import face_image
from masquerade.viewer.model import decision_markdown
from masquerade.viewer.viser_view import ViserViewer


class FakeClock:
    def __init__(self) -> None:
        self.now = 100.0
        self.slept: list[float] = []

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        assert seconds > 0
        self.slept.append(seconds)
        self.now += seconds


@dataclass
class Recorder:
    clock: FakeClock
    received: list[tuple[float, Event]] = field(default_factory=list)
    on_receive: Callable[[Event], None] | None = None

    def on_event(self, event: Event) -> None:
        self.received.append((self.clock.now, event))
        if self.on_receive is not None:
            self.on_receive(event)


@pytest.fixture
def log(tmp_path: Path) -> Path:
    path = tmp_path / "events.jsonl"
    event_log = EventLog(path)
    for event in (
        session_start(0.0),
        frame(1.0, waving=False),
        decision(3.0, "read_book", "greet", "wave_hand_big", "smile"),
        face(3.0, "smile"),
        frame(7.0, waving=True),
    ):
        event_log.on_event(event)
    event_log.close()
    return path


def play(log: Path, speed: float) -> Recorder:
    clock = FakeClock()
    received = Recorder(clock)
    assert Replay(log, speed, clock=clock, sleep=clock.sleep).run(received) == 5
    return received


def offsets(recorder: Recorder) -> list[float]:
    return [round(wall - 100.0, 6) for wall, _ in recorder.received]


def test_events_arrive_at_their_time_stamps_divided_by_speed(log: Path) -> None:
    assert offsets(play(log, 1.0)) == [0.0, 1.0, 3.0, 3.0, 7.0]
    assert offsets(play(log, 2.0)) == [0.0, 0.5, 1.5, 1.5, 3.5]


def test_events_keep_their_content_and_order(log: Path) -> None:
    kinds = [event.kind for _, event in play(log, 4.0).received]
    assert kinds == ["session_start", "frame", "decision", "face", "frame"]


def test_infinite_speed_plays_without_waiting(log: Path) -> None:
    recorder = play(log, math.inf)
    assert offsets(recorder) == [0.0] * 5
    assert recorder.clock.slept == []


def test_a_slow_subscriber_does_not_push_the_later_events_back(log: Path) -> None:
    def slow(_: Event) -> None:
        clock.now += 0.4

    clock = FakeClock()
    recorder = Recorder(clock, on_receive=slow)
    Replay(log, 1.0, clock=clock, sleep=clock.sleep).run(recorder)
    assert offsets(recorder) == [0.0, 1.0, 3.0, 3.4, 7.0]


def test_pause_holds_the_replay_and_resuming_keeps_the_gaps(log: Path) -> None:
    clock = FakeClock()
    paused_until = 100.0 + 1.0 + 2.0

    def pause_after_first_frame(event: Event) -> None:
        if event.kind == "frame" and event.t == 1.0:
            replay.set_paused(True)

    def sleep(seconds: float) -> None:
        clock.sleep(seconds)
        if clock.now >= paused_until:
            replay.set_paused(False)

    replay = Replay(log, 1.0, clock=clock, sleep=sleep, poll=0.5)
    recorder = Recorder(clock, on_receive=pause_after_first_frame)
    replay.run(recorder)
    assert offsets(recorder) == [0.0, 1.0, 5.0, 5.0, 9.0]


def test_speed_changes_apply_to_what_is_left(log: Path) -> None:
    clock = FakeClock()
    replay = Replay(log, 1.0, clock=clock, sleep=clock.sleep)

    def faster_after_decision(event: Event) -> None:
        if event.kind == "decision":
            replay.set_speed(4.0)

    recorder = Recorder(clock, on_receive=faster_after_decision)
    replay.run(recorder)
    assert offsets(recorder) == [0.0, 1.0, 3.0, 3.0, 4.0]


def test_replay_is_the_views_controls_but_cannot_switch_persona(log: Path) -> None:
    replay = Replay(log)
    assert isinstance(replay, RuntimeControls)
    assert replay.personas == ()
    with pytest.raises(ValueError, match="persona it recorded"):
        replay.set_persona("Scrooge")
    with pytest.raises(ValueError, match="positive"):
        replay.set_speed(0.0)


def test_replay_log_of_a_missing_file_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such file"):
        replay_log(tmp_path / "missing.jsonl", Recorder(FakeClock()))


def test_a_replayed_log_shows_in_the_viewer_as_it_did_live(tmp_path: Path) -> None:
    path = tmp_path / "live.jsonl"
    event_log = EventLog(path)
    for event in (
        session_start(0.0),
        frame(0.5, waving=True),
        joints(0.5, lift=1.2),
        decision(1.0, "read_book", "greet", "wave_hand_big", "smile"),
        face(1.0, "smile"),
        frame(1.5, waving=True),
    ):
        event_log.on_event(event)
    event_log.close()
    viewer = open_viewer(port=0)
    try:
        assert replay_log(path, viewer, speed=math.inf) == 6
        assert isinstance(viewer, ViserViewer)
        assert "**State** `greet`" in viewer.status_text.content
        assert viewer.face_panel.label == "face: smile"
        assert viewer.configuration["left_shoulder_pitch"] == pytest.approx(-1.2)
        assert viewer.people["7"].label.text.startswith("★ 7")
    finally:
        viewer.close()


def test_a_logs_robot_is_resolved_like_robot_and_what_is_no_robot_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "events.jsonl"
    event_log = EventLog(path)
    event_log.on_event(session_start(0.0, urdf=Path("/elsewhere/masquerade/data/robots/default.urdf")))
    event_log.close()
    clock = FakeClock()
    received = Recorder(clock)
    Replay(path, clock=clock, sleep=clock.sleep).run(received)
    ((_, start),) = received.received
    assert isinstance(start, SessionStart) and Path(start.robot_urdf).is_file()
    assert Path(start.robot_urdf).name == "default.urdf", "the shipped robot of that name"
    for not_a_robot in (Path("/etc/passwd"), tmp_path / "events.jsonl"):
        event_log = EventLog(path)
        event_log.on_event(session_start(0.0, urdf=not_a_robot))
        event_log.close()
        with pytest.raises(InputError, match="is not a URDF robot model"):
            Replay(path, clock=clock, sleep=clock.sleep).run(Recorder(clock))


def test_in_a_replayed_run_the_panels_face_is_the_one_its_decision_line_names(tmp_path: Path) -> None:
    """At every event of a replayed run, the face the panel names is the face the decision line names
    (the decision's state's face, or the rest face shown since); once its blend is over, the panel's
    picture is that face's."""
    path = tmp_path / "run.jsonl"
    runtime = open_runtime("minion", "sim:two_people", seed=1)
    event_log = EventLog(path)
    runtime.bus.subscribe(event_log)
    runtime.run()
    event_log.close()
    viewer = open_viewer(port=0)
    assert isinstance(viewer, ViserViewer)
    named_since: list[tuple[str, float]] = []  # each face the line names, from when
    checked = 0

    def check(event: Event) -> None:
        nonlocal checked
        viewer.on_event(event)
        if viewer.decision_text.content == decision_markdown(None):
            return
        named = re.findall(r"face `([^`]+)`", viewer.decision_text.content)[-1]
        shown = viewer.face_panel.label.split()[1]
        assert shown == named, f"at {event.t:.2f} s ({event.kind}): the panel shows {shown}, the line {named}"
        if not named_since or named_since[-1][0] != named:
            named_since.append((named, event.t))
        if event.t >= named_since[-1][1] + BLEND_SECONDS:
            assert np.array_equal(viewer.face_panel.image, face_image(face_shape(named))), (
                f"at {event.t:.2f} s"
            )
        checked += 1

    try:
        replay_log(path, Recorder(FakeClock(), on_receive=check), speed=math.inf)
    finally:
        viewer.close()
    assert len(named_since) >= 4 and checked > 1000, "several face changes, checked at every event"
