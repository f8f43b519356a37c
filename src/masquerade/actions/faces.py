"""Facial expressions for the robot's face screen, as data: a Unicode emoji and a face shape per face.

The paper shows its faces as emojis on a screen. A face shape is a few numbers (eye opening,
brows, mouth curve and opening, tears, ...), so two faces blend by interpolating those numbers:
the screen morphs from one expression to the next instead of jumping. `face_svg` draws a shape.

Faces of a user's own vocabulary that are not drawn here fall back to a known face when their
name says which (`happy` → smile, `sleepy` → yawn, ...), else to neutral.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from masquerade.actions.commands import FaceCommand

BLEND_SECONDS = 0.3
"""How long the screen takes to morph from one face to the next."""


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

    def done(self, t: float) -> bool:
        return self.weight(t) >= 1.0
