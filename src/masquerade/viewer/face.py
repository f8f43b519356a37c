"""The robot's face as pixels for its screen: the drawn face of `masquerade.actions.faces`, rasterised.

The faces themselves (their shapes, how they blend, their SVG) live in `actions/faces.py`, the one
source for every screen. This module only turns that SVG into the RGBA picture viser shows on the
robot's face screen and in the panel, with resvg (a Rust SVG renderer shipped as a self-contained
wheel: no cairo or other system library), so the browser shows exactly the face a driver's screen
would.
"""

from __future__ import annotations

import io
from functools import lru_cache

import numpy as np
import resvg_py
from PIL import Image, ImageColor

from masquerade.actions.face_svg import SCREEN, draw_face
from masquerade.actions.faces import FaceShape

WIDTH, HEIGHT = 160, 120
"""The picture's size in pixels: the 4:3 of a small face screen; the square face sits in its middle."""
BACKGROUND = (*ImageColor.getrgb(SCREEN), 255)


def face_image(shape: FaceShape) -> np.ndarray:
    """The picture (HEIGHT×WIDTH×4 RGBA, uint8) of a face shape, e.g. `faces.face_shape("smile")`."""
    return _face_image(shape).copy()


@lru_cache(maxsize=256)
def _face_image(shape: FaceShape) -> np.ndarray:
    png = resvg_py.svg_to_bytes(
        svg_string=draw_face(shape), height=HEIGHT, background=SCREEN, skip_system_fonts=True
    )
    face = Image.open(io.BytesIO(bytes(png))).convert("RGBA")
    picture = Image.new("RGBA", (WIDTH, HEIGHT), BACKGROUND)
    picture.paste(face, ((WIDTH - face.width) // 2, (HEIGHT - face.height) // 2))
    return np.asarray(picture, dtype=np.uint8)
