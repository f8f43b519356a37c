"""`ros2[:TOPIC]`: live body tracking from the ZED ROS 2 wrapper over Cyclone DDS, no ROS installation.

Subscribes to `zed_msgs/msg/ObjectsStamped` (default topic `/zed/zed_node/body_trk/skeletons`, the
wrapper's) as a node on rmw_cyclonedds would: best-effort, volatile, keep last 10, XCDR1. A
best-effort reader matches the wrapper's default reliable publisher and its best-effort option
alike. Frames take the runtime's clock (the camera's stamps come from another machine's clock).
The DDS domain is `ROS_DOMAIN_ID`; the network is 127.0.0.1 only unless `CYCLONEDDS_URI` is set.
"""

from __future__ import annotations

from typing import Any

from masquerade.io import InputError
from masquerade.perception.formats.camera import CameraPose
from masquerade.perception.formats.zed_ros import skeletons_from_objects
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import require

DEFAULT_TOPIC = "/zed/zed_node/body_trk/skeletons"
FRAME_RATE = 30.0  # the wrapper publishes body tracking at its grab rate, 30 Hz by default


class Ros2Source:
    """The newest ObjectsStamped at each read; `read` waits up to one frame period for one to arrive."""

    blocking = True

    def __init__(self, topic: str = DEFAULT_TOPIC, *, camera: CameraPose | None = None) -> None:
        require("cyclonedds", "ros2")
        from cyclonedds.core import DDSException, Policy, Qos, ReadCondition, SampleState, WaitSet
        from cyclonedds.domain import DomainParticipant
        from cyclonedds.sub import DataReader
        from cyclonedds.topic import Topic

        from masquerade.ros2.dds import XCDR1, open_domain, ros_domain_id
        from masquerade.ros2.msgs import dds_topic
        from masquerade.ros2.zed_msgs import ObjectsStamped

        self.topic = topic
        self.frame_rate = FRAME_RATE
        self.duration: float | None = None
        self._camera = camera
        domain_id = ros_domain_id()
        self._domain = open_domain(domain_id)
        try:
            self._participant = DomainParticipant(domain_id)
        except DDSException as error:
            raise InputError(f"ros2: Cyclone DDS refused: {error}") from None
        qos = Qos(
            Policy.Reliability.BestEffort, Policy.Durability.Volatile, Policy.History.KeepLast(10), XCDR1
        )
        self._reader = DataReader(
            self._participant, Topic(self._participant, dds_topic(topic), ObjectsStamped), qos
        )
        self._message_type = ObjectsStamped
        self._waitset = WaitSet(self._participant)
        self._waitset.attach(ReadCondition(self._reader, SampleState.NotRead))

    def read(self, t: float) -> Frame | None:
        samples = self._take()
        if not samples:
            self._waitset.wait(round(1e9 / self.frame_rate))
            samples = self._take()
        if not samples:
            return None
        try:
            skeletons = tuple(skeletons_from_objects(samples[-1].objects, self._camera))
        except ValueError as error:
            raise InputError(f"ros2:{self.topic}: {error}") from None
        return Frame(t, skeletons)

    def _take(self) -> list[Any]:
        """New samples, oldest first, without the notifications of writers leaving."""
        return [s for s in self._reader.take(N=64) if isinstance(s, self._message_type)]

    def close(self) -> None:
        # cyclonedds deletes a DDS entity (and its children) once Python drops the last reference.
        del self._waitset, self._reader, self._participant, self._domain


def open_ros2(argument: str, *, camera: CameraPose | None = None, **_: object) -> Ros2Source:
    """`ros2` (the wrapper's default topic) or `ros2:/NAMESPACE/.../TOPIC`."""
    topic = argument or DEFAULT_TOPIC
    parts = topic.split("/")[1:]
    if not topic.startswith("/") or not parts or not all(p.isidentifier() for p in parts):
        raise InputError(f"ros2 wants a ROS topic such as {DEFAULT_TOPIC}, got {argument!r}")
    try:
        return Ros2Source(topic, camera=camera)
    except ValueError as error:  # ROS_DOMAIN_ID
        raise InputError(f"ros2: {error}") from None
