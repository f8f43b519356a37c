"""Open a robot driver from a spec string, importing a backend's library only when it is used.

Specs: `sim`, `record:FILE`, `stream` or `stream:ws://HOST:PORT` (default ws://127.0.0.1:8765;
port 0 picks a free one), `ros2` or `ros2:/NAMESPACE` (the ROS namespace the robot config's relative
`ros2` topics resolve in, default /). The stream driver listens on loopback unless given another
address, and then warns. `stream` and `ros2` are real robots: their limits are judged on the wall
clock.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING
from urllib.parse import urlsplit

from masquerade.actions.commands import JointSpec
from masquerade.drivers.base import Driver
from masquerade.drivers.safety import Clock, ViolationCallback
from masquerade.errors import InputError, require_extra
from masquerade.network import warn_if_exposed
from masquerade.registry import Registry

if TYPE_CHECKING:
    from masquerade.actions.robot_config import RobotConfig

Opener = Callable[[str, Sequence[JointSpec], ViolationCallback | None, "RobotConfig | None"], Driver]
"""Opens a driver from the spec's argument, the robot's joints, the violation callback and the
robot config (None: a bare list of joints, the drivers' defaults)."""


def _sim(
    argument: str, joints: Sequence[JointSpec], on_violation: ViolationCallback | None, _: object
) -> Driver:
    from masquerade.drivers.sim import SimDriver

    if argument:
        raise InputError(f"driver sim takes no argument, got {argument!r}")
    return SimDriver(joints, on_violation)


def _record(
    argument: str, joints: Sequence[JointSpec], on_violation: ViolationCallback | None, _: object
) -> Driver:
    from masquerade.drivers.record import RecordDriver

    if not argument:
        raise InputError("driver record needs a file: record:FILE.jsonl")
    try:
        return RecordDriver(argument, joints, on_violation)
    except OSError as error:
        raise InputError(f"{argument}: cannot write: {error.strerror}") from None


def _stream(
    argument: str, joints: Sequence[JointSpec], on_violation: ViolationCallback | None, _: object
) -> Driver:
    stream = require_extra("masquerade.drivers.stream", "stream", "the stream driver")
    default_port = stream.DEFAULT_PORT
    url = urlsplit(argument or f"ws://127.0.0.1:{default_port}")
    try:
        port = url.port if url.port is not None else default_port
    except ValueError:
        raise InputError(f"driver stream: bad port in {argument!r}") from None
    if url.scheme != "ws" or not url.hostname or url.path not in ("", "/"):
        raise InputError(f"driver stream wants ws://HOST:PORT, got {argument!r}")
    warn_if_exposed("the stream driver", url.hostname)
    try:
        driver: Driver = stream.StreamDriver(joints, url.hostname, port, on_violation)
        return driver
    except OSError as error:
        raise InputError(str(error)) from None


def _ros2(
    argument: str,
    joints: Sequence[JointSpec],
    on_violation: ViolationCallback | None,
    robot: RobotConfig | None,
) -> Driver:
    ros2 = require_extra("masquerade.drivers.ros2", "ros2", "the ros2 driver")
    from cyclonedds.core import DDSException

    namespace = argument or ros2.DEFAULT_NAMESPACE
    parts = [part for part in namespace.split("/") if part]
    if not namespace.startswith("/") or not all(part.isidentifier() for part in parts):
        raise InputError(f"driver ros2 wants a ROS namespace such as /masquerade, got {argument!r}")
    base_yaw = robot.heading.joint if robot is not None and robot.heading.by == "base" else None
    try:
        driver: Driver = ros2.Ros2Driver(
            joints,
            namespace,
            topics=None if robot is None else robot.ros2,
            base_yaw=base_yaw,
            on_violation=on_violation,
        )
        return driver
    except DDSException as error:
        raise InputError(f"driver ros2: Cyclone DDS refused: {error}") from None


DRIVERS: Registry[Opener] = Registry(
    "driver",
    {"sim": _sim, "record": _record, "stream": _stream, "ros2": _ros2},
    "sim, record:FILE, stream:ws://HOST:PORT, ros2",
)
REAL_ROBOTS = frozenset({"stream", "ros2"})
"""Drivers whose robot executes commands as they arrive: their limits are judged on the wall clock."""


def open_driver(
    spec: str,
    joints: Sequence[JointSpec],
    on_violation: ViolationCallback | None = None,
    *,
    rest: Sequence[float] | None = None,
    clock: Clock = time.monotonic,
    robot: RobotConfig | None = None,
    assume_rest: bool = False,
) -> Driver:
    """The driver a spec names (`sim`, `record:FILE`, `stream:ws://HOST:PORT`, `ros2[:/NAMESPACE]`).

    `on_violation` is called with every `LimitViolation` (limited or rejected command); the
    driver's `guard` counts them either way. The robot starts where the driver measures it
    (`Driver.measure`: ros2 reads it, and refuses to start a robot it cannot read); a driver that
    cannot measure, or `assume_rest`, takes it to stand at `rest` (default: zero). `clock` is the
    wall clock a real robot is judged on; `robot` is the config of the robot the joints are (the
    ros2 driver's topics and whether the base turns).
    """
    name, _, argument = spec.partition(":")
    opener = DRIVERS.get(name, spec)
    try:
        driver = opener(argument, joints, on_violation, robot)
    except ValueError as error:
        raise InputError(f"driver {name}: {error}") from None
    try:
        measured = None if assume_rest else driver.measure()
        driver.start(rest if measured is None else measured, clock if name in REAL_ROBOTS else None)
    except ValueError as error:
        driver.close()
        raise InputError(f"driver {name}: {error}") from None
    return driver
