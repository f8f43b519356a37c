"""Facial expressions for the robot's face screen: a Unicode emoji and a drawn face (SVG) per face.

The paper shows its faces as emojis on a screen. A drawn face is built from a few numbers (eye
opening, brows, mouth curve and opening, tears, ...), so two faces blend by interpolating those
numbers: the screen morphs from one expression to the next instead of jumping. The SVG needs no
fonts or images, so any browser or screen that renders SVG shows the same face.

Faces of a user's own vocabulary that are not drawn here fall back to a known face when their
name says which (`happy` → smile, `sleepy` → yawn, ...), else to neutral.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, fields
from xml.sax.saxutils import escape

from masquerade.actions.commands import FaceCommand

BLEND_SECONDS = 0.3
"""How long the screen takes to morph from one face to the next."""

SCREEN_SIZE = 200
INK = "#e8f4ff"
SCREEN = "#101820"
TONGUE = "#ff6f8f"
TEAR = "#5ab8ff"
BLUSH = "#ff7a9a"


@dataclass(frozen=True, slots=True)
class FaceShape:
    """The numbers a drawn face is made of (screen pixels on a 200 × 200 screen, or fractions).

    Eyelids: `eye_top` and `eye_bottom` bow the upper and lower lid away from the eye's corners
    (1 = a round eye; 0 = a straight lid; a negative `eye_bottom` lifts the lower lid into a
    happy ^ eye; `eye_top` = -`eye_bottom` closes the eye into a line). `smile` lifts the mouth
    corners (-1 frown … 1 grin), `mouth_open` opens it, `mouth_skew` tilts it. `brow_tilt` raises
    the inner ends of the brows (worried, > 0) or lowers them (angry, < 0); `brow_skew` raises the
    left brow and lowers the right (puzzled). Every field blends linearly.
    """

    eye_size: float = 1.0
    eye_top: float = 0.9
    eye_bottom: float = 0.9
    gaze_x: float = 0.0
    gaze_y: float = 0.0
    brow_raise: float = 0.0
    brow_tilt: float = 0.0
    brow_skew: float = 0.0
    mouth_width: float = 22.0
    smile: float = 0.0
    mouth_open: float = 0.0
    mouth_skew: float = 0.0
    tongue: float = 0.0
    tears: float = 0.0
    blush: float = 0.0
    head_drop: float = 0.0
    head_tilt: float = 0.0

    def blend(self, other: FaceShape, weight: float) -> FaceShape:
        """The shape `weight` of the way from this one to `other` (0 = this, 1 = other)."""
        w = min(max(weight, 0.0), 1.0)
        values = {
            f.name: (1.0 - w) * getattr(self, f.name) + w * getattr(other, f.name) for f in fields(self)
        }
        return FaceShape(**values)


@dataclass(frozen=True, slots=True)
class Face:
    """A facial expression: its vocabulary name, its emoji and the shape of its drawn face."""

    name: str
    emoji: str
    shape: FaceShape


FACES: dict[str, Face] = {
    face.name: face
    for face in (
        Face("neutral", "😐", FaceShape()),
        Face("smile", "😊", FaceShape(eye_top=0.8, eye_bottom=-0.1, mouth_width=30, smile=0.8, blush=0.4)),
        Face(
            "cry",
            "😢",
            FaceShape(
                eye_top=0.55, eye_bottom=0.4, gaze_y=0.3, brow_tilt=1.0, smile=-0.7, mouth_open=0.2, tears=1.0
            ),
        ),
        Face(
            "angry",
            "😠",
            FaceShape(eye_top=0.45, eye_bottom=0.8, brow_raise=-4, brow_tilt=-1, mouth_width=20, smile=-0.5),
        ),
        Face(
            "scared",
            "😨",
            FaceShape(
                eye_size=1.15,
                eye_top=1.3,
                eye_bottom=1.2,
                brow_raise=8,
                brow_tilt=0.8,
                mouth_width=18,
                smile=-0.3,
                mouth_open=0.9,
            ),
        ),
        Face(
            "excited",
            "🤩",
            FaceShape(
                eye_size=1.15,
                eye_top=1.2,
                eye_bottom=0.9,
                brow_raise=7,
                mouth_width=34,
                smile=1.0,
                mouth_open=0.9,
                blush=0.6,
            ),
        ),
        Face(
            "reading_book",
            "📖",
            FaceShape(eye_top=0.45, eye_bottom=0.7, gaze_y=0.9, mouth_width=14, smile=0.1, head_drop=6),
        ),
        Face(
            "confused",
            "😕",
            FaceShape(
                gaze_x=0.5, gaze_y=-0.5, brow_skew=1, smile=-0.15, mouth_skew=0.7, mouth_width=18, head_tilt=8
            ),
        ),
        Face("yes", "😌", FaceShape(eye_top=-0.4, eye_bottom=0.4, smile=0.5, mouth_width=24, head_drop=4)),
        Face(
            "tongue_out",
            "😛",
            FaceShape(eye_top=0.85, eye_bottom=0.3, mouth_width=24, smile=0.3, mouth_open=0.3, tongue=1.0),
        ),
        Face(
            "yawn",
            "🥱",
            FaceShape(eye_top=0.1, eye_bottom=0.15, brow_tilt=0.4, mouth_width=16, mouth_open=1.4),
        ),
        # U+1F642 U+200D U+2195 U+FE0F: "head shaking vertically" (Unicode 15.1); older fonts show 🙂↕.
        Face(
            "nod_head",
            "🙂\u200d\u2195\ufe0f",
            FaceShape(eye_top=0.7, eye_bottom=0.4, gaze_y=0.3, smile=0.4, mouth_width=24, head_drop=10),
        ),
    )
}

# Words in a face name of a user's own vocabulary that tell which drawn face fits it.
ALIASES: dict[str, str] = {
    "happy": "smile",
    "joy": "smile",
    "grin": "smile",
    "friendly": "smile",
    "smiling": "smile",
    "sad": "cry",
    "crying": "cry",
    "tears": "cry",
    "mad": "angry",
    "annoyed": "angry",
    "grumpy": "angry",
    "fear": "scared",
    "afraid": "scared",
    "frightened": "scared",
    "surprised": "scared",
    "shocked": "scared",
    "thrilled": "excited",
    "wow": "excited",
    "reading": "reading_book",
    "book": "reading_book",
    "focused": "reading_book",
    "puzzled": "confused",
    "thinking": "confused",
    "agree": "yes",
    "calm": "yes",
    "content": "yes",
    "tongue": "tongue_out",
    "cheeky": "tongue_out",
    "playful": "tongue_out",
    "sleepy": "yawn",
    "bored": "yawn",
    "tired": "yawn",
    "nod": "nod_head",
    "nodding": "nod_head",
}


def get_face(name: str) -> Face:
    """The face of a vocabulary name; an unknown name borrows the face its words suggest, or neutral."""
    known = FACES.get(name)
    if known is not None:
        return known
    for word in name.lower().replace("-", "_").split("_"):
        if word in FACES:
            return Face(name, FACES[word].emoji, FACES[word].shape)
        if word in ALIASES:
            return Face(name, FACES[ALIASES[word]].emoji, FACES[ALIASES[word]].shape)
    return Face(name, FACES["neutral"].emoji, FACES["neutral"].shape)


def emoji(face: str) -> str:
    return get_face(face).emoji


def face_command(t: float, face: str) -> FaceCommand:
    """What the action library sends a driver when the face changes to `face` at time t (s)."""
    return FaceCommand(t=t, face=face, emoji=get_face(face).emoji)


def blend_weight(elapsed: float, duration: float = BLEND_SECONDS) -> float:
    """Eased progress (0 → 1, smoothstep) of a face blend `elapsed` seconds after the change."""
    if duration <= 0.0:
        return 1.0
    x = min(max(elapsed / duration, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


def face_shape(face: str, previous: str | None = None, blend: float = 1.0) -> FaceShape:
    """The shape shown `blend` of the way from `previous` to `face` (blend 1 or no previous: `face`)."""
    target = get_face(face).shape
    if previous is None:
        return target
    return get_face(previous).shape.blend(target, blend)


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


@dataclass(frozen=True, slots=True)
class FaceTransition:
    """A face change at time `start`: what the screen shows at any later time t (s), blend included."""

    previous: str | None
    face: str
    start: float
    duration: float = BLEND_SECONDS

    def weight(self, t: float) -> float:
        return 1.0 if self.previous is None else blend_weight(t - self.start, self.duration)

    def shape(self, t: float) -> FaceShape:
        return face_shape(self.face, self.previous, self.weight(t))

    def svg(self, t: float) -> str:
        return draw_face(self.shape(t), title=self.face)

    def done(self, t: float) -> bool:
        return self.weight(t) >= 1.0
