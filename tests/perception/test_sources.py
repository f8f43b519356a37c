from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from masquerade.io import InputError
from masquerade.perception.engine import Perception
from masquerade.perception.formats.jsonl import read_recording, write_recording
from masquerade.perception.sources import PoseSource, open_source
from masquerade.perception.sources.scenario import Scenario, SimSource, shipped_scenarios


def drain(source: PoseSource, step: float | None = None) -> list:
    frames, t = [], 0.0
    step = step or 1.0 / source.frame_rate
    assert source.duration is not None
    while t < source.duration:
        frame = source.read(t)
        if frame is not None:
            frames.append(frame)
        t += step
    return frames


def test_every_shipped_scenario_loads_and_runs() -> None:
    assert {"greeting", "two_people", "crowd", "shy_visitor", "cafe"} <= set(shipped_scenarios())
    for name in shipped_scenarios():
        source = open_source(f"sim:{name}")
        assert isinstance(source, PoseSource)
        assert drain(source, step=0.25)


def test_cafe_lasts_two_minutes_with_several_people_at_once() -> None:
    source = open_source("sim:cafe")
    assert source.duration == pytest.approx(120, abs=10)
    frames = drain(source, step=0.5)
    assert max(len(f.skeletons) for f in frames) >= 3


def test_greeting_reads_as_approach_then_a_wave_then_leave() -> None:
    perception = Perception()
    seen = set()
    for frame in drain(open_source("sim:greeting")):
        for guest in perception.update(frame):
            seen.add((guest.observation.get("hand_velocity"), guest.observation.get("approaching")))
    assert (
        ("waving", "static") in seen
        and ("not_waving", "approach") in seen
        and ("not_waving", "leave") in seen
    )


def test_shy_visitor_leaves_the_room_empty_for_a_minute() -> None:
    frames = drain(open_source("sim:shy_visitor"), step=1.0)
    assert all(not f.skeletons for f in frames if f.t < 59.5)
    assert any(f.skeletons for f in frames if f.t > 61)


def test_gaps_give_no_frames_and_frames_do_not_depend_on_the_stepping() -> None:
    source = open_source("sim:crowd")
    assert all(source.read(t) is None for t in np.arange(9.0, 9.49, 1 / 30))
    a = SimSource(source.scenario).frame(123)
    b = SimSource(source.scenario).frame(123)
    assert a == b
    assert all(s.id is None for s in a.skeletons)  # the crowd tests id-less tracking


def test_injected_generator_changes_the_noise_reproducibly() -> None:
    scenario = open_source("sim:greeting").scenario
    one = SimSource(scenario, np.random.default_rng(1)).frame(100)
    two = SimSource(scenario, np.random.default_rng(1)).frame(100)
    other = SimSource(scenario, np.random.default_rng(2)).frame(100)
    assert one == two and one != other


def test_bad_scenario_names_the_field(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("name: bad\nvisitors:\n  - timeline:\n      - {at: 0, do: wave, hand: middle}\n")
    with pytest.raises(InputError, match=r"bad.yaml: visitors.0.timeline.0.wave.hand"):
        open_source(f"sim:{path}")
    with pytest.raises(InputError, match="unknown pose source"):
        open_source("nowhere:0")
    assert Scenario.model_json_schema()["title"] == "Scenario"


def test_recording_round_trip_and_replay(tmp_path: Path) -> None:
    frames = drain(open_source("sim:two_people"), step=0.5)
    path = tmp_path / "visit.jsonl"
    write_recording(path, frames)
    again = read_recording(path)
    assert [f.t for f in again] == pytest.approx([f.t for f in frames])
    assert again[10].skeletons[0].keypoints["nose"] == pytest.approx(
        frames[10].skeletons[0].keypoints["nose"], abs=1e-6
    )
    replay = open_source(f"replay:{path}")
    assert replay.read(0.0) is not None and replay.read(0.0) is None  # nothing new at the same time
    assert replay.read(1e9) is not None and replay.read(1e9 + 1) is None


def test_bad_recording_line_is_named(tmp_path: Path) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_text('{"t": 0, "people": []}\n{"t": 1, "people": [{"keypoints": {"nose": [1, 2]}}]}\n')
    with pytest.raises(InputError, match=r"bad.jsonl:2: people\[0\].keypoints.nose"):
        read_recording(path)


def test_nan_in_a_recording_is_dropped(tmp_path: Path) -> None:
    path = tmp_path / "nan.jsonl"
    path.write_text(
        '{"t": 0, "people": [{"id": "1", "keypoints": {"nose": [NaN, 0, 1], "neck": [1, 0, 1.4]}}]}\n'
    )
    (frame,) = read_recording(path)
    assert dict(frame.skeletons[0].keypoints) == {"neck": (1.0, 0.0, 1.4)}


@pytest.mark.parametrize(
    ("spec", "module", "advice"),
    [
        ("camera:0", "cv2", "masquerade[camera]"),
        ("realsense", "pyrealsense2", "masquerade[realsense]"),
        ("zed", "pyzed", "ZED SDK"),
    ],
)
def test_hardware_sources_say_what_to_install(
    monkeypatch: pytest.MonkeyPatch, spec: str, module: str, advice: str
) -> None:
    import sys

    monkeypatch.setitem(sys.modules, module, None)  # as if not installed
    if module == "pyzed":
        monkeypatch.setitem(sys.modules, "pyzed.sl", None)
    with pytest.raises(InputError, match=re.escape(advice)):
        open_source(spec)


def test_a_faster_control_clock_gets_every_frame_once() -> None:
    # The runtime reads at control-rate ticks (t = tick / 100) whenever a frame period has passed.
    source = open_source("sim:greeting")
    frames, next_frame_t = [], 0.0
    for tick in range(1000):
        t = tick / 100
        if t >= next_frame_t - 1e-9:
            next_frame_t += 1 / source.frame_rate
            frame = source.read(t)
            if frame is not None:
                frames.append(frame.t)
    assert len(frames) == len(set(frames)) >= 298  # ~30 fps for 10 s, none twice


def test_overlapping_walks_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "rush.yaml"
    path.write_text(
        "name: rush\nvisitors:\n  - timeline:\n"
        "      - {at: 0, do: enter, duration: 3}\n      - {at: 2, do: walk_to, distance: 1}\n"
    )
    with pytest.raises(InputError, match="starts before the walk before it ends"):
        open_source(f"sim:{path}")
