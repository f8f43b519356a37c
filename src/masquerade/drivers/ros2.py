"""The ROS 2 driver: the robot's joints as trajectory_msgs/msg/JointTrajectory, a turn of the
mobile base as geometry_msgs/msg/Twist and the face as std_msgs/msg/String, published over Cyclone
DDS the way a ROS 2 node on rmw_cyclonedds does.

Topics come from the robot config's `ros2` section (`actions.robot_config.Ros2Topics`); relative names
resolve under the driver's namespace (`ros2:/NAMESPACE`, default `/`) as a ROS 2 node's do. The
defaults follow ros2_control: `/joint_trajectory_controller/joint_trajectory`, `/cmd_vel`, and
`/masquerade/face` for the face.

Each command is one JointTrajectory as a streaming joint_trajectory_controller (JTC) takes it, the
way MoveIt Servo streams to one: header stamp 0, which the JTC reads as "start now" (a non-zero
stamp is an absolute ROS time, and the runtime's clock is not the robot's: the JTC would drop
every trajectory as ending in the past), and one point holding the positions only, reached at
time_from_start = the step since the previous command (the control period), so the JTC
interpolates from where it is to the point instead of jumping to it. Velocities and accelerations
are left out: that single point is the trajectory's last, and a JTC refuses a last point that still
moves unless `allow_nonzero_velocity_at_trajectory_end` is set (false by default since Jazzy).

A robot whose heading is its mobile base (`heading: {by: base}`) has no base-yaw joint on the real
machine: that joint is left out of the trajectory and its velocity (the checked command's, judged
by the LimitGuard like any joint, so within the base's velocity and acceleration limits) goes out
as the Twist's angular.z, rad/s, everything else 0 (a TwistStamped stamped 0 with `cmd_vel_stamped`,
for ros2_control's diff_drive_controller, which stamps it on arrival). A base keeps turning on its last twist, so the
driver sends a zero Twist when the guard refuses a command, when no command came for
`safety.HOLD` seconds (its own watchdog, on the guard's clock), and on close. The base's heading
is open loop: the twists integrate to the commanded heading, with no odometry read back.

Before the first command the driver reads where the robot stands (`measure`): the first
sensor_msgs/msg/JointState on `joint_states_topic` (default `/joint_states`, ros2_control's
joint_state_broadcaster) naming every joint it moves, within `STATE_TIMEOUT` seconds; the guard and
the runtime start from those positions (a base's virtual yaw from 0), so the first commands move
the robot from there, not from the rest pose it might not be at. No such message, or a position
outside the joint's limits, and the driver does not start (`open_driver(assume_rest=True)`, the
command line's `--assume-rest`, takes the robot to stand at rest unread). Measured velocities are
not used: a position-controlled joint holds where it is once the first trajectory arrives.

The face String holds the vocabulary name (`masquerade.actions.faces` gives its emoji and drawing);
it is published transient-local, so a screen that starts late still gets the current face.

QoS follows ROS 2's defaults (reliable, volatile, keep last 10) with XCDR1 data representation,
which is what rmw_cyclonedds reads. The DDS domain is `ROS_DOMAIN_ID` (default 0). The driver
talks on 127.0.0.1 only unless `CYCLONEDDS_URI` is set, in which case Cyclone's own configuration
decides, as it does for rmw_cyclonedds.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Sequence

from cyclonedds.core import Policy, Qos, ReadCondition, SampleState, WaitSet
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.actions.robot_config import Ros2Topics
from masquerade.drivers.base import Driver
from masquerade.drivers.safety import HOLD, Clock, ViolationCallback
from masquerade.ros2.dds import XCDR1, open_domain, ros_domain_id
from masquerade.ros2.msgs import (
    Duration,
    Header,
    JointState,
    JointTrajectory,
    JointTrajectoryPoint,
    String,
    Twist,
    TwistStamped,
    Vector3,
    dds_topic,
)

DEFAULT_NAMESPACE = "/"
CLOSE_TIMEOUT = 0.5
"""Seconds close waits for the subscribers to acknowledge the last zero Twist."""
STATE_TIMEOUT = 2.0
"""Wall seconds `measure` waits for a JointState: discovery takes well under a second on one
machine, and a joint_state_broadcaster publishes tens of times a second."""

COMMAND_QOS = Qos(
    Policy.Reliability.Reliable(max_blocking_time=0),
    Policy.Durability.Volatile,
    Policy.History.KeepLast(10),
    XCDR1,
)
STATE_QOS = Qos(  # best effort matches a reliable and a best-effort publisher alike
    Policy.Reliability.BestEffort, Policy.Durability.Volatile, Policy.History.KeepLast(10), XCDR1
)
FACE_QOS = Qos(
    Policy.Reliability.Reliable(max_blocking_time=0),
    Policy.Durability.TransientLocal,
    Policy.History.KeepLast(1),
    XCDR1,
)


def resolve_topic(namespace: str, name: str) -> str:
    """A ROS topic name as a node in `namespace` resolves it: absolute names stay as they are."""
    return name if name.startswith("/") else f"{namespace.rstrip('/')}/{name}"


def joint_trajectory(command: JointCommand, time_from_start: float, frame_id: str = "") -> JointTrajectory:
    """One checked command as a JTC streams it: stamp 0 (start now), one point of positions
    reached `time_from_start` seconds later (see the module docstring)."""
    point = JointTrajectoryPoint(
        positions=list(command.positions), time_from_start=Duration.of(time_from_start)
    )
    return JointTrajectory(header=Header(frame_id=frame_id), joint_names=list(command.names), points=[point])


def base_twist(yaw_velocity: float) -> Twist:
    """A turn of the base about its vertical axis at `yaw_velocity` rad/s, nothing else."""
    return Twist(angular=Vector3(z=yaw_velocity))


class Ros2Driver(Driver):
    def __init__(
        self,
        joints: Sequence[JointSpec],
        namespace: str = DEFAULT_NAMESPACE,
        topics: Ros2Topics | None = None,
        base_yaw: str | None = None,
        domain_id: int | None = None,
        on_violation: ViolationCallback | None = None,
        frame_id: str = "",
    ) -> None:
        super().__init__(joints, on_violation)
        topics = topics or Ros2Topics()
        if base_yaw is not None and base_yaw not in {spec.name for spec in self.joints}:
            raise ValueError(f"the base-yaw joint {base_yaw!r} is not among the robot's joints")
        self.base_yaw = base_yaw
        self.domain_id = ros_domain_id() if domain_id is None else domain_id
        self.trajectory_topic = resolve_topic(namespace, topics.trajectory_topic)
        self.trajectories = self._controllers(namespace, topics)
        self.cmd_vel_topic = resolve_topic(namespace, topics.cmd_vel_topic) if base_yaw else None
        self.face_topic = resolve_topic(namespace, topics.face_topic)
        self.joint_states_topic = resolve_topic(namespace, topics.joint_states_topic)
        self.frame_id = frame_id
        self._last: JointCommand | None = None  # the last forwarded command
        self._turning = False  # the last twist sent was not zero
        self._lock = threading.Lock()  # the control loop and the watchdog both send twists
        self._closing = threading.Event()
        self._watchdog: threading.Thread | None = None
        self._domain = open_domain(self.domain_id)
        participant = DomainParticipant(self.domain_id)

        def writer(ros_topic: str, kind: type, qos: Qos) -> DataWriter:
            return DataWriter(participant, Topic(participant, dds_topic(ros_topic), kind), qos)

        self._participant: DomainParticipant | None = participant
        self._trajectory_writers = {
            topic: writer(topic, JointTrajectory, COMMAND_QOS) for topic in self.trajectories
        }
        self._stamped = topics.cmd_vel_stamped
        twist_type = TwistStamped if self._stamped else Twist
        self._twist_writer = (
            writer(self.cmd_vel_topic, twist_type, COMMAND_QOS) if self.cmd_vel_topic else None
        )
        self._face_writer: DataWriter | None = writer(self.face_topic, String, FACE_QOS)

    def _controllers(self, namespace: str, topics: Ros2Topics) -> dict[str, frozenset[str]]:
        """Each trajectory topic with the joints its controller drives: those of
        `trajectory_topics`, and every other joint but the base's on `trajectory_topic`."""
        moved = [spec.name for spec in self.joints if spec.name != self.base_yaw]
        groups = {resolve_topic(namespace, topic): names for topic, names in topics.trajectory_topics.items()}
        grouped = [name for names in groups.values() for name in names]
        unknown = sorted(set(grouped) - set(moved))
        if unknown:
            raise ValueError(f"ros2.trajectory_topics: {', '.join(unknown)}: not joints the robot moves")
        if len(set(grouped)) < len(grouped) or self.trajectory_topic in groups:
            raise ValueError("ros2.trajectory_topics: a joint or a topic is named twice")
        groups[self.trajectory_topic] = [name for name in moved if name not in grouped]
        return {topic: frozenset(names) for topic, names in groups.items() if names}

    @property
    def subscribers(self) -> int:
        """How many DDS readers (ROS 2 subscriptions) match every trajectory topic now."""
        counts = [len(w.get_matched_subscriptions()) for w in self._trajectory_writers.values()]
        return min(counts, default=0)

    def measure(self) -> tuple[float, ...]:
        """The robot's joints as the first JointState naming all it moves gives them (the base's
        virtual yaw at 0); ValueError if none comes within `STATE_TIMEOUT` s or one is out of range."""
        moved = [spec.name for spec in self.joints if spec.name != self.base_yaw]
        measured, missing = self._joint_state(moved)
        if measured is None:
            lacking = f" (those there lack {', '.join(missing)})" if missing else ""
            raise ValueError(
                f"no sensor_msgs/JointState on {self.joint_states_topic} in {STATE_TIMEOUT:g} s{lacking}: "
                "where the robot stands is unknown, so it is not started (--assume-rest starts it as if "
                "it stood at its rest pose)"
            )
        if self.base_yaw is not None:  # no joint on the real robot: the heading starts here
            measured[self.base_yaw] = 0.0
        return self._checked(measured)

    def _joint_state(self, moved: Sequence[str]) -> tuple[dict[str, float] | None, list[str]]:
        """The positions of the first JointState naming every joint in `moved`, or None and the
        joints the last one lacked. Its reader lives only here: the robot is read once, at start."""
        assert self._participant is not None
        topic = Topic(self._participant, dds_topic(self.joint_states_topic), JointState)
        reader = DataReader(self._participant, topic, STATE_QOS)
        waitset = WaitSet(self._participant)
        waitset.attach(ReadCondition(reader, SampleState.NotRead))
        missing: list[str] = []
        deadline = time.monotonic() + STATE_TIMEOUT  # a network timeout at the boundary, not core logic
        while (left := deadline - time.monotonic()) > 0:
            waitset.wait(duration(seconds=left))
            for sample in reader.take(N=64):
                if not isinstance(sample, JointState) or len(sample.position) != len(sample.name):
                    continue  # a writer's notice, or a JointState of efforts only
                measured = dict(zip(sample.name, sample.position, strict=True))
                missing = [name for name in moved if name not in measured]
                if not missing:
                    return measured, []
        return None, missing

    def _checked(self, measured: dict[str, float]) -> tuple[float, ...]:
        for spec in self.joints:
            value = measured[spec.name]
            if not (math.isfinite(value) and spec.lower <= value <= spec.upper):
                raise ValueError(
                    f"{self.joint_states_topic}: {spec.name} stands at {value:g}, outside its limits "
                    f"[{spec.lower:g}, {spec.upper:g}]: move it inside before starting"
                )
        return tuple(measured[spec.name] for spec in self.joints)

    def start(self, pose: Sequence[float] | None, clock: Clock | None) -> None:
        super().start(pose, clock)
        if clock is not None and self._twist_writer is not None and self._watchdog is None:
            self._watchdog = threading.Thread(
                target=self._watch, name="masquerade-ros2-watchdog", daemon=True
            )
            self._watchdog.start()

    def send(self, command: JointCommand) -> None:
        with self._lock:
            super().send(command)

    def _forward(self, command: JointCommand) -> None:
        step = HOLD if self._last is None else min(command.t - self._last.t, HOLD)
        if self.base_yaw is not None:
            self._twist(self._yaw_velocity(command))
        for topic, names in self.trajectories.items():
            keep = [i for i, name in enumerate(command.names) if name in names]
            if keep:  # a JTC refuses a trajectory without joints
                joints = JointCommand(
                    command.t,
                    tuple(command.names[i] for i in keep),
                    tuple(command.positions[i] for i in keep),
                    (),
                    (),
                )
                self._trajectory_writers[topic].write(joint_trajectory(joints, step, self.frame_id))
        self._last = command

    def _yaw_velocity(self, command: JointCommand) -> float:
        """The base's yaw velocity in a checked command: its declared velocity, else the step's (a
        command without velocities); 0 when the command leaves the base out (it holds still)."""
        if self.base_yaw not in command.names:
            return 0.0
        i = command.names.index(self.base_yaw)
        if command.velocities:
            return command.velocities[i]
        if self._last is None or self.base_yaw not in self._last.names:
            return 0.0
        spec = self.guard.joints[self.base_yaw]
        previous = self._last.positions[self._last.names.index(self.base_yaw)]
        velocity = (command.positions[i] - previous) / (command.t - self._last.t)
        return min(max(velocity, -spec.max_velocity), spec.max_velocity)

    def _twist(self, yaw_velocity: float) -> None:
        if self._twist_writer is not None:
            twist = base_twist(yaw_velocity)
            self._twist_writer.write(
                TwistStamped(header=Header(frame_id=self.frame_id), twist=twist) if self._stamped else twist
            )
            self._turning = yaw_velocity != 0.0

    def _stop_base(self) -> None:
        if self.base_yaw is not None:
            self._twist(0.0)
            self.guard.stopped([self.base_yaw])

    def _refused(self, command: JointCommand) -> None:
        self._stop_base()

    def _watch(self) -> None:
        """Stop the base once the commands stop (`HOLD` s on the guard's clock): a position-
        controlled joint holds its last point by itself, a base keeps turning."""
        while not self._closing.wait(HOLD / 4):
            with self._lock:
                if self._turning and self.guard.holding():
                    self._stop_base()

    def _show(self, face: FaceCommand) -> None:
        assert self._face_writer is not None
        self._face_writer.write(String(data=face.face))

    def _close(self) -> None:
        self._closing.set()
        if self._watchdog is not None:
            self._watchdog.join()
        with self._lock:
            if self._twist_writer is not None:
                self._twist(0.0)
                self._twist_writer.wait_for_acks(duration(seconds=CLOSE_TIMEOUT))
            # cyclonedds deletes a DDS entity (and its children) once Python drops the last reference.
            self._trajectory_writers = {}
            self._twist_writer = self._face_writer = None
            self._participant = None
            self._domain = None
