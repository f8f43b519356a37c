"""The limit check at the driver boundary, judged as the robot executes commands.

Invalid targets (out of range, NaN, bad time stamps) are refused; moves the robot cannot make in
the time it gets are replaced by the limit-respecting move toward them; each case is reported.
"""

from __future__ import annotations

import math

import pytest
from driver_clock import ManualClock
from hypothesis import given, settings
from hypothesis import strategies as st

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers import LimitGuard, LimitViolation, RobotState, open_driver
from masquerade.drivers.monitor import Arrival, speed_ratio
from masquerade.drivers.safety import HOLD
from masquerade.drivers.sim import SimDriver

NAMES = ("waist_yaw", "head_pan", "r_shoulder")


def seen(state: RobotState) -> JointCommand:
    """What the robot holds: its state as a command."""
    return JointCommand(state.t, state.names, state.positions, (), ())


def command(
    t: float, positions: tuple[float, ...], velocities: tuple[float, ...] = (0.0, 0.0, 0.0)
) -> JointCommand:
    return JointCommand(t, NAMES, positions, velocities, (0.0, 0.0, 0.0))


def test_a_command_inside_the_limits_passes_unchanged(joints: tuple[JointSpec, ...]) -> None:
    guard = LimitGuard(joints, start=(0.5, -0.2, -1.0))
    first = command(0.0, (0.5, -0.2, -1.0), (0.0, 0.0, 0.0))
    step = command(0.01, (0.5005, -0.2, -1.0), (0.05, 0.0, 0.0))
    assert guard.check(first) is first and guard.check(step) is step
    assert guard.limited == guard.rejected == 0 and not guard.counts


@pytest.mark.parametrize(
    ("bad", "kind"),
    [
        (command(0.01, (1000.0, 0.0, 0.0)), "position"),
        (command(0.01, (0.0, -0.51, 0.0)), "position"),
        (command(0.01, (0.0, 0.0, 0.0), (0.0, 3.5, 0.0)), "velocity"),
        (JointCommand(0.01, NAMES, (0.0, 0.0, 0.0), (), (0.0, 0.0, -7.0)), "acceleration"),
        (command(0.01, (0.1, math.nan, 0.0)), "not_finite"),
        (command(0.01, (0.1, 0.0, 0.0), (math.inf, 0.0, 0.0)), "not_finite"),
        (command(math.nan, (0.1, 0.0, 0.0)), "not_finite"),
    ],
)
def test_a_target_outside_the_limits_is_refused_whole_never_clamped(
    joints: tuple[JointSpec, ...], bad: JointCommand, kind: str
) -> None:
    reports: list[LimitViolation] = []
    sim = SimDriver(joints, reports.append)
    sim.send(command(0.0, (0.0, 0.0, 0.0)))
    sim.send(bad)
    assert sim.state().positions == (0.0, 0.0, 0.0) and sim.state().t == 0.0  # keeps its last command
    assert sim.guard.rejected == 1 and sim.guard.counts == {kind: 1}
    assert [r.action for r in reports] == ["rejected"] and "rejected" in str(reports[0])
    sim.send(command(0.02, (0.0, 0.0, 0.0)))
    assert sim.state().t == 0.02  # and takes the next good one


def test_unknown_joints_and_mismatched_lengths_are_rejected(joints: tuple[JointSpec, ...]) -> None:
    guard = LimitGuard(joints)
    assert guard.check(JointCommand(0.0, ("elbow",), (0.0,), (0.0,), (0.0,))) is None
    assert guard.check(JointCommand(0.0, NAMES, (0.0, 0.0), (), ())) is None
    assert guard.check(JointCommand(0.0, ("head_pan", "head_pan"), (0.0, 0.0), (), ())) is None
    assert guard.counts == {"unknown_joint": 1, "malformed": 2}


