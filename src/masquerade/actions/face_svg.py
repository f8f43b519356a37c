"""The drawn face: a face shape as a standalone SVG document.

The SVG needs no fonts or images, so any browser or screen that renders SVG shows the same face.
"""

from __future__ import annotations

import zlib
from xml.sax.saxutils import escape

from masquerade.actions.faces import FaceShape, face_shape

SCREEN_SIZE = 200
INK = "#e8f4ff"
SCREEN = "#101820"
TONGUE = "#ff6f8f"
TEAR = "#5ab8ff"
BLUSH = "#ff7a9a"


def face_svg(face: str, previous: str | None = None, blend: float = 1.0) -> str:
    """The drawn face as a standalone SVG document, `blend` of the way from `previous` to `face`."""
    return draw_face(face_shape(face, previous, blend), title=face)


def _n(value: float) -> str:
    return f"{value:.2f}".rstrip("0").rstrip(".")


def _eye(cx: float, cy: float, shape: FaceShape, side: str) -> str:
    """An eye between two lid curves, its pupil clipped to the eye so it hides as the lids close."""
    r = 14.0 * shape.eye_size
    # Cubic lids whose control points lie 4/3 r from the corners' line draw a round eye at 1.
    top = cy - 4.0 / 3.0 * r * shape.eye_top
    bottom = cy + 4.0 / 3.0 * r * shape.eye_bottom
    outline = (
        f"M {_n(cx - r)} {_n(cy)} C {_n(cx - r)} {_n(top)} {_n(cx + r)} {_n(top)} {_n(cx + r)} {_n(cy)} "
        f"C {_n(cx + r)} {_n(bottom)} {_n(cx - r)} {_n(bottom)} {_n(cx - r)} {_n(cy)} Z"
    )
    pupil_r = 0.45 * r
    px = cx + shape.gaze_x * 0.45 * r
    py = cy + shape.gaze_y * 0.45 * r
    # The clip id names the outline, so several faces inlined in one HTML page never share an id.
    clip = f"eye-{side}-{zlib.crc32(outline.encode()):08x}"
    return (
        f'<clipPath id="{clip}"><path d="{outline}"/></clipPath>'
        f'<path d="{outline}" fill="{INK}" stroke="{INK}" stroke-width="4" stroke-linejoin="round"/>'
        f'<circle cx="{_n(px)}" cy="{_n(py)}" r="{_n(pupil_r)}" fill="{SCREEN}" clip-path="url(#{clip})"/>'
    )


def _brow(cx: float, cy: float, shape: FaceShape, side: float) -> str:
    """A brow above the eye at `cx`; `side` is -1 for the left brow (screen left), +1 for the right."""
    y = cy - 30.0 - shape.brow_raise + side * 5.0 * shape.brow_skew
    inner_x, outer_x = cx - side * 14.0, cx + side * 14.0
    inner_y = y - 7.0 * shape.brow_tilt
    outer_y = y + 3.0 * shape.brow_tilt
    return (
        f'<line x1="{_n(inner_x)}" y1="{_n(inner_y)}" x2="{_n(outer_x)}" y2="{_n(outer_y)}" '
        f'stroke="{INK}" stroke-width="5" stroke-linecap="round"/>'
    )


def _mouth(shape: FaceShape) -> str:
    """Two quadratic lips between the corners; closed lips draw as one curved line."""
    cy = 140.0
    w = shape.mouth_width
    lift = 12.0 * shape.smile
    left_y = cy - lift + 8.0 * shape.mouth_skew
    right_y = cy - lift - 8.0 * shape.mouth_skew
    upper = cy + lift - 14.0 * shape.mouth_open
    lower = cy + lift + 26.0 * shape.mouth_open
    outline = (
        f"M {_n(100 - w)} {_n(left_y)} Q 100 {_n(upper)} {_n(100 + w)} {_n(right_y)} "
        f"Q 100 {_n(lower)} {_n(100 - w)} {_n(left_y)} Z"
    )
    lip_middle = 0.25 * (left_y + right_y) + 0.5 * lower
    tongue = ""
    if shape.tongue > 0.0:
        tongue = (
            f'<ellipse cx="106" cy="{_n(lip_middle + 6.0 * shape.tongue)}" rx="{_n(10.0 * shape.tongue)}" '
            f'ry="{_n(11.0 * shape.tongue)}" fill="{TONGUE}" stroke="{INK}" stroke-width="2" '
            f'opacity="{_n(min(shape.tongue, 1.0))}"/>'
        )
    lips = f'<path d="{outline}" fill="{SCREEN}" stroke="{INK}" stroke-width="5" stroke-linejoin="round"/>'
    return tongue + lips


def _tear(cx: float, cy: float, shape: FaceShape) -> str:
    top = cy + 18.0 + 10.0 * shape.tears
    return (
        f'<path d="M {_n(cx)} {_n(top)} Q {_n(cx + 7)} {_n(top + 12)} {_n(cx)} {_n(top + 16)} '
        f'Q {_n(cx - 7)} {_n(top + 12)} {_n(cx)} {_n(top)} Z" fill="{TEAR}" '
        f'opacity="{_n(min(shape.tears, 1.0))}"/>'
    )


def draw_face(shape: FaceShape, title: str = "face") -> str:
    """The SVG document of a face shape (200 × 200 user units, scales to any screen)."""
    eye_y, left_x, right_x = 85.0, 62.0, 138.0
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {SCREEN_SIZE} {SCREEN_SIZE}" '
        f'width="{SCREEN_SIZE}" height="{SCREEN_SIZE}">',
        f"<title>{escape(title)}</title>",
        f'<rect width="{SCREEN_SIZE}" height="{SCREEN_SIZE}" rx="24" fill="{SCREEN}"/>',
        f'<g transform="translate(0 {_n(shape.head_drop)}) rotate({_n(shape.head_tilt)} 100 100)">',
    ]
    if shape.blush > 0.0:
        for x in (left_x - 8, right_x + 8):
            parts.append(
                f'<ellipse cx="{_n(x)}" cy="112" rx="14" ry="7" fill="{BLUSH}" '
                f'opacity="{_n(0.6 * min(shape.blush, 1.0))}"/>'
            )
    parts.append(_eye(left_x, eye_y, shape, "left"))
    parts.append(_eye(right_x, eye_y, shape, "right"))
    parts.append(_brow(left_x, eye_y, shape, -1.0))
    parts.append(_brow(right_x, eye_y, shape, 1.0))
    if shape.tears > 0.0:
        parts.append(_tear(left_x, eye_y, shape))
        parts.append(_tear(right_x, eye_y, shape))
    parts.append(_mouth(shape))
    parts.append("</g></svg>")
    return "".join(parts)
