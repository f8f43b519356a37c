"""The live view in a real browser: Debian's headless Chromium, driven by Playwright (no browser download).

The viewer gets synthetic but realistic events (the test robot, one waving person, faces changing);
the test waits until the scene is drawn and reads the screenshots' pixels: the blue robot and the
green person are on screen, and the face on the robot's screen changes when the face event comes.
"""

from __future__ import annotations

import io
import os
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from playwright.sync_api import Page, sync_playwright
from viewer_synthetic import decision, face, frame, joints, session_start

from masquerade.viewer import open_viewer
from masquerade.viewer.viser_view import ViserViewer

pytestmark = pytest.mark.slow

CHROMIUM = Path("/usr/bin/chromium")
# WebGL in headless Chromium without a GPU: ANGLE on SwiftShader, the software renderer Chromium ships.
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
VIEWPORT = {"width": 1280, "height": 800}
SCENE_WIDTH = 860  # left of the floating control panel
DRAW_TIMEOUT = 90.0


def robot_pixels(rgb: np.ndarray) -> int:
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return int(((b > 140) & (b - r > 70) & (b - g > 40)).sum())


def person_pixels(rgb: np.ndarray) -> int:
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return int(((g > 140) & (g - r > 50) & (g - b > 50)).sum())


def screen_box(rgb: np.ndarray) -> tuple[slice, slice] | None:
    """Where the robot's face screen is: the bounding box of its dark navy background."""
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    ys, xs = np.nonzero((r < 45) & (g < 50) & (b < 80) & (b > r + 8))
    if len(xs) < 100:
        return None
    return slice(ys.min(), ys.max() + 1), slice(xs.min(), xs.max() + 1)


def face_strokes(rgb: np.ndarray, box: tuple[slice, slice]) -> np.ndarray:
    """The face's cyan strokes on the screen (green and blue alike, unlike the robot's blue)."""
    r, g, b = (rgb[box][..., i].astype(int) for i in range(3))
    return (g > 100) & (abs(g - b) < 60) & (g - r > 40)


def drawn(shot: np.ndarray) -> bool:
    box = screen_box(shot)
    return (
        robot_pixels(shot) > 2000
        and person_pixels(shot) > 1000
        and box is not None
        and (face_strokes(shot, box).sum() > 30)
    )


@pytest.fixture
def page(tmp_path: Path) -> Iterator[Page]:
    if not CHROMIUM.exists():
        message = f"{CHROMIUM} is missing: `apt-get install chromium` (.ci/run does it)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    with sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            str(tmp_path / "profile"),
            executable_path=str(CHROMIUM),
            headless=True,
            args=CHROMIUM_ARGS,
            viewport=VIEWPORT,
        )
        try:
            yield context.pages[0] if context.pages else context.new_page()
        finally:
            context.close()


@pytest.fixture
def viewer() -> Iterator[ViserViewer]:
    opened = open_viewer(port=0)
    assert isinstance(opened, ViserViewer)
    yield opened
    opened.close()


def scene_shot(page: Page, path: Path) -> np.ndarray:
    png = page.screenshot(path=str(path))
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))[:, :SCENE_WIDTH]


def wait_for(page: Page, path: Path, done: Callable[[np.ndarray], bool]) -> np.ndarray:
    deadline = time.monotonic() + DRAW_TIMEOUT
    while True:
        shot = scene_shot(page, path)
        if done(shot) or time.monotonic() > deadline:
            return shot
        time.sleep(0.5)


def test_robot_and_person_are_drawn_and_the_face_changes(page: Page, viewer: ViserViewer, tmp_path: Path):
    viewer.on_event(session_start())
    for i in range(90):  # three seconds of a person waving while the robot lifts its arm
        t = i / 30
        viewer.on_event(frame(t, waving=True))
        viewer.on_event(joints(t, lift=min(2.5, t)))
    viewer.on_event(decision(3.0, "read_book", "greet", "wave_hand_big", "smile"))
    viewer.on_event(face(3.0, "smile"))

    page.goto(viewer.url)
    first = wait_for(page, tmp_path / "smile.png", drawn)
    assert robot_pixels(first) > 2000, "the robot is not drawn (see smile.png)"
    assert person_pixels(first) > 1000, "the person's skeleton is not drawn (see smile.png)"
    box = screen_box(first)
    assert box is not None, "no face screen on the robot (see smile.png)"
    smiling = face_strokes(first, box)
    assert smiling.sum() > 30, "no face on the robot's screen (see smile.png)"

    viewer.on_event(decision(4.0, "greet", "grumble", "cross_arms", "angry"))
    viewer.on_event(face(4.0, "angry"))
    second = wait_for(
        page, tmp_path / "angry.png", lambda shot: (face_strokes(shot, box) ^ smiling).sum() > 30
    )
    angry = face_strokes(second, box)
    assert (angry ^ smiling).sum() > 30, "the face on the robot's screen did not change (see angry.png)"
    assert angry.sum() > 30
    assert robot_pixels(second) > 2000 and person_pixels(second) > 1000
