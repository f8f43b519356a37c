"""Real skeletons (Bandai Namco mocap) as the ZED ROS 2 wrapper's messages, and bags of them.

The messages are built with rosbags from the wrapper's own `.msg` files in ../shared/data, never
from masquerade's types, so the bags stand for what the wrapper records.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from masquerade.bvh import read_bvh
from masquerade.perception.formats.bvh import place_bvh
from masquerade.perception.formats.camera import CameraPose
from masquerade.perception.formats.zed import _RENAMES, BODY_FORMATS
from masquerade.perception.skeleton import Frame, Skeleton

OBJECTS = "zed_msgs/msg/ObjectsStamped"
TOPIC = "/zed/zed_node/body_trk/skeletons"
CAMERA = CameraPose(position=(0.08, 0.0, 1.62))  # the default robot's camera
LAYOUTS = ("BODY_18", "BODY_34", "BODY_38")  # body_format 0, 1, 2


def official_typestore(shared_data: Path) -> Any:
    """ROS 2 Humble's types plus zed_msgs read from the wrapper's .msg files."""
    store = get_typestore(Stores.ROS2_HUMBLE)
    types: dict[str, Any] = {}
    for path in sorted((shared_data / "ros2" / "zed_msgs").glob("*.msg")):
        types.update(get_types_from_msg(path.read_text(encoding="utf-8"), f"zed_msgs/msg/{path.stem}"))
    store.register(types)
    return store


def walk(shared_data: Path, clip: str = "walk_normal_001", distance: float = 9.0) -> tuple[Frame, ...]:
    """A real walk toward the robot, in the base frame, from `distance` m."""
    path = shared_data / "mocap" / "bandai_namco" / f"dataset-1_{clip}.bvh"
    return place_bvh(read_bvh(path), distance=distance, person_id="walker")


def camera_keypoints(skeleton: Skeleton, layout: str, camera: CameraPose = CAMERA) -> np.ndarray:
    """The 70 keypoint slots of Skeleton3D in the camera's REP-103 frame, unused ones NaN."""
    slots = np.full((70, 3), np.nan, dtype=np.float32)
    for index, name in enumerate(BODY_FORMATS[layout]):
        point = skeleton.keypoints.get(_RENAMES.get(name, name))
        if point is not None:
            slots[index] = (np.asarray(point) - np.asarray(camera.position)) @ camera.rotation
    return slots


def _stamp(store: Any, t: float) -> Any:
    sec = math.floor(t)
    return store.types["builtin_interfaces/msg/Time"](sec=sec, nanosec=round((t - sec) * 1e9))


def body(store: Any, skeleton_id: int, points: np.ndarray, body_format: int, tracking_state: int = 1) -> Any:
    """One zed_msgs/Object holding a skeleton, as the wrapper fills it."""
    types = store.types
    key2i = types["zed_msgs/msg/Keypoint2Di"]
    key2f = types["zed_msgs/msg/Keypoint2Df"]
    key3 = types["zed_msgs/msg/Keypoint3D"]

    def box3(centre: np.ndarray) -> Any:
        return types["zed_msgs/msg/BoundingBox3D"](corners=[key3(kp=centre.astype(np.float32))] * 8)

    valid = points[~np.isnan(points[:, 0])]
    centre = valid.mean(axis=0).astype(np.float32)
    return types["zed_msgs/msg/Object"](
        label="Body",
        label_id=skeleton_id,
        sublabel="",
        confidence=90.0,
        position=centre,
        position_covariance=np.zeros(6, np.float32),
        velocity=np.zeros(3, np.float32),
        tracking_available=True,
        tracking_state=tracking_state,
        action_state=2,
        bounding_box_2d=types["zed_msgs/msg/BoundingBox2Di"](corners=[key2i(kp=np.zeros(2, np.uint32))] * 4),
        bounding_box_3d=box3(centre),
        dimensions_3d=np.array([0.5, 0.3, 1.7], np.float32),
        skeleton_available=True,
        body_format=body_format,
        head_bounding_box_2d=types["zed_msgs/msg/BoundingBox2Df"](
            corners=[key2f(kp=np.zeros(2, np.float32))] * 4
        ),
        head_bounding_box_3d=box3(centre),
        head_position=centre,
        skeleton_2d=types["zed_msgs/msg/Skeleton2D"](keypoints=[key2f(kp=np.zeros(2, np.float32))] * 70),
        skeleton_3d=types["zed_msgs/msg/Skeleton3D"](keypoints=[key3(kp=p) for p in points]),
    )


def objects_stamped(store: Any, t: float, objects: list[Any], frame_id: str = "zed_left_camera_frame") -> Any:
    header = store.types["std_msgs/msg/Header"](stamp=_stamp(store, t), frame_id=frame_id)
    return store.types[OBJECTS](header=header, objects=objects)


def walk_messages(
    store: Any, frames: tuple[Frame, ...], body_format: int, start: float = 1700000000.0
) -> list[Any]:
    """One ObjectsStamped per frame: the walker as label_id 7, plus a lost track (OFF) to be ignored."""
    layout = LAYOUTS[body_format]
    messages = []
    for frame in frames:
        (walker,) = frame.skeletons
        points = camera_keypoints(walker, layout)
        ghost = body(store, 9, points + np.float32(1.0), body_format, tracking_state=0)
        messages.append(objects_stamped(store, start + frame.t, [body(store, 7, points, body_format), ghost]))
    return messages


def write_bag(
    path: Path,
    store: Any,
    messages: list[Any],
    storage: StoragePlugin,
    topic: str = TOPIC,
    extra_topics: bool = True,
) -> Path:
    """A rosbag2 bag (version 9) of the messages on `topic`, beside an unrelated String topic."""
    with Writer(path, version=9, storage_plugin=storage) as writer:
        connection = writer.add_connection(topic, OBJECTS, typestore=store)
        if extra_topics:
            chatter = writer.add_connection("/chatter", "std_msgs/msg/String", typestore=store)
            writer.write(
                chatter,
                1,
                store.serialize_cdr(store.types["std_msgs/msg/String"](data="hi"), "std_msgs/msg/String"),
            )
        for message in messages:
            stamp = message.header.stamp
            writer.write(connection, stamp.sec * 10**9 + stamp.nanosec, store.serialize_cdr(message, OBJECTS))
    return path
