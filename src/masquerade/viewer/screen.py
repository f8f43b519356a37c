"""Where a robot's face goes: the link of its face screen and the pose of the picture on it.

Read from the URDF alone (no server), so the viewer and the browser tests place the face alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import yourdfpy

from masquerade.viewer.face import HEIGHT, WIDTH

# Links searched, in order, for the robot's face screen (then any link named "...screen..."); the face
# goes on the +x (forward, REP-103) side of the link's first box visual.
SCREEN_LINKS = ("face_screen", "screen", "face", "head")
# The image plane of viser shows its picture towards local -z with local -y up; this turns it to
# face the link's +x with +z up.
SCREEN_ROTATION = np.array([[0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


@dataclass(frozen=True, slots=True)
class Screen:
    """Where the face is drawn: a link and the pose and size of the picture in that link's frame."""

    link: str
    pose: np.ndarray  # 4×4, link frame → picture frame
    width: float
    height: float


def find_screen(urdf: yourdfpy.URDF) -> Screen | None:
    """The robot's face screen, or None when no link is named like one."""
    named_screen = (name for name in urdf.link_map if "screen" in name)
    link = next((name for name in SCREEN_LINKS if name in urdf.link_map), next(named_screen, None))
    if link is None:
        return None
    boxes = [v for v in urdf.link_map[link].visuals if v.geometry is not None and v.geometry.box is not None]
    visual_pose = np.eye(4)
    depth, width, height = 0.2, 0.16, 0.12
    if boxes:
        if boxes[0].origin is not None:
            visual_pose = np.asarray(boxes[0].origin, dtype=float)
        depth, box_width, box_height = (float(s) for s in boxes[0].geometry.box.size)
        width, height = _fit(box_width * 0.92, box_height * 0.92, WIDTH / HEIGHT)
    offset = np.eye(4)
    offset[:3, :3] = SCREEN_ROTATION
    offset[0, 3] = depth / 2 + 0.002
    return Screen(link, visual_pose @ offset, width, height)


def _fit(width: float, height: float, aspect: float) -> tuple[float, float]:
    """The largest width×height of the picture's aspect ratio inside the box face."""
    return (width, width / aspect) if width / aspect <= height else (height * aspect, height)
