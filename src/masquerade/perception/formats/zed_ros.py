"""The ZED ROS 2 wrapper's body tracking (`zed_msgs/msg/ObjectsStamped`) → `Skeleton`s in the base frame.

Works on any binding of the message with the `.msg` field names (rosbags' from a bag, Cyclone DDS's
live). The wrapper puts each body's keypoints in the camera's REP-103 frame (x forward, y left,
z up; `header.frame_id` names it), the first 18, 34 or 38 of the 70 slots by `body_format`, the
unused ones NaN; `label_id` is the track id.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from masquerade.perception.formats.camera import CameraPose
from masquerade.perception.formats.zed import BODY_FORMATS, from_zed
from masquerade.perception.skeleton import Skeleton

BODY_FORMAT_NAMES = ("BODY_18", "BODY_34", "BODY_38")  # Object.body_format 0, 1, 2
TRACKING_OK, TRACKING_SEARCHING = 1, 2  # Object.tracking_state; OFF (0) and TERMINATE (3) are dropped


def skeletons_from_objects(objects: Iterable[Any], camera: CameraPose | None = None) -> Iterator[Skeleton]:
    """The tracked bodies (tracking OK or SEARCHING, with a skeleton); ValueError for a bad body_format."""
    for body in objects:
        if not body.skeleton_available or body.tracking_state not in (TRACKING_OK, TRACKING_SEARCHING):
            continue
        if not 0 <= body.body_format < len(BODY_FORMAT_NAMES):
            raise ValueError(
                f"object {body.label_id}: body_format {body.body_format} is not 0, 1 or 2 "
                "(set the wrapper's body_tracking.body_format to BODY_18, BODY_34 or BODY_38)"
            )
        layout = BODY_FORMAT_NAMES[body.body_format]
        slots = body.skeleton_3d.keypoints[: len(BODY_FORMATS[layout])]
        points = np.array([keypoint.kp for keypoint in slots], dtype=float)
        skeleton = from_zed(
            points,
            layout,
            coordinate_system="RIGHT_HANDED_Z_UP_X_FWD",
            camera=camera,
            person_id=str(body.label_id),
        )
        if skeleton.keypoints:
            yield skeleton


def stamp_seconds(header: Any) -> float:
    """A std_msgs/Header's stamp in seconds."""
    return float(header.stamp.sec) + float(header.stamp.nanosec) * 1e-9
