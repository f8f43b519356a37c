"""A small robot for the driver tests: three joints with round limits."""

from __future__ import annotations

import os

import pytest
from driver_clock import ManualClock

from masquerade.actions.commands import JointSpec


@pytest.fixture
def joints() -> tuple[JointSpec, ...]:
    return (
        JointSpec("waist_yaw", -1.0, 1.0, max_velocity=2.0, max_acceleration=8.0, max_jerk=50.0),
        JointSpec("head_pan", -0.5, 0.5, max_velocity=3.0, max_acceleration=10.0, max_jerk=80.0),
        JointSpec("r_shoulder", -2.0, 0.5, max_velocity=1.5, max_acceleration=6.0, max_jerk=40.0),
    )


@pytest.fixture
def clock() -> ManualClock:
    return ManualClock()


@pytest.fixture
def domain(monkeypatch: pytest.MonkeyPatch) -> int:
    """A DDS domain apart from other test runs on this machine, the ros2 driver's by ROS_DOMAIN_ID."""
    domain = 120 + os.getpid() % 80
    monkeypatch.setenv("ROS_DOMAIN_ID", str(domain))
    monkeypatch.delenv("CYCLONEDDS_URI", raising=False)
    return domain