def test_a_time_stamp_leaping_ahead_or_going_back_is_refused_without_locking_the_robot_out(
    joints: tuple[JointSpec, ...], clock: ManualClock
) -> None:
    guard = LimitGuard(joints, clock=clock)
    start = clock.now
    assert guard.check(command(0.0, (0.0, 0.0, 0.0))) is not None
    clock.now = start + 0.01
    assert guard.check(command(1e9, (0.0, 0.0, 0.0))) is None  # leaps ahead of the wall clock
    clock.now = start + 0.02
    assert guard.check(command(0.02, (0.0, 0.0, 0.0))) is not None
    clock.now = start + 0.03
    assert guard.check(command(0.01, (0.0, 0.0, 0.0))) is None  # goes back
    clock.now = start + 0.04
    assert guard.check(command(0.015, (0.0, 0.0, 0.0))) is not None  # a restarted clock is followed
    assert guard.counts == {"leap": 1, "time": 1}


def test_the_first_command_is_judged_from_the_robots_known_state(
    joints: tuple[JointSpec, ...], clock: ManualClock
) -> None:
    reports: list[LimitViolation] = []
    guard = LimitGuard(joints, reports.append, clock=clock)
    first = guard.check(command(0.0, (1.0, 0.0, 0.0)))  # rest → the upper limit, at once
    assert first is not None and first.positions[0] == 0.0
    clock.now += 0.01
    second = guard.check(command(0.01, (1.0, 0.0, 0.0)))
    assert second is not None and 0.0 < second.positions[0] <= 8.0 * 0.01 * 0.01 + 1e-12
    assert [(r.kind, r.action) for r in reports] == [("velocity", "limited")] * 2


def test_acceleration_between_commands_is_limited(joints: tuple[JointSpec, ...], clock: ManualClock) -> None:
    guard = LimitGuard(joints, clock=clock)
    guard.check(command(0.0, (0.0, 0.0, 0.0)))
    clock.now += 0.01
    # 1.2 rad/s after 10 ms at rest: 120 rad/s² for a joint allowed 8
    limited = guard.check(command(0.01, (0.012, 0.0, 0.0), (1.2, 0.0, 0.0)))
    assert limited is not None
    assert limited.positions[0] == pytest.approx(8.0 * 0.01 * 0.01)
    assert abs(limited.velocities[0]) <= 8.0 * 0.01 + 1e-9 and abs(limited.accelerations[0]) <= 8.0
    assert guard.counts == {"acceleration": 1}


def ramp(joints: tuple[JointSpec, ...], t: float) -> JointCommand:
    """waist_yaw from rest to max velocity at max acceleration, then on at max velocity."""
    spec = joints[0]
    t_ramp = spec.max_velocity / spec.max_acceleration
    if t <= t_ramp:
        x, v = 0.5 * spec.max_acceleration * t * t - 0.9, spec.max_acceleration * t
    else:
        x, v = (
            0.5 * spec.max_acceleration * t_ramp**2 - 0.9 + spec.max_velocity * (t - t_ramp),
            spec.max_velocity,
        )
    return JointCommand(t, NAMES, (min(x, 1.0), 0.0, 0.0), (v, 0.0, 0.0), (0.0, 0.0, 0.0))


def test_a_trajectory_at_the_limits_passes_on_a_jittery_clock(
    joints: tuple[JointSpec, ...], clock: ManualClock
) -> None:
    guard = LimitGuard(joints, clock=clock, start=(-0.9, 0.0, 0.0))
    start = clock.now
    for k in range(60):
        clock.now = start + 0.01 * k + (0.004 if k % 3 == 1 else 0.0)  # every third tick 4 ms late
        given = ramp(joints, 0.01 * k)
        assert guard.check(given) is given
    assert not guard.counts


