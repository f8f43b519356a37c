"""The real demo in a real browser: `masquerade demo` started as a user starts it, seen in headless Chromium.

The command runs as a subprocess of the installed CLI on the shipped café scene. The test opens the
URL it prints, waits until the scene is drawn and reads the screenshots' pixels: the default robot
(the colours of its URDF materials) and a visitor (the viewer's person colours) are in the first
view, and, seen from close up, the robot's screen shows the face the panel names (recognised among
the vocabulary's drawn faces) as the café's visitors make the persona change faces. Ctrl-C then stops it cleanly (exit 0),
and a short demo ends by itself after `--seconds`, exit 0.
"""

from __future__ import annotations

import os
import re
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import yourdfpy
from browser_helpers import (
    close_up,
    face_signature,
    ink,
    scene_shot,
    screen_seen_whole,
    screen_strokes,
    wait_for,
)
from PIL import Image
from playwright.sync_api import Locator, Page

from masquerade.actions.faces import face_shape
from masquerade.actions.robot import load_robot
from masquerade.viewer.face import HEIGHT, WIDTH, face_image
from masquerade.viewer.model import PALETTE
from masquerade.viewer.screen import find_screen
from masquerade.vocabulary import default_vocabulary

pytestmark = pytest.mark.slow

# This persona turns from its book (reading_book) to nod at the café's visitors (nod_head) and back,
# holding each face 4-18 s: long enough for a software-rendered browser to be seen drawing it.
# `--seconds` counts the simulated clock; the browser test stops the demo with Ctrl-C before its end.
PERSONA, SECONDS, SPEED = "introverted-cooperative", 600, 1.0
START_TIMEOUT = 60.0
# The café loops every 120 s, and the book holds long enough to be read in three stretches of it
# (58-70, 89-94 and 112-120 s): a slow browser that starts reading the screen late in one loop has the
# next two (with 90 and then 150 s, a loaded CI machine saw only nods).
FACES_TIMEOUT = 240.0
# How far (mean stroke difference, 0-1) a screen seen clearly is from the face it shows.
CLEAR = 0.075
SAMPLES = 3  # screenshots read per face the panel names
URL = re.compile(r"live view is at (http://\S+)")
# Chromium's notice that WebGL runs in software covers the top left of the scene in CI.
HIDE_NOTICES = ".mantine-Notifications-root { display: none !important; }"
# The faces are read in a quarter of the pixels, with the panel over them hidden (its text is still read):
# software WebGL draws that 3-4 times faster. Beside four busy processes on 2 cores, a shot and the two
# reads of the panel took 3-6 s at 1280x800 and 1-2 s at 640x400: too few shots, at the full size, to
# catch a face held for 5-12 s.
CLOSE_UP_VIEWPORT = {"width": 640, "height": 400}
CLOSE_UP_DISTANCE = 0.4
HIDDEN = "data-hidden-by-test"
HIDE_PANEL = f"""label => {{
    let panel = label;
    for (let node = label; node; node = node.parentElement)
        if (node.classList.contains("mantine-Paper-root")) panel = node;
    panel.setAttribute("{HIDDEN}", "");
}}"""


@dataclass(frozen=True, slots=True)
class Robot:
    """What the test knows of the default robot from its URDF: material colours and the screen's place."""

    colours: tuple[np.ndarray, ...]
    screen: tuple[float, float, float]


@pytest.fixture(scope="module")
def robot() -> Robot:
    urdf = yourdfpy.URDF.load(str(load_robot("default").urdf_path), build_scene_graph=True, load_meshes=False)
    screen = find_screen(urdf)
    assert screen is not None
    x, y, z = (urdf.get_transform(screen.link) @ screen.pose)[:3, 3]
    colours = tuple(
        np.asarray(m.color.rgba[:3], dtype=float) * 255 for m in urdf.robot.materials if m.color is not None
    )
    return Robot(colours, (float(x), float(y), float(z)))


@dataclass
class Demo:
    process: subprocess.Popen[bytes]
    url: str
    output: Path


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.fixture
def demo(tmp_path: Path) -> Iterator[Demo]:
    with running_demo(tmp_path, SECONDS, SPEED) as started:
        yield started


@contextmanager
def running_demo(tmp_path: Path, seconds: float, speed: float) -> Iterator[Demo]:
    """`masquerade demo` running until its URL is printed, killed at the end if it still runs."""
    # The installed console script, as a user runs it (it sits next to the interpreter in a venv).
    command = [str(Path(sys.executable).with_name("masquerade")), "demo", "--persona", PERSONA]
    command += ["--seconds", str(seconds), "--speed", str(speed), "--port", str(free_port())]
    output = tmp_path / "demo.out"
    with output.open("wb") as out:
        process = subprocess.Popen(
            command, stdout=out, stderr=subprocess.STDOUT, env={**os.environ, "NO_COLOR": "1"}
        )
    try:
        deadline = time.monotonic() + START_TIMEOUT
        while not (found := URL.search(output.read_text(errors="replace"))):
            assert process.poll() is None, f"the demo stopped before serving:\n{output.read_text()}"
            assert time.monotonic() < deadline, f"the demo printed no URL in {START_TIMEOUT} s"
            time.sleep(0.2)
        yield Demo(process, found.group(1), output)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()


