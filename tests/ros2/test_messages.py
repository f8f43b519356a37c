"""The ROS 2 message types against rosbags: the same CDR bytes as ROS 2 itself writes."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from rosbags.typesys import get_types_from_msg
from tests.ros2.zed_data import CAMERA, LAYOUTS, OBJECTS, body, camera_keypoints, objects_stamped

from masquerade.perception.formats.zed_ros import skeletons_from_objects
from masquerade.ros2.definitions import DEFINITIONS, typestore
from masquerade.ros2.hri_msgs import Engagement, EngagementLevel, IdsList
from masquerade.ros2.msgs import Header, String, Time
from masquerade.ros2.zed_msgs import Keypoint3D, Object, ObjectsStamped


def xcdr1(message: Any) -> bytes:
    return bytes(message.serialize(use_version_2=False))


@pytest.mark.parametrize("body_format", [0, 1, 2], ids=LAYOUTS)
def test_objects_stamped_from_the_wrappers_definition_decodes_and_encodes_byte_for_byte(
    zed_store: Any, walk_frames: Any, body_format: int
) -> None:
    skeleton = walk_frames[40].skeletons[0]
    points = camera_keypoints(skeleton, LAYOUTS[body_format])
    message = objects_stamped(
        zed_store,
        12.25,
        [body(zed_store, 3, points, body_format), body(zed_store, 4, points, body_format, 2)],
    )
    wire = bytes(zed_store.serialize_cdr(message, OBJECTS))
    ours = ObjectsStamped.deserialize(wire)
    assert xcdr1(ours) == wire
    assert ours.header.stamp == Time(sec=12, nanosec=250_000_000)
    assert [o.label_id for o in ours.objects] == [3, 4]
    assert [o.tracking_state for o in ours.objects] == [1, 2]
    kp = np.array([k.kp for k in ours.objects[0].skeleton_3d.keypoints], dtype=np.float32)
    np.testing.assert_array_equal(kp, points)  # NaN where the layout has no keypoint
    # the two bindings of one message give the same skeletons
    from_ours = list(skeletons_from_objects(ours.objects, CAMERA))
    from_rosbags = list(skeletons_from_objects(message.objects, CAMERA))
    assert from_ours == from_rosbags and from_ours[0].keypoints


def test_a_message_built_here_reads_in_rosbags_as_built(zed_store: Any) -> None:
    keypoints = [Keypoint3D(kp=[float(i), -1.5, 0.25]) for i in range(70)]
    message = ObjectsStamped(
        header=Header(stamp=Time.of(3.5), frame_id="zed_left_camera_frame"),
        objects=[Object(label="Body", label_id=-2, tracking_state=2, skeleton_available=True, body_format=2)],
    )
    message.objects[0].skeleton_3d.keypoints = keypoints
    decoded = zed_store.deserialize_cdr(xcdr1(message), OBJECTS)
    assert decoded.header.frame_id == "zed_left_camera_frame" and decoded.header.stamp.sec == 3
    (obj,) = decoded.objects
    assert (obj.label, obj.label_id, obj.tracking_state, obj.body_format) == ("Body", -2, 2, 2)
    assert obj.skeleton_3d.keypoints[69].kp.tolist() == [69.0, -1.5, 0.25]


def test_the_packages_definitions_are_the_wrappers(shared_data: Path) -> None:
    for path in sorted((shared_data / "ros2" / "zed_msgs").glob("*.msg")):
        name = f"zed_msgs/msg/{path.stem}"
        official = get_types_from_msg(path.read_text(encoding="utf-8"), name)
        ours = get_types_from_msg("\n".join(line.strip() for line in DEFINITIONS[name].splitlines()), name)
        assert ours == official, name


@pytest.mark.parametrize(
    ("message", "name"),
    [
        (
            IdsList(header=Header(stamp=Time.of(1.25), frame_id="base"), ids=["body_1", "body_b2"]),
            "hri_msgs/msg/IdsList",
        ),
        (
            EngagementLevel(header=Header(stamp=Time.of(2.0)), level=int(Engagement.ENGAGED)),
            "hri_msgs/msg/EngagementLevel",
        ),
        (String(data='{"state": "wave"}'), "std_msgs/msg/String"),
    ],
)
def test_hri_and_std_messages_match_rosbags(message: Any, name: str) -> None:
    store = typestore()
    decoded = store.deserialize_cdr(xcdr1(message), name)
    assert bytes(store.serialize_cdr(decoded, name)) == xcdr1(message)
    assert store.types[name].__msgtype__ == name
    if name == "hri_msgs/msg/EngagementLevel":
        assert decoded.level == 3 and store.types[name].ENGAGED == 3
