"""What the live view costs the runtime: it handles events on the runtime's thread."""

from __future__ import annotations

import itertools
from collections.abc import Iterator

import pytest
from viewer_synthetic import WAVING, frame, joints, session_start, standing_person

from masquerade.events import FaceEvent, FrameEvent, PersonFrame
from masquerade.viewer import open_viewer
from masquerade.viewer.viser_view import ViserViewer


@pytest.fixture
def viewer() -> Iterator[ViserViewer]:
    opened = open_viewer(port=0)
    assert isinstance(opened, ViserViewer)
    opened.on_event(session_start())
    yield opened
    opened.close()


def test_bench_one_second_of_a_three_person_scene(benchmark, viewer: ViserViewer) -> None:
    """30 frames of three people and 100 joint commands: one second of a live runtime."""
    crowd = [
        PersonFrame(str(i), standing_person(x=1.5 + i, y=0.5 * i), WAVING, 0.5, 0.4, 0.0) for i in (1, 2)
    ]
    seconds = itertools.count()

    def one_second() -> None:
        start = 2.0 * next(seconds)  # time runs on, so the throttle sees fresh seconds
        for k in range(100):
            t = start + k / 100
            viewer.on_event(joints(t, lift=k / 100))
            if k % 3 == 0:
                people = (*frame(t, waving=True).people, *crowd)
                viewer.on_event(FrameEvent(t, people, person_of_interest="7"))

    benchmark(one_second)
    assert set(viewer.people) == {"7", "1", "2"}


def test_bench_a_face_change_blended_over_its_frames(benchmark, viewer: ViserViewer) -> None:
    """A face change and the 30 Hz frames of its blend: each picture rasterised anew (fresh times)."""
    seconds = itertools.count()

    def change_face() -> None:
        i = next(seconds)
        start = 1.0 + 1.01 * i  # blend weights never repeat, so no picture comes from the cache
        face = ("smile", "angry")[i % 2]
        viewer.on_event(FaceEvent(start, face, ""))
        for k in range(1, 11):
            viewer.on_event(frame(start + k / 30, waving=False))

    benchmark(change_face)
    assert viewer.face_panel.label.startswith("face: ")
