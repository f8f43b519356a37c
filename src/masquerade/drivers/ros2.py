"""The ROS 2 driver: joint commands as trajectory_msgs/msg/JointTrajectory and the face as
std_msgs/msg/String, published over Cyclone DDS the way a ROS 2 node on rmw_cyclonedds does.

Topics (ROS names; on the wire `rt/...`): `NAMESPACE/joint_trajectory` and `NAMESPACE/face`,
NAMESPACE `/masquerade` unless given. Each command is one JointTrajectory with one point: the
header stamp is the command time t (the runtime's clock), the point holds positions, velocities
and accelerations at time_from_start 0, i.e. the state at that stamp. The face String holds the
vocabulary name (`masquerade.actions.faces` gives its emoji and drawing); it is published
transient-local, so a screen that starts late still gets the current face.

QoS follows ROS 2's defaults (reliable, volatile, keep last 10) with XCDR1 data representation,
which is what rmw_cyclonedds reads. The DDS domain is `ROS_DOMAIN_ID` (default 0). The driver
talks on 127.0.0.1 only unless `CYCLONEDDS_URI` is set, in which case Cyclone's own configuration
decides, as it does for rmw_cyclonedds.
"""

from __future__ import annotations

from collections.abc import Sequence

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.topic import Topic

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers.base import Driver
from masquerade.drivers.safety import ViolationCallback
from masquerade.ros2.dds import XCDR1, open_domain, ros_domain_id
from masquerade.ros2.msgs import (
    Header,
    JointTrajectory,
    JointTrajectoryPoint,
    String,
    Time,
    dds_topic,
)

DEFAULT_NAMESPACE = "/masquerade"

TRAJECTORY_QOS = Qos(
    Policy.Reliability.Reliable(max_blocking_time=0),
    Policy.Durability.Volatile,
    Policy.History.KeepLast(10),
    XCDR1,
)
FACE_QOS = Qos(
    Policy.Reliability.Reliable(max_blocking_time=0),
    Policy.Durability.TransientLocal,
    Policy.History.KeepLast(1),
    XCDR1,
)


def joint_trajectory(command: JointCommand, frame_id: str = "") -> JointTrajectory:
    """One checked command as a one-point JointTrajectory stamped with the command time."""
    point = JointTrajectoryPoint(
        positions=list(command.positions),
        velocities=list(command.velocities),
        accelerations=list(command.accelerations),
    )
    return JointTrajectory(
        header=Header(stamp=Time.of(command.t), frame_id=frame_id),
        joint_names=list(command.names),
        points=[point],
    )


class Ros2Driver(Driver):
    def __init__(
        self,
        joints: Sequence[JointSpec],
        namespace: str = DEFAULT_NAMESPACE,
        domain_id: int | None = None,
        on_violation: ViolationCallback | None = None,
        frame_id: str = "",
    ) -> None:
        super().__init__(joints, on_violation)
        self.domain_id = ros_domain_id() if domain_id is None else domain_id
        self.trajectory_topic = f"/{namespace.strip('/')}/joint_trajectory".replace("//", "/")
        self.face_topic = f"/{namespace.strip('/')}/face".replace("//", "/")
        self.frame_id = frame_id
        self._domain = open_domain(self.domain_id)
        self._participant: DomainParticipant | None = DomainParticipant(self.domain_id)
        trajectories = Topic(self._participant, dds_topic(self.trajectory_topic), JointTrajectory)
        faces = Topic(self._participant, dds_topic(self.face_topic), String)
        self._trajectory_writer: DataWriter | None = DataWriter(
            self._participant, trajectories, TRAJECTORY_QOS
        )
        self._face_writer: DataWriter | None = DataWriter(self._participant, faces, FACE_QOS)

    @property
    def subscribers(self) -> int:
        """How many DDS readers (ROS 2 subscriptions) match the trajectory topic now."""
        if self._trajectory_writer is None:
            return 0
        return len(self._trajectory_writer.get_matched_subscriptions())

    def _forward(self, command: JointCommand) -> None:
        assert self._trajectory_writer is not None
        self._trajectory_writer.write(joint_trajectory(command, self.frame_id))

    def _show(self, face: FaceCommand) -> None:
        assert self._face_writer is not None
        self._face_writer.write(String(data=face.face))

    def _close(self) -> None:
        # cyclonedds deletes a DDS entity (and its children) once Python drops the last reference.
        self._trajectory_writer = self._face_writer = None
        self._participant = None
        self._domain = None
