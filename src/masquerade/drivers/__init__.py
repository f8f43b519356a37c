"""Where joint commands and faces go: sim, record:FILE, stream:ws://HOST:PORT, ros2.

Every driver checks every command against the robot's joint limits first (`LimitGuard`), so a
robot never receives a value outside them. Open one with `open_driver(spec, joints)`.
"""

from masquerade.drivers.base import Driver, RobotDriver, RobotState
from masquerade.drivers.registry import DRIVERS, open_driver
from masquerade.drivers.safety import LimitGuard, LimitViolation

__all__ = ["DRIVERS", "Driver", "LimitGuard", "LimitViolation", "RobotDriver", "RobotState", "open_driver"]
