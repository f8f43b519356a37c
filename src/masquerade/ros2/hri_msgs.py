"""ROS4HRI messages (`hri_msgs`, Apache-2.0) as Cyclone DDS IDL types: the tracked ids and engagement."""

# No `from __future__ import annotations`: cyclonedds reads the field types at run time.
from dataclasses import dataclass, field
from enum import IntEnum

from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import sequence, uint8

from masquerade.ros2.msgs import Header


class Engagement(IntEnum):
    """The constants of hri_msgs/EngagementLevel."""

    UNKNOWN = 0
    DISENGAGED = 1
    ENGAGING = 2
    ENGAGED = 3
    DISENGAGING = 4


@dataclass
class IdsList(IdlStruct, typename="hri_msgs::msg::dds_::IdsList_"):
    header: Header = field(default_factory=Header)
    ids: sequence[str] = field(default_factory=list)


@dataclass
class EngagementLevel(IdlStruct, typename="hri_msgs::msg::dds_::EngagementLevel_"):
    header: Header = field(default_factory=Header)
    level: uint8 = 0