def _chromaticity(rgb: np.ndarray) -> np.ndarray:
    rgb = rgb.astype(float)
    return rgb / (rgb.sum(axis=-1, keepdims=True) + 1e-6)


def robot_pixels(rgb: np.ndarray, robot: Robot) -> int:
    """Pixels of the robot's materials, lit or shaded: their hue, never the grey of the floor and grid."""
    tinted = rgb.max(axis=-1).astype(int) - rgb.min(axis=-1) >= 5  # the materials' blue tint
    found = np.zeros(rgb.shape[:2], dtype=bool)
    for colour in robot.colours:
        close = np.abs(_chromaticity(rgb) - colour / colour.sum()).max(axis=-1) < 0.006
        found |= close & tinted & (rgb.max(axis=-1) > 60)
    return int(found.sum())


def person_pixels(rgb: np.ndarray) -> int:
    """Pixels of any person's colour: the hue of one of the viewer's palette, strongly saturated."""
    hsv = np.asarray(Image.fromarray(rgb).convert("HSV")).astype(int)
    found = np.zeros(rgb.shape[:2], dtype=bool)
    for colour in PALETTE:
        hue, saturation, _ = np.asarray(Image.new("RGB", (1, 1), colour).convert("HSV")).astype(int)[0, 0]
        distance = np.abs(hsv[..., 0] - hue)
        distance = np.minimum(distance, 256 - distance)
        found |= (distance < 8) & (hsv[..., 1] > 0.6 * saturation) & (hsv[..., 2] > 60)
    return int(found.sum())


def recognise(shot: np.ndarray, templates: dict[str, np.ndarray]) -> tuple[str, float] | None:
    """The vocabulary face the robot's screen shows most like, and how far from it (0 = the same)."""
    signature = face_signature(screen_strokes(shot))
    if signature is None:
        return None
    return min(
        ((name, float(np.abs(signature - t).mean())) for name, t in templates.items()), key=lambda x: x[1]
    )


def face_text(page: Page) -> Locator:
    """The panel's `face: NAME EMOJI`."""
    return page.get_by_text(re.compile(r"^face: ")).first


def face_label(page: Page) -> str:
    """The face the panel names (read from the page, whether the panel is shown or not)."""
    return str(face_text(page).text_content()).split()[1]


def test_the_demo_shows_the_robot_a_visitor_and_changing_faces_then_ends(
    page: Page, demo: Demo, robot: Robot, tmp_path: Path
) -> None:
    page.goto(demo.url)
    page.add_style_tag(content=HIDE_NOTICES)
    scene = wait_for(
        page,
        tmp_path / "scene.png",
        lambda shot: robot_pixels(shot, robot) > 1500 and person_pixels(shot) > 1000,
    )
    assert robot_pixels(scene, robot) > 1500, "the robot is not in the first view (see scene.png)"
    assert person_pixels(scene) > 1000, "no visitor in the first view (see scene.png)"

    # From close up, which face the robot's screen shows, each time the panel names a face before and
    # after the screenshot and the screen is seen whole and face on (no arm in front, not turned away,
    # not out of frame): a state the test checks in the shot itself, however slow the machine.
    templates = {}
    for name in default_vocabulary().face_names:
        template = face_signature(ink(face_image(face_shape(name))))
        assert template is not None
        templates[name] = template
    page.set_viewport_size(CLOSE_UP_VIEWPORT)
    page.goto(close_up(demo.url, robot.screen, CLOSE_UP_DISTANCE))
    page.add_style_tag(content=HIDE_NOTICES + f"[{HIDDEN}] {{ display: none !important; }}")
    face_text(page).evaluate(HIDE_PANEL)  # the outermost paper round the face's name: the panel
    recognised: dict[str, list[str]] = {}
    deadline = time.monotonic() + FACES_TIMEOUT
    shots = seen_whole = 0
    while len(recognised) < 2:
        assert time.monotonic() < deadline, (
            f"faces recognised on the screen: {recognised}, in {shots} shots ({seen_whole} with the screen"
            " seen whole; see face-*.png)"
        )
        named = face_label(page)
        if len(recognised.get(named, ())) >= SAMPLES:  # wait for the next face: the panel is cheap to read
            time.sleep(0.2)
            continue
        time.sleep(0.4)  # the blend ends and the browser draws it
        shot = scene_shot(page, tmp_path / f"face-{shots}.png")
        shots += 1
        if not screen_seen_whole(shot, WIDTH / HEIGHT):
            continue
        seen_whole += 1
        found = recognise(shot, templates)
        if found is not None and found[1] < CLEAR and face_label(page) == named:
            recognised.setdefault(named, []).append(found[0])
    for named, faces in recognised.items():
        assert faces.count(named) > len(faces) / 2, f"the panel named {named}, the screen showed {faces}"

    demo.process.send_signal(signal.SIGINT)
    assert_clean_exit(demo, timeout=30.0, status=128 + signal.SIGINT)


def test_the_demo_ends_by_itself_after_its_seconds(tmp_path: Path) -> None:
    seconds, speed = 6.0, 3.0
    with running_demo(tmp_path, seconds, speed) as demo:
        assert_clean_exit(demo, timeout=seconds / speed + 30.0)


def assert_clean_exit(demo: Demo, timeout: float, status: int = 0) -> None:
    demo.process.wait(timeout=timeout)
    output = demo.output.read_text(errors="replace")
    assert demo.process.returncode == status, output
    assert "Traceback" not in output, output
