"""The whole system on a simulated clock: reproducible, watchful, fair, quick to react."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.library import load_library
from masquerade.behavior.database import load_database
from masquerade.drivers.registry import open_driver
from masquerade.evaluation.metrics import BehaviorMetrics
from masquerade.events import (
    EventBus,
    EventLog,
    FrameEvent,
    JointsEvent,
    PersonOfInterestChange,
    WarningEvent,
    WatchdogEvent,
    read_event_log,
)
from masquerade.perception.sources import open_source
from masquerade.runtime import Runtime
from masquerade.vocabulary import default_vocabulary

VOCABULARY = default_vocabulary()
EXAMPLE = Path(str(resources.files("masquerade") / "data" / "personas" / "shy_librarian.json"))


@pytest.fixture(scope="module")
def library():
    return load_library("default", motion_names=VOCABULARY.motion_names)


def make_runtime(library, source: str, seed: int = 0) -> tuple[Runtime, list]:
    events: list = []
    bus = EventBus()

    class Collect:
        def on_event(self, event):
            events.append(event)

    bus.subscribe(Collect())
    runtime = Runtime(
        source=open_source(source, rng=np.random.default_rng(seed)),
        source_name=source,
        database=load_database(EXAMPLE, VOCABULARY),
        vocabulary=VOCABULARY,
        library=library,
        driver=open_driver(
            "sim",
            library.robot.joints,
            lambda v: bus.publish(WarningEvent(v.t, str(v))),
            rest=library.robot.rest_pose.tolist(),
        ),
        bus=bus,
    )
    return runtime, events


def test_same_seed_same_log(library, tmp_path: Path):
    logs = []
    for name in ("a", "b"):
        runtime, _ = make_runtime(library, "sim:greeting", seed=3)
        log = EventLog(tmp_path / f"{name}.jsonl")
        runtime.bus.subscribe(log)
        runtime.run()
        log.close()
        logs.append((tmp_path / f"{name}.jsonl").read_bytes())
    assert logs[0] == logs[1]
    assert len(logs[0]) > 10_000
    runtime, _ = make_runtime(library, "sim:greeting", seed=4)
    log = EventLog(tmp_path / "c.jsonl")
    runtime.bus.subscribe(log)
    runtime.run()
    log.close()
    assert (tmp_path / "c.jsonl").read_bytes() != logs[0], "the seed drives the scenario's noise"


def test_two_people_get_the_robots_attention_in_turn(library):
    runtime, events = make_runtime(library, "sim:two_people")
    runtime.run()
    attended = {e.person for e in events if isinstance(e, PersonOfInterestChange) and e.person}
    assert len(attended) == 2


@pytest.mark.parametrize("scenario", ["greeting", "two_people", "crowd", "shy_visitor"])
def test_median_reaction_within_one_frame_and_one_tick(library, scenario):
    runtime, events = make_runtime(library, f"sim:{scenario}")
    runtime.run()
    metrics = BehaviorMetrics()
    for event in events:
        metrics.on_event(event)
    report = metrics.report()
    frame, tick = 1.0 / runtime.source.frame_rate, 1.0 / runtime.config.control_rate
    assert report.latency.reaction.count > 0
    assert report.latency.reaction.median <= frame + tick + 1e-9
    assert not [e for e in events if isinstance(e, WarningEvent)], "no command ever needed clamping"


def within_limits(library, events) -> None:
    robot = library.robot
    positions = np.array([e.positions for e in events if isinstance(e, JointsEvent)])
    assert np.all(positions >= robot.lower - 1e-9) and np.all(positions <= robot.upper + 1e-9)
    velocity = np.diff(positions, axis=0) * 100.0
    limits = np.array([j.max_velocity for j in robot.joints])
    assert np.all(np.abs(velocity) <= limits * 1.01)


def test_a_gap_in_the_frames_sends_the_robot_to_rest_and_back(library, tmp_path: Path):
    scenario = tmp_path / "gap.yaml"
    scenario.write_text(
        "name: gap\ndescription: the camera drops out for three seconds\ngaps: [{start: 5, end: 8}]\n"
        "visitors:\n  - id: dan\n    timeline:\n      - {at: 0.5, do: enter, side: left, distance: 1.2, duration: 2}\n"
        "      - {at: 3, do: wave, hand: right, duration: 8}\n      - {at: 12, do: leave, side: right, duration: 2}\n"
    )
    runtime, events = make_runtime(library, f"sim:{scenario}")
    runtime.run()
    watchdog = [e for e in events if isinstance(e, WatchdogEvent)]
    assert [w.status for w in watchdog[:2]] == ["lost", "resumed"]
    lost, resumed = watchdog[0].t, watchdog[1].t
    last_frame = max(e.t for e in events if isinstance(e, FrameEvent) and e.t < lost)
    assert (
        last_frame + runtime.config.watchdog_timeout
        < lost
        <= last_frame + runtime.config.watchdog_timeout + 0.02
    )
    assert 8.0 <= resumed <= 8.1
    at_rest = [e for e in events if isinstance(e, JointsEvent) and lost + 2.5 <= e.t < resumed]
    assert at_rest, "the robot holds its rest pose until frames come back"
    for event in at_rest:
        np.testing.assert_allclose(event.positions, library.robot.rest_pose, atol=1e-6)
    within_limits(library, events)


def test_a_replay_that_stops_ends_at_rest(library, tmp_path: Path, shared_data: Path):
    clip = shared_data / "mocap" / "bandai_namco" / "dataset-1_bye_normal_001.bvh"
    runtime, events = make_runtime(library, f"replay:{clip}")
    end = runtime.run()
    assert runtime.source.duration is not None and end > runtime.source.duration
    assert [e.status for e in events if isinstance(e, WatchdogEvent)] == ["lost"]
    last = [e for e in events if isinstance(e, JointsEvent)][-1]
    np.testing.assert_allclose(last.positions, library.robot.rest_pose, atol=1e-6)
    within_limits(library, events)


def test_stop_goes_to_rest_within_limits(library):
    runtime, events = make_runtime(library, "sim:crowd")

    class StopAt:
        def on_event(self, event):
            if event.t >= 6.0:
                runtime.stop()

    runtime.bus.subscribe(StopAt())
    end = runtime.run()
    assert 6.0 <= end < 10.0
    last = [e for e in events if isinstance(e, JointsEvent)][-1]
    np.testing.assert_allclose(last.positions, library.robot.rest_pose, atol=1e-6)
    within_limits(library, events)


def test_log_reads_back(library, tmp_path: Path):
    runtime, events = make_runtime(library, "sim:greeting")
    log = EventLog(tmp_path / "log.jsonl", joint_rate=0)
    runtime.bus.subscribe(log)
    runtime.run(seconds=5.0)
    log.close()
    logged = list(read_event_log(tmp_path / "log.jsonl"))
    assert logged == [e for e in events if not isinstance(e, JointsEvent)]
