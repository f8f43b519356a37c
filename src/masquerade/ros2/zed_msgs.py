"""The ZED ROS 2 wrapper's body tracking messages (`zed_msgs`, Apache-2.0) as Cyclone DDS IDL types.

Written from the public `.msg` definitions, fields in their order, so a sample published by the
wrapper on rmw_cyclonedds decodes here without a ROS installation. Fixed-size `.msg` arrays are
IDL arrays; `Object[]` is a sequence. Tests check the CDR bytes against rosbags' serialisation.
"""

# No `from __future__ import annotations`: cyclonedds reads the field types at run time.
from dataclasses import dataclass, field

from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import array, float32, int8, int16, sequence, uint32

from masquerade.ros2.msgs import Header

SKELETON_SIZE = 70  # keypoint slots of Skeleton2D/3D; a body format uses the first 18, 34 or 38


def _nan3() -> list[float]:
    return [float("nan")] * 3


@dataclass
class Keypoint2Di(IdlStruct, typename="zed_msgs::msg::dds_::Keypoint2Di_"):
    kp: array[uint32, 2] = field(default_factory=lambda: [0, 0])


@dataclass
class Keypoint2Df(IdlStruct, typename="zed_msgs::msg::dds_::Keypoint2Df_"):
    kp: array[float32, 2] = field(default_factory=lambda: [0.0, 0.0])


@dataclass
class Keypoint3D(IdlStruct, typename="zed_msgs::msg::dds_::Keypoint3D_"):
    kp: array[float32, 3] = field(default_factory=_nan3)


@dataclass
class BoundingBox2Di(IdlStruct, typename="zed_msgs::msg::dds_::BoundingBox2Di_"):
    corners: array[Keypoint2Di, 4] = field(default_factory=lambda: [Keypoint2Di() for _ in range(4)])


@dataclass
class BoundingBox2Df(IdlStruct, typename="zed_msgs::msg::dds_::BoundingBox2Df_"):
    corners: array[Keypoint2Df, 4] = field(default_factory=lambda: [Keypoint2Df() for _ in range(4)])


@dataclass
class BoundingBox3D(IdlStruct, typename="zed_msgs::msg::dds_::BoundingBox3D_"):
    corners: array[Keypoint3D, 8] = field(default_factory=lambda: [Keypoint3D() for _ in range(8)])


@dataclass
class Skeleton2D(IdlStruct, typename="zed_msgs::msg::dds_::Skeleton2D_"):
    keypoints: array[Keypoint2Df, 70] = field(
        default_factory=lambda: [Keypoint2Df() for _ in range(SKELETON_SIZE)]
    )


@dataclass
class Skeleton3D(IdlStruct, typename="zed_msgs::msg::dds_::Skeleton3D_"):
    keypoints: array[Keypoint3D, 70] = field(
        default_factory=lambda: [Keypoint3D() for _ in range(SKELETON_SIZE)]
    )


@dataclass
class Object(IdlStruct, typename="zed_msgs::msg::dds_::Object_"):
    label: str = ""
    label_id: int16 = 0
    sublabel: str = ""
    confidence: float32 = 0.0
    position: array[float32, 3] = field(default_factory=_nan3)
    position_covariance: array[float32, 6] = field(default_factory=lambda: [0.0] * 6)
    velocity: array[float32, 3] = field(default_factory=lambda: [0.0] * 3)
    tracking_available: bool = False
    tracking_state: int8 = 0
    action_state: int8 = 0
    bounding_box_2d: BoundingBox2Di = field(default_factory=BoundingBox2Di)
    bounding_box_3d: BoundingBox3D = field(default_factory=BoundingBox3D)
    dimensions_3d: array[float32, 3] = field(default_factory=lambda: [0.0] * 3)
    skeleton_available: bool = False
    body_format: int8 = 0
    head_bounding_box_2d: BoundingBox2Df = field(default_factory=BoundingBox2Df)
    head_bounding_box_3d: BoundingBox3D = field(default_factory=BoundingBox3D)
    head_position: array[float32, 3] = field(default_factory=_nan3)
    skeleton_2d: Skeleton2D = field(default_factory=Skeleton2D)
    skeleton_3d: Skeleton3D = field(default_factory=Skeleton3D)


@dataclass
class ObjectsStamped(IdlStruct, typename="zed_msgs::msg::dds_::ObjectsStamped_"):
    header: Header = field(default_factory=Header)
    objects: sequence[Object] = field(default_factory=list)
