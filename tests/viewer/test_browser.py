"""The live view in a real browser: Debian's headless Chromium, driven by Playwright (no browser download).

The viewer gets synthetic but realistic events (the test robot, one waving person, faces changing);
the test waits until the scene is drawn and reads the screenshots' pixels: the blue robot and the
green person are on screen and, seen from close up, the face on the robot's screen changes when the
face event comes.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from browser_helpers import close_up, face_strokes, screen_box, wait_for
from playwright.sync_api import Page
from viewer_synthetic import decision, face, frame, joints, session_start

from masquerade.actions.faces import BLEND_SECONDS
from masquerade.viewer import open_viewer
from masquerade.viewer.viser_view import ViserViewer

pytestmark = pytest.mark.slow


def robot_pixels(rgb: np.ndarray) -> int:
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return int(((b > 140) & (b - r > 70) & (b - g > 40)).sum())


def person_pixels(rgb: np.ndarray) -> int:
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return int(((g > 140) & (g - r > 50) & (g - b > 50)).sum())


@pytest.fixture
def viewer() -> Iterator[ViserViewer]:
    opened = open_viewer(port=0)
    assert isinstance(opened, ViserViewer)
    yield opened
    opened.close()


def robot_and_person(shot: np.ndarray) -> bool:
    return robot_pixels(shot) > 2000 and person_pixels(shot) > 1000


def face_on_screen(shot: np.ndarray) -> bool:
    box = screen_box(shot)
    return box is not None and face_strokes(shot, box).sum() > 30


def test_robot_and_person_are_drawn_and_the_face_changes(page: Page, viewer: ViserViewer, tmp_path: Path):
    viewer.on_event(session_start())
    for i in range(90):  # three seconds of a person waving while the robot lifts its arm
        t = i / 30
        viewer.on_event(frame(t, waving=True))
        viewer.on_event(joints(t, lift=min(2.5, t)))
    viewer.on_event(decision(3.0, "read_book", "greet", "wave_hand_big", "smile"))
    viewer.on_event(face(3.0, "smile"))

    page.goto(viewer.url)
    scene = wait_for(page, tmp_path / "scene.png", robot_and_person)
    assert robot_pixels(scene) > 2000, "the robot is not drawn (see scene.png)"
    assert person_pixels(scene) > 1000, "the person's skeleton is not drawn (see scene.png)"

    page.goto(close_up(viewer.url, tuple(viewer.face_screen.position)))
    first = wait_for(page, tmp_path / "smile.png", face_on_screen)
    box = screen_box(first)
    assert box is not None, "no face screen on the robot (see smile.png)"
    smiling = face_strokes(first, box)
    assert smiling.sum() > 30, "no face on the robot's screen (see smile.png)"

    viewer.on_event(decision(4.0, "greet", "grumble", "cross_arms", "angry"))
    viewer.on_event(face(4.0, "angry"))
    viewer.on_event(frame(4.0 + BLEND_SECONDS, waving=True))  # the blend ends on the events' clock
    second = wait_for(
        page, tmp_path / "angry.png", lambda shot: (face_strokes(shot, box) ^ smiling).sum() > 30
    )
    angry = face_strokes(second, box)
    assert (angry ^ smiling).sum() > 30, "the face on the robot's screen did not change (see angry.png)"
    assert angry.sum() > 30
