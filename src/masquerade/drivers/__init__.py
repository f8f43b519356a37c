"""Where joint commands and faces go: sim, record:FILE, stream:ws://HOST:PORT, ros2.

Every driver checks every command against the robot's joint limits first (`LimitGuard`), as the
robot executes it (on the wall clock for a real robot), so a robot never receives a command outside
them. Open one with `open_driver(spec, joints, rest=...)`; docs/safety.md has the whole model.
"""

from masquerade.drivers.base import Driver, RobotDriver, RobotState
from masquerade.drivers.registry import DRIVERS, open_driver
from masquerade.drivers.safety import LimitGuard, LimitViolation

__all__ = ["DRIVERS", "Driver", "LimitGuard", "LimitViolation", "RobotDriver", "RobotState", "open_driver"]
