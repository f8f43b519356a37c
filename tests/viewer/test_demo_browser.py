"""The real demo in a real browser: `masquerade demo` started as a user starts it, seen in headless Chromium.

The command runs as a subprocess of the installed CLI on the shipped café scene. The test opens the
URL it prints, waits until the scene is drawn and reads the screenshots' pixels: the default robot
(the colours of its URDF materials) and a visitor (the viewer's person colours) are in the first
view, and, seen from close up, the robot's screen shows a different picture for each face the panel
names as the café's visitors make the persona change faces. Ctrl-C then stops it cleanly (exit 0),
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
from browser_helpers import DRAW_TIMEOUT, close_up, face_strokes, scene_shot, screen_box, wait_for
from PIL import Image
from playwright.sync_api import Page

from masquerade.actions.robot import load_robot
from masquerade.viewer.model import PALETTE
from masquerade.viewer.viser_view import find_screen

pytestmark = pytest.mark.slow

# This persona turns from its book (reading_book) to nod at the café's visitors (nod_head) and back,
# holding each face 4-18 s: long enough for a software-rendered browser to be seen drawing it.
# `--seconds` counts the simulated clock; the browser test stops the demo with Ctrl-C before its end.
PERSONA, SECONDS, SPEED = "introverted-cooperative", 600, 1.0
START_TIMEOUT = 60.0
URL = re.compile(r"live view is at (http://\S+)")
# Chromium's notice that WebGL runs in software covers the top left of the scene in CI.
HIDE_NOTICES = ".mantine-Notifications-root { display: none !important; }"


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
        process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, env={**os.environ, "NO_COLOR": "1"})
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


def face_picture(shot: np.ndarray) -> np.ndarray | None:
    """The face's strokes on the robot's screen, resampled to 48 × 36 so a turned head compares alike."""
    box = screen_box(shot)
    if box is None or face_strokes(shot, box).sum() < 30:
        return None
    strokes = Image.fromarray(face_strokes(shot, box).astype(np.uint8) * 255).resize((48, 36), Image.BILINEAR)
    return np.asarray(strokes) > 127


def face_label(page: Page) -> str:
    return page.get_by_text(re.compile(r"^face: ")).first.inner_text()


def test_the_demo_shows_the_robot_a_visitor_and_changing_faces_then_ends(
    page: Page, demo: Demo, robot: Robot, tmp_path: Path
) -> None:
    page.goto(demo.url)
    page.add_style_tag(content=HIDE_NOTICES)
    scene = wait_for(
        page, tmp_path / "scene.png", lambda shot: robot_pixels(shot, robot) > 1500 and person_pixels(shot) > 1000
    )
    assert robot_pixels(scene, robot) > 1500, "the robot is not in the first view (see scene.png)"
    assert person_pixels(scene) > 1000, "no visitor in the first view (see scene.png)"

    # From close up, a picture of the robot's screen for each face the panel names at the time.
    page.goto(close_up(demo.url, robot.screen))
    page.add_style_tag(content=HIDE_NOTICES)
    pictures: dict[str, list[np.ndarray]] = {}
    deadline = time.monotonic() + DRAW_TIMEOUT
    while len(pictures) < 2 or max(map(len, pictures.values())) < 2:
        assert time.monotonic() < deadline, f"faces seen on the screen: {sorted(pictures)} (see face-*.png)"
        before = face_label(page)
        time.sleep(0.4)  # the blend ends and the browser draws it
        shot = scene_shot(page, tmp_path / f"face-{sum(map(len, pictures.values()))}.png")
        picture = face_picture(shot)
        if picture is not None and face_label(page) == before:
            pictures.setdefault(before, []).append(picture)
    (one, a), (other, b) = sorted(pictures.items(), key=lambda item: -len(item[1]))[:2]
    different = min((x ^ y).mean() for x in a for y in b)
    alike = (a[0] ^ a[1]).mean()
    assert different > 0.03, f"{one!r} and {other!r} look the same on the robot's screen ({different:.3f})"
    assert alike < different, f"one face drawn differently ({alike:.3f}) than two faces ({different:.3f})"

    demo.process.send_signal(signal.SIGINT)
    assert_clean_exit(demo, timeout=30.0)


def test_the_demo_ends_by_itself_after_its_seconds(tmp_path: Path) -> None:
    seconds, speed = 6.0, 3.0
    with running_demo(tmp_path, seconds, speed) as demo:
        assert_clean_exit(demo, timeout=seconds / speed + 30.0)


def assert_clean_exit(demo: Demo, timeout: float) -> None:
    demo.process.wait(timeout=timeout)
    output = demo.output.read_text(errors="replace")
    assert demo.process.returncode == 0, output
    assert "Traceback" not in output, output
