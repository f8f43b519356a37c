"""What the browser tests share: how Chromium is started and how a screenshot is read."""

from __future__ import annotations

import io
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from PIL import Image
from playwright.sync_api import Page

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


def scene_shot(page: Page, path: Path) -> np.ndarray:
    """A screenshot saved at `path`, as RGB pixels of the 3D scene left of the panel."""
    png = page.screenshot(path=str(path))
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))[:, :SCENE_WIDTH]


def wait_for(page: Page, path: Path, done: Callable[[np.ndarray], bool]) -> np.ndarray:
    """Screenshots every half second until `done` holds or DRAW_TIMEOUT passes; the last one."""
    deadline = time.monotonic() + DRAW_TIMEOUT
    while True:
        shot = scene_shot(page, path)
        if done(shot) or time.monotonic() > deadline:
            return shot
        time.sleep(0.5)


def screen_box(rgb: np.ndarray) -> tuple[slice, slice] | None:
    """Where the robot's face screen is: the bounding box of its dark navy background."""
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    ys, xs = np.nonzero((r < 45) & (g < 50) & (b < 80) & (b > r + 8))
    if len(xs) < 100:
        return None
    return slice(ys.min(), ys.max() + 1), slice(xs.min(), xs.max() + 1)


def screen_seen_whole(rgb: np.ndarray, aspect: float, tolerance: float = 0.2) -> bool:
    """The robot's screen is in the shot whole and not turned away, so its face can be read: its box
    clear of the shot's edges, filled by the screen (no arm in front), and at least as wide for its
    height as the picture (within `tolerance`: turned away, it looks narrower; a nodding head only
    looks shorter, and its face stays legible)."""
    box = screen_box(rgb)
    if box is None:
        return False
    rows, columns = box
    height, width = rows.stop - rows.start, columns.stop - columns.start
    if rows.start == 0 or columns.start == 0 or rows.stop == rgb.shape[0] or columns.stop == rgb.shape[1]:
        return False
    r, g, b = (rgb[box][..., i].astype(int) for i in range(3))
    screen = ((r < 45) & (g < 50) & (b < 80) & (b > r + 8)) | ink(rgb[box])
    return bool(screen.mean() > 0.9 and width / height > (1.0 - tolerance) * aspect)


def face_strokes(rgb: np.ndarray, box: tuple[slice, slice]) -> np.ndarray:
    """The face's strokes on the screen: the drawn face's near-white ink (lit, so a little dimmer) in the box."""
    return ink(rgb[box])


def ink(rgb: np.ndarray) -> np.ndarray:
    """Pixels of the drawn face's ink: light and nearly grey (not the pink tongue or blush, nor the sky blue)."""
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    return (r > 110) & (g > 110) & (abs(b - r) < 40)


def screen_strokes(rgb: np.ndarray) -> np.ndarray:
    """The face's ink on the robot's screen seen at any angle: ink between a row's first and last screen pixel."""
    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    dark = (r < 45) & (g < 50) & (b < 80) & (b > r + 8)
    inside = np.zeros_like(dark)
    for y in np.nonzero(dark.sum(axis=1) > 10)[0]:
        xs = np.nonzero(dark[y])[0]
        inside[y, xs.min() : xs.max() + 1] = True
    return inside & ~dark & ink(rgb)


def face_signature(strokes: np.ndarray, size: tuple[int, int] = (40, 24)) -> np.ndarray | None:
    """The strokes' bounding box resampled to `size`: the same face compares alike at any place and scale."""
    ys, xs = np.nonzero(strokes)
    if len(xs) < 30:
        return None
    crop = strokes[ys.min() : ys.max() + 1, xs.min() : xs.max() + 1].astype(np.uint8) * 255
    return np.asarray(Image.fromarray(crop).resize(size, Image.BILINEAR), dtype=float) / 255.0


def close_up(url: str, target: tuple[float, float, float], distance: float = 0.6) -> str:
    """The view's URL with a first camera `distance` m in front of (+x) and a little right of `target`.

    viser reads the first camera from the URL (world coordinates, +z up), ahead of the server's own.
    """
    x, y, z = target
    position = (x + distance, y - 0.2 * distance, z + 0.1 * distance)
    return f"{url}/?initialCameraPosition={','.join(f'{v:.3f}' for v in position)}&initialCameraLookAt={x},{y},{z}"
