"""The robot's face as a picture for its screen: the one place the viewer turns a face cue into pixels.

Each face of the vocabulary is a few strokes (eyes, brows, mouth, tears) drawn with Pillow on a dark
screen, so it reads at a glance from across the room and needs no emoji font in the browser. A face
the table does not know gets the neutral features and its name as text, so a custom vocabulary
still shows something truthful.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from PIL import Image, ImageDraw

SCREEN = (18, 24, 38, 255)
INK = (120, 230, 255, 255)
TEAR = (90, 150, 255, 255)
TONGUE = (255, 110, 140, 255)


@dataclass(frozen=True, slots=True)
class Features:
    """How each part of the face is drawn; the names are the drawing functions below."""

    eyes: str = "open"  # open | wide | closed | happy | lowered
    mouth: str = "flat"  # flat | smile | grin | frown | open | yawn | tongue | wavy
    brows: str = "none"  # none | angry | worried | tilted | raised
    tears: bool = False
    tilt: float = 0.0  # head tilt of the whole face, pixels the right side sits lower


FEATURES: dict[str, Features] = {
    "neutral": Features(),
    "smile": Features(eyes="happy", mouth="smile"),
    "cry": Features(eyes="closed", mouth="frown", brows="worried", tears=True),
    "angry": Features(mouth="frown", brows="angry"),
    "scared": Features(eyes="wide", mouth="open", brows="worried"),
    "excited": Features(eyes="wide", mouth="grin", brows="raised"),
    "reading_book": Features(eyes="lowered", mouth="flat"),
    "confused": Features(mouth="wavy", brows="tilted", tilt=6.0),
    "yes": Features(eyes="happy", mouth="smile", brows="raised"),
    "tongue_out": Features(eyes="happy", mouth="tongue"),
    "yawn": Features(eyes="closed", mouth="yawn"),
    "nod_head": Features(eyes="happy", mouth="smile", tilt=-4.0),
}

WIDTH, HEIGHT = 160, 120


def face_image(face: str) -> np.ndarray:
    """The picture (HEIGHT×WIDTH×4 RGBA, uint8) the robot's screen shows for `face`."""
    return _face_image(face).copy()


@lru_cache(maxsize=64)
def _face_image(face: str) -> np.ndarray:
    image = Image.new("RGBA", (WIDTH, HEIGHT), SCREEN)
    draw = ImageDraw.Draw(image)
    features = FEATURES.get(face, Features())
    for side in (-1, 1):
        centre = (WIDTH / 2 + side * 34, 46 + side * features.tilt / 2)
        _eye(draw, features.eyes, centre)
        _brow(draw, features.brows, centre, side)
        if features.tears:
            draw.ellipse((centre[0] - 4, centre[1] + 12, centre[0] + 4, centre[1] + 26), fill=TEAR)
    _mouth(draw, features.mouth, (WIDTH / 2, 88))
    if face not in FEATURES:
        draw.text((6, 4), face, fill=INK)
    return np.asarray(image, dtype=np.uint8)


def _eye(draw: ImageDraw.ImageDraw, kind: str, centre: tuple[float, float]) -> None:
    x, y = centre
    if kind == "open":
        draw.ellipse((x - 9, y - 11, x + 9, y + 11), fill=INK)
    elif kind == "wide":
        draw.ellipse((x - 14, y - 15, x + 14, y + 15), outline=INK, width=7)
        draw.ellipse((x - 5, y - 5, x + 5, y + 5), fill=INK)
    elif kind == "closed":
        draw.line((x - 12, y + 2, x + 12, y + 2), fill=INK, width=7)
    elif kind == "happy":
        draw.arc((x - 12, y - 8, x + 12, y + 12), start=200, end=340, fill=INK, width=8)
    elif kind == "lowered":
        draw.chord((x - 11, y - 4, x + 11, y + 14), start=0, end=180, fill=INK)


def _brow(draw: ImageDraw.ImageDraw, kind: str, centre: tuple[float, float], side: int) -> None:
    x, y = centre
    inner, outer = x - side * 12, x + side * 12
    if kind == "angry":
        draw.line((inner, y - 14, outer, y - 24), fill=INK, width=8)
    elif kind == "worried":
        draw.line((inner, y - 24, outer, y - 16), fill=INK, width=7)
    elif kind == "tilted":
        draw.line((x - 12, y - 20 - side * 4, x + 12, y - 20 + side * 4), fill=INK, width=7)
    elif kind == "raised":
        draw.arc((x - 13, y - 30, x + 13, y - 14), start=200, end=340, fill=INK, width=7)


def _mouth(draw: ImageDraw.ImageDraw, kind: str, centre: tuple[float, float]) -> None:
    x, y = centre
    if kind == "flat":
        draw.line((x - 18, y, x + 18, y), fill=INK, width=8)
    elif kind == "smile":
        draw.arc((x - 26, y - 22, x + 26, y + 10), start=20, end=160, fill=INK, width=8)
    elif kind == "grin":
        draw.chord((x - 28, y - 16, x + 28, y + 18), start=0, end=180, fill=INK)
    elif kind == "frown":
        draw.arc((x - 22, y - 2, x + 22, y + 26), start=200, end=340, fill=INK, width=8)
    elif kind == "open":
        draw.ellipse((x - 10, y - 10, x + 10, y + 14), fill=INK)
    elif kind == "yawn":
        draw.ellipse((x - 16, y - 16, x + 16, y + 18), fill=INK)
        draw.ellipse((x - 9, y - 8, x + 9, y + 10), fill=SCREEN)
    elif kind == "tongue":
        draw.line((x - 22, y - 4, x + 22, y - 4), fill=INK, width=8)
        draw.chord((x - 4, y - 10, x + 16, y + 16), start=0, end=180, fill=TONGUE)
    elif kind == "wavy":
        points = [(x - 24 + 6 * i, y + (4 if i % 2 else -4)) for i in range(9)]
        draw.line(points, fill=INK, width=7)
