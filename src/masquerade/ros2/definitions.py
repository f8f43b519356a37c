"""The `.msg` definitions of the non-core ROS 2 packages masquerade reads and writes, for rosbags.

Bags recorded before ROS 2 Iron carry no type definitions, and the ZED wrapper's and ROS4HRI's
packages are not in rosbags' stores: these texts (the public definitions' fields, in their order)
fill the gap. They describe the same types as `zed_msgs.py` and `hri_msgs.py` (Cyclone DDS needs
Python classes, rosbags needs `.msg` text); the tests check both against each other and the
wrapper's own files.
"""

from __future__ import annotations

from typing import Any

DEFINITIONS = {
    "zed_msgs/msg/Keypoint2Di": "uint32[2] kp",
    "zed_msgs/msg/Keypoint2Df": "float32[2] kp",
    "zed_msgs/msg/Keypoint3D": "float32[3] kp",
    "zed_msgs/msg/BoundingBox2Di": "zed_msgs/Keypoint2Di[4] corners",
    "zed_msgs/msg/BoundingBox2Df": "zed_msgs/Keypoint2Df[4] corners",
    "zed_msgs/msg/BoundingBox3D": "zed_msgs/Keypoint3D[8] corners",
    "zed_msgs/msg/Skeleton2D": "zed_msgs/Keypoint2Df[70] keypoints",
    "zed_msgs/msg/Skeleton3D": "zed_msgs/Keypoint3D[70] keypoints",
    "zed_msgs/msg/Object": """
        string label
        int16 label_id
        string sublabel
        float32 confidence
        float32[3] position
        float32[6] position_covariance
        float32[3] velocity
        bool tracking_available
        int8 tracking_state
        int8 action_state
        zed_msgs/BoundingBox2Di bounding_box_2d
        zed_msgs/BoundingBox3D bounding_box_3d
        float32[3] dimensions_3d
        bool skeleton_available
        int8 body_format
        zed_msgs/BoundingBox2Df head_bounding_box_2d
        zed_msgs/BoundingBox3D head_bounding_box_3d
        float32[3] head_position
        zed_msgs/Skeleton2D skeleton_2d
        zed_msgs/Skeleton3D skeleton_3d
    """,
    "zed_msgs/msg/ObjectsStamped": "std_msgs/Header header\nzed_msgs/Object[] objects",
    "hri_msgs/msg/IdsList": "std_msgs/Header header\nstring[] ids",
    "hri_msgs/msg/EngagementLevel": """
        std_msgs/Header header
        uint8 UNKNOWN=0
        uint8 DISENGAGED=1
        uint8 ENGAGING=2
        uint8 ENGAGED=3
        uint8 DISENGAGING=4
        uint8 level
    """,
}

OBJECTS_STAMPED = "zed_msgs/msg/ObjectsStamped"


def typestore() -> Any:
    """A rosbags typestore of ROS 2 Humble's messages plus the ones above (needs rosbags)."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    store = get_typestore(Stores.ROS2_HUMBLE)
    types: dict[str, Any] = {}
    for name, text in DEFINITIONS.items():
        lines = "\n".join(line.strip() for line in text.strip().splitlines())
        types.update(get_types_from_msg(lines, name))
    store.register(types)
    return store
