"""The limit check at the driver boundary: out-of-limit values are clamped and reported, NaN rejected."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers import LimitGuard, LimitViolation, open_driver
from masquerade.drivers.sim import SimDriver

NAMES = ("waist_yaw", "head_pan", "r_shoulder")


def command(
    t: float, positions: tuple[float, ...], velocities: tuple[float, ...] = (0.0, 0.0, 0.0)
) -> JointCommand:
    return JointCommand(t, NAMES, positions, velocities, (0.0, 0.0, 0.0))


def test_a_command_inside_the_limits_passes_unchanged(joints: tuple[JointSpec, ...]) -> None:
    guard = LimitGuard(joints)
    inside = command(0.0, (0.5, -0.2, -1.0), (1.0, -2.0, 0.5))
    assert guard.check(inside) is inside
    assert guard.clamped == guard.rejected == 0 and not guard.counts


def test_positions_and_velocities_past_the_limits_are_clamped_and_reported(
    joints: tuple[JointSpec, ...],
) -> None:
    reports: list[LimitViolation] = []
    guard = LimitGuard(joints, reports.append)
    safe = guard.check(JointCommand(0.0, NAMES, (3.0, -0.9, 0.2), (-5.0, 1.0, 9.0), (0.0, 20.0, -7.0)))
    assert safe is not None
    assert safe.positions == (1.0, -0.5, 0.2)
    assert safe.velocities == (-2.0, 1.0, 1.5)
    assert safe.accelerations == (0.0, 10.0, -6.0)
    assert guard.clamped == 1
    assert guard.counts == {"position": 2, "velocity": 2, "acceleration": 2}
    first = reports[0]
    assert (first.joint, first.kind, first.value, first.limit, first.action) == (
        "waist_yaw",
        "position",
        3.0,
        1.0,
        "clamped",
    )
    assert "waist_yaw" in str(first) and "clamped" in str(first)


@pytest.mark.parametrize(
    "bad",
    [
        JointCommand(1.0, NAMES, (0.1, math.nan, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
        JointCommand(1.0, NAMES, (0.1, 0.0, 0.0), (math.inf, 0.0, 0.0), (0.0, 0.0, 0.0)),
        JointCommand(1.0, NAMES, (0.1, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, -math.nan)),
        JointCommand(math.nan, NAMES, (0.1, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
    ],
)
def test_nan_or_infinite_values_reject_the_whole_command(
    joints: tuple[JointSpec, ...], bad: JointCommand
) -> None:
    reports: list[LimitViolation] = []
    sim = SimDriver(joints, reports.append)
    sim.send(command(0.0, (0.3, 0.1, -0.4)))
    sim.send(bad)
    assert sim.state().positions == (0.3, 0.1, -0.4)  # the robot keeps its last safe command
    assert sim.state().t == 0.0
    assert sim.guard.rejected == 1 and sim.guard.counts == {"not_finite": 1}
    assert [r.action for r in reports] == ["rejected"]
    assert "not a finite number" in str(reports[0])


def test_unknown_joints_mismatched_lengths_and_time_going_back_are_rejected(
    joints: tuple[JointSpec, ...],
) -> None:
    guard = LimitGuard(joints)
    assert guard.check(JointCommand(0.0, ("elbow",), (0.0,), (0.0,), (0.0,))) is None
    assert guard.check(JointCommand(0.0, NAMES, (0.0, 0.0), (), ())) is None
    assert guard.check(JointCommand(0.0, ("head_pan", "head_pan"), (0.0, 0.0), (), ())) is None
    assert guard.check(command(1.0, (0.0, 0.0, 0.0))) is not None
    assert guard.check(command(1.0, (0.0, 0.0, 0.0))) is None
    assert guard.counts == {"unknown_joint": 1, "malformed": 2, "time": 1}


def test_a_jump_faster_than_max_velocity_is_limited_to_a_reachable_step(
    joints: tuple[JointSpec, ...],
) -> None:
    guard = LimitGuard(joints)
    guard.check(command(0.0, (0.0, 0.0, 0.0)))
    jump = guard.check(command(0.01, (0.9, 0.0, 0.0)))  # 90 rad/s asked, 2 rad/s allowed
    assert jump is not None
    assert jump.positions[0] == pytest.approx(2.0 * 0.01 * 1.02, abs=1e-8)
    assert guard.counts == {"step": 1}
    # A trajectory sampled at exactly max velocity is not touched.
    ramp = [
        guard.check(command(0.01 * k, (jump.positions[0] + 0.02 * (k - 1), 0.0, 0.0))) for k in range(2, 30)
    ]
    assert all(r is not None for r in ramp) and guard.counts == {"step": 1}


def test_limits_must_be_finite_and_ordered() -> None:
    with pytest.raises(ValueError, match="finite"):
        LimitGuard([JointSpec("a", 1.0, -1.0, 1.0, 1.0, 1.0)])
    with pytest.raises(ValueError, match="finite"):
        LimitGuard([JointSpec("a", -1.0, 1.0, math.inf, 1.0, 1.0)])
    with pytest.raises(ValueError, match="twice"):
        LimitGuard([JointSpec("a", -1.0, 1.0, 1.0, 1.0, 1.0)] * 2)


finite_or_not = st.floats(allow_nan=True, allow_infinity=True, width=64)


@settings(max_examples=300, deadline=None)
@given(
    steps=st.lists(
        st.tuples(
            st.floats(min_value=1e-4, max_value=0.5),
            st.tuples(finite_or_not, finite_or_not, finite_or_not),
            st.tuples(finite_or_not, finite_or_not, finite_or_not),
        ),
        min_size=1,
        max_size=20,
    )
)
def test_nothing_outside_the_limits_ever_leaves_the_guard(
    steps: list[tuple[float, tuple[float, ...], tuple[float, ...]]],
) -> None:
    specs = (
        JointSpec("waist_yaw", -1.0, 1.0, 2.0, 8.0, 50.0),
        JointSpec("head_pan", -0.5, 0.5, 3.0, 10.0, 80.0),
        JointSpec("r_shoulder", -2.0, 0.5, 1.5, 6.0, 40.0),
    )
    guard = LimitGuard(specs)
    t = 0.0
    previous: tuple[float, float] | None = None
    for dt, positions, velocities in steps:
        t += dt
        safe = guard.check(command(t, positions, velocities))
        if safe is None:
            assert not all(math.isfinite(x) for x in positions + velocities)
            continue
        for spec, p, v in zip(specs, safe.positions, safe.velocities, strict=True):
            assert spec.lower <= p <= spec.upper
            assert abs(v) <= spec.max_velocity
        if previous is not None:
            assert abs(safe.positions[0] - previous[1]) <= 2.0 * (safe.t - previous[0]) * 1.02 + 2e-9
        previous = (safe.t, safe.positions[0])


@pytest.mark.parametrize("spec", ["sim", "record:{tmp}/r.jsonl", "stream:ws://127.0.0.1:0", "ros2"])
def test_every_driver_checks_its_commands(
    spec: str, joints: tuple[JointSpec, ...], tmp_path, monkeypatch
) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", "211")
    reports: list[LimitViolation] = []
    with open_driver(spec.format(tmp=tmp_path), joints, reports.append) as driver:
        driver.send(command(0.0, (5.0, 0.0, 0.0)))
        driver.send(command(0.1, (math.nan, 0.0, 0.0)))
        driver.show_face(FaceCommand(0.1, "smile", "😊"))
        state = driver.state()
    assert state.positions == (1.0, 0.0, 0.0) and state.face == "smile"
    assert [(r.kind, r.action) for r in reports] == [("position", "clamped"), ("not_finite", "rejected")]