def test_a_burst_after_a_freeze_is_not_caught_up(joints: tuple[JointSpec, ...], clock: ManualClock) -> None:
    sim_like = SimDriver(joints)
    sim_like.start((-0.9, 0.0, 0.0), clock)
    start = clock.now
    arrivals = []
    for k in range(30):
        clock.now = start + 0.01 * k
        sim_like.send(ramp(joints, 0.01 * k))
        arrivals.append(Arrival(clock.now, seen(sim_like.state())))
    clock.now += 3.0  # frozen: the commands for those 3 s come at once
    assert sim_like.state().velocities == (0.0, 0.0, 0.0)  # a silent robot is taken to stand still
    for k in range(30, 330):
        clock.now += 1e-5
        sim_like.send(ramp(joints, 0.01 * k))
        arrivals.append(Arrival(clock.now, seen(sim_like.state())))
    for k in range(330, 400):
        clock.now += 0.01
        sim_like.send(ramp(joints, 0.01 * k))
        arrivals.append(Arrival(clock.now, seen(sim_like.state())))
    assert sim_like.guard.limited > 300
    assert speed_ratio(arrivals, joints) <= 1.1


def test_a_robot_silent_past_hold_reports_a_standstill(
    joints: tuple[JointSpec, ...], clock: ManualClock
) -> None:
    sim = SimDriver(joints)
    sim.start(None, clock)
    sim.send(command(0.0, (0.0, 0.0, 0.0)))
    clock.now += 0.01
    sim.send(command(0.01, (0.0005, 0.0, 0.0), (0.05, 0.0, 0.0)))
    assert sim.state().velocities[0] == 0.05
    clock.now += HOLD * 1.5
    assert sim.state().velocities == (0.0, 0.0, 0.0) and sim.state().positions[0] == 0.0005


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
            st.sampled_from([0.0, 1e-4, 0.003, 0.01, 0.01, 0.01, 0.05, 0.3, 2.0]),  # wall-clock step
            st.floats(min_value=-0.5, max_value=0.5),  # stamp step
            st.tuples(finite_or_not, finite_or_not, finite_or_not),
            st.tuples(finite_or_not, finite_or_not, finite_or_not),
        ),
        min_size=1,
        max_size=60,
    )
)
def test_nothing_outside_the_limits_ever_reaches_the_robot_on_the_wall_clock(
    steps: list[tuple[float, float, tuple[float, ...], tuple[float, ...]]],
) -> None:
    specs = (
        JointSpec("waist_yaw", -1.0, 1.0, 2.0, 8.0, 50.0),
        JointSpec("head_pan", -0.5, 0.5, 3.0, 10.0, 80.0),
        JointSpec("r_shoulder", -2.0, 0.5, 1.5, 6.0, 40.0),
    )
    clock = ManualClock()
    sim = SimDriver(specs)
    sim.start(None, clock)
    t = 0.0
    arrivals = [Arrival(clock.now, seen(sim.state()))]
    for wall, stamp, positions, velocities in steps:
        clock.now += wall
        t += stamp
        sim.send(command(t, positions, velocities))
        state = sim.state()
        for spec, p, v in zip(specs, state.positions, state.velocities, strict=True):
            assert spec.lower <= p <= spec.upper
            assert abs(v) <= spec.max_velocity
        arrivals.append(Arrival(clock.now, seen(state)))
    assert speed_ratio(arrivals, specs) <= 1.1


@pytest.mark.parametrize("spec", ["sim", "record:{tmp}/r.jsonl", "stream:ws://127.0.0.1:0", "ros2"])
def test_every_driver_checks_its_commands(
    spec: str, joints: tuple[JointSpec, ...], tmp_path, monkeypatch
) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", "211")
    reports: list[LimitViolation] = []
    with open_driver(spec.format(tmp=tmp_path), joints, reports.append, assume_rest=True) as driver:
        driver.send(command(0.0, (5.0, 0.0, 0.0)))
        driver.send(command(0.1, (math.nan, 0.0, 0.0)))
        driver.send(command(0.2, (0.5, 0.0, 0.0)))
        driver.show_face(FaceCommand(0.1, "smile", "😊"))
        state = driver.state()
    assert state.positions[0] < 0.5 and state.face == "smile"
    assert [(r.kind, r.action) for r in reports] == [
        ("position", "rejected"),
        ("not_finite", "rejected"),
        ("velocity", "limited"),
    ]
