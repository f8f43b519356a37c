"""Transitions and the streaming player, judged by numerical derivatives of 1 kHz samples."""

from __future__ import annotations

import copy
import random
from pathlib import Path

import numpy as np
import pytest
import yaml

from masquerade.actions import stage
from masquerade.actions.clips import Clip
from masquerade.actions.library import ActionLibrary
from masquerade.actions.player import ActionPlayer
from masquerade.actions.robot import RobotModel, load_robot
from masquerade.actions.stage import Actions, Outcome
from masquerade.actions.transitions import Playing, RoutePlanner, Stretch, Transition, TransitionPlanner

RATE = 1000.0
SLACK = 1.02  # finite differences of a piecewise-polynomial profile, a little over the exact peak


def assert_inside_limits(robot: RobotModel, positions: np.ndarray) -> None:
    """Positions (T, N) sampled at RATE: p, v, a and jerk by differences all inside the limits."""
    h = 1.0 / RATE
    assert np.all(positions >= robot.lower - 1e-9) and np.all(positions <= robot.upper + 1e-9)
    velocity = np.diff(positions, axis=0) / h
    acceleration = np.diff(velocity, axis=0) / h
    jerk = np.diff(acceleration, axis=0) / h
    for values, limit, name in (
        (velocity, robot.max_velocity, "velocity"),
        (acceleration, robot.max_acceleration, "acceleration"),
        (jerk, robot.max_jerk, "jerk"),
    ):
        worst = np.max(np.abs(values) / limit, axis=0)
        assert np.all(worst <= SLACK), f"{name}: {dict(zip(robot.joint_names, worst.round(3), strict=True))}"


def test_random_transitions_at_1khz_stay_inside_every_limit(library: ActionLibrary) -> None:
    rng = random.Random(5)
    robot = library.robot
    planner = TransitionPlanner(robot, control_rate=RATE)
    names = library.motion_names
    for _ in range(40):
        source, target = rng.sample(names, 2)
        yaw_from, yaw_to = rng.randrange(7), rng.randrange(7)
        first, second = library.clip(source, yaw_from), library.clip(target, yaw_to)
        start = rng.uniform(0.0, first.duration)
        transition = planner.plan(first.state(start), second.state(0.0))
        # the clip before, the transition and the clip after, on one 1 kHz grid
        before = [first.state(start - k / RATE)[0] for k in range(3, 0, -1)]
        during = [transition.state(k / RATE)[0] for k in range(round(transition.duration * RATE))]
        after = [second.state(k / RATE)[0] for k in range(4)]
        assert_inside_limits(robot, np.array(before + during + after))


def test_transition_meets_the_next_clip_in_position_and_velocity(library: ActionLibrary) -> None:
    planner = TransitionPlanner(library.robot)
    look = library.clip("look_around", 3)  # a loop: its start moves
    transition = planner.plan(library.clip("cry", 1).state(2.0), look.state(0.0))
    end = transition.state(transition.duration)
    for got, want in zip(end, look.state(0.0), strict=True):
        assert np.allclose(got, want, atol=1e-6)
    assert transition.duration == pytest.approx(round(transition.duration * 100) / 100)  # whole ticks
    assert np.abs(look.state(0.0)[1]).max() > 0.05  # so the target velocity really is not zero


def test_player_streams_any_sequence_of_decisions(library: ActionLibrary) -> None:
    robot = library.robot
    player = ActionPlayer(library, control_rate=RATE)
    assert player.current_motion is None and not player.in_transition
    first = player.step(0.0)
    assert np.allclose(first.positions, robot.rest_pose) and first.names == robot.joint_names
    schedule = {
        0.1: ("small_bow", 3),
        0.9: ("wave_hand_big", 5),
        1.25: ("look_around", 1),
        9.0: ("cross_arms", 3),
    }
    positions, flags = [], []
    transition_end = 0.0
    for k in range(round(14.0 * RATE)):
        t = k / RATE
        if round(t, 6) in schedule:
            if round(t, 6) == 1.25:
                assert player.in_transition  # this decision lands halfway through the last transition
            transition_end = t + player.play(t, *schedule[round(t, 6)])
            assert player.current_motion == schedule[round(t, 6)][0]
        if t == 13.0:
            transition_end = t + player.rest(t)
            assert player.current_motion is None
        command = player.step(t)
        positions.append(command.positions)
        flags.append((t, player.in_transition, transition_end))
    assert_inside_limits(robot, np.array(positions))
    assert all(inside == (t < end) for t, inside, end in flags)
    assert np.allclose(player.step(20.0).positions, robot.rest_pose, atol=1e-9)


def test_looping_clip_loops_and_others_hold(library: ActionLibrary) -> None:
    player = ActionPlayer(library)
    duration = player.play(0.0, "standstill", 3)
    loop = library.clip("standstill", 3)
    a = player.step(duration + 0.5).positions
    b = player.step(duration + 0.5 + loop.duration).positions
    assert np.allclose(a, b, atol=1e-9)
    duration = player.play(30.0, "yawn", 3)
    yawn = library.clip("yawn", 3)
    held = player.step(30.0 + duration + yawn.duration + 3.0)
    assert np.allclose(held.positions, yawn.keyframes[-1]) and not any(held.velocities)


def test_the_check_catches_a_transition_that_would_leave_the_limits(pointer: RobotModel) -> None:
    """Free ruckig ignores position limits: a state that cannot stop in time must be reported."""
    from masquerade.actions.check import transition_problems

    zeros = np.zeros(4)
    rushing = pointer.rest_pose.copy()
    rushing[1] = pointer.upper[1] - 0.01  # nod almost at its limit...
    velocity = zeros.copy()
    velocity[1] = 1.4  # ...and still moving toward it
    transition = TransitionPlanner(pointer).plan(
        (rushing, velocity, zeros), (pointer.rest_pose, zeros, zeros)
    )
    assert transition.position_range()[1][1] > pointer.upper[1]
    assert "position nod" in transition_problems(pointer, transition, 100.0)


def test_a_state_where_ruckigs_discrete_synchronisation_fails_is_still_planned(robot: RobotModel) -> None:
    # found by a random search: half-way through a transition toward a turned rest pose, ruckig's
    # step 2 fails for whole-tick durations (it stopped `masquerade evaluate` once)
    start = (
        np.array([0.3490721243856537, -5.019189430218243e-06, -1.882196036331928e-05, -1.8821960363318846e-05,
                  3.764392072664029e-05, 0.12003764392072663, -5.019189430217376e-05, 0.30005019189430215,
                  3.764392072664896e-05, 0.12003764392072663, -5.019189430216683e-05, 0.30005019189430215]),
        np.array([-0.0020689813340658844, 0.0016551850672529844, 0.006206944002198679, 0.006206944002198664,
                  -0.012413888004397742, -0.012413888004397106, 0.01655185067252868, -0.01655185067252868,
                  -0.01241388800439874, -0.012413888004397258, 0.016551850672527794, -0.01655185067252868]),
        np.array([0.4548605647960963, -0.3638884518368779, -1.3645816943882947, -1.3645816943882805,
                  2.729163388776587, 2.7291633887765427, -3.6388845183687835, 3.6388845183687835,
                  2.729163388776587, 2.7291633887765627, -3.6388845183687843, 3.6388845183687835]),
    )  # fmt: skip
    target = (robot.rest_pose.copy(), np.zeros(12), np.zeros(12))
    target[0][robot.heading_index] = -0.34906585039886584
    transition = TransitionPlanner(robot, 100.0).plan(start, target)
    np.testing.assert_allclose(transition.state(transition.duration)[0], target[0], atol=1e-9)
    np.testing.assert_allclose(transition.state(0.0)[0], start[0], atol=1e-9)


def test_a_synchronised_profile_that_would_swing_past_a_limit_is_planned_again(pointer: RobotModel) -> None:
    """Stretched to the slowest joint's time, a joint's profile may swing past its target and past a
    limit (here the nod, past 0.5 rad); unsynchronised where it need not arrive moving, it brakes
    inside."""
    zeros = np.zeros(4)
    start = (np.array([-1.086, 0.368, 0.72, 1.609]), np.array([0.047, 0.771, -0.379, 0.234]), zeros)
    target = (np.array([0.813, -0.475, 1.191, 0.389]), zeros, zeros)
    planner = TransitionPlanner(pointer)
    low, high = planner.plan(start, target).position_range()
    assert np.all(low >= pointer.lower) and np.all(high <= pointer.upper)
    ruckig = pytest.importorskip("ruckig")
    planner._input.synchronization = ruckig.Synchronization.Time
    synchronised = planner._transition(target)
    assert not planner._inside(synchronised)  # the case is real: synchronised, it leaves the limits


def test_a_motion_no_clear_way_leads_to_is_not_started_but_the_rest_always_is(
    library: ActionLibrary, robot: RobotModel, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """With a margin so wide that every pose counts as touching, the stage refuses every motion and
    the one playing goes on; the watchdog's rest still moves."""
    config = yaml.safe_load(robot.config_path.read_text())
    config["urdf"] = str(robot.urdf_path)
    config["collision_margin"] = 0.3
    (tmp_path / "wide.yaml").write_text(yaml.safe_dump(config))
    wide = load_robot(tmp_path / "wide.yaml")
    assert wide.collisions(wide.rest_pose)
    touchy = copy.copy(library)
    touchy.robot = wide
    actions = Actions(touchy, plan_lead=0.0)  # the whole search at once
    outcome = actions.play(0.0, "wave_hand_big", 3)
    assert outcome.motion is None and outcome.problem is not None and "touches the body" in outcome.problem
    assert actions.player.current_motion is None
    assert np.allclose(actions.player.step(1.0).positions, robot.rest_pose)  # still at rest
    free = Actions(library)
    assert free.play(0.0, "wave_hand_big", 3).motion is not None  # the same choice, with the real margin
    assert actions.rest(2.0) >= 0.0
    # a search longer than a motion gets at once: the answer comes when it is found, on time or late
    monkeypatch.setattr(stage, "AT_ONCE", 4)
    later = Actions(touchy)
    assert later.play(0.0, "wave_hand_big", 3) == Outcome()
    assert later.due(later.plan_lead) == Outcome()  # still searching: nothing starts, nothing is said
    later.search(lambda: True)
    refused = later.due(later.plan_lead + 0.5)
    assert refused.problem is not None and "touches the body" in refused.problem


def test_a_way_found_late_is_taken_from_a_robot_standing_still_else_searched_again(
    library: ActionLibrary, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Found after its motion was due, a way from the rest pose is taken from the robot still
    there. Push's way from the moving wave is not: the robot has moved on, so it is searched for
    again from later, with twice the lead, and starts then. A motion whose searches are all late is
    not played, and the push goes on."""
    monkeypatch.setattr(stage, "AT_ONCE", 0)
    actions = Actions(library)
    lead = actions.plan_lead
    assert actions.play(0.0, "wave_hand_big", 0.0) == Outcome()
    assert actions.due(lead) == Outcome()  # not found yet: the robot stays at rest
    actions.search(lambda: True)
    waved = actions.due(lead + 0.5).motion
    wave = RoutePlanner(library.robot).plan(
        actions.player.state(0.0), library.clip("wave_hand_big", 3).state(0.0)
    )
    assert (
        waved is not None
        and waved.t == pytest.approx(lead + 0.5)
        and waved.duration == pytest.approx(wave.duration)
    )
    assert actions.play(5.0, "push_away", 0.0) == Outcome()
    assert actions.due(5.0 + lead) == Outcome()  # not found yet: the wave plays on
    actions.search(lambda: True)
    assert actions.due(5.0 + lead + 0.01) == Outcome()  # found from where the wave has gone on
    actions.search(lambda: True)
    again = 5.0 + lead + 0.01 + 2 * lead
    assert actions.due(again - 0.01) == Outcome()
    begun = actions.due(again).motion
    assert begun is not None and begun.t == pytest.approx(again) and begun.motion == "push_away"
    assert actions.player.current_motion == "push_away"

    late = again + begun.duration  # push has 5 s to play: it moves through every search
    assert actions.play(late, "wave_hand_big", 0.0) == Outcome()
    for searches in range(stage.LATE_SEARCHES):
        late += lead * 2**searches
        assert actions.due(late) == Outcome()
        actions.search(lambda: True)
        late += 0.01
        outcome = actions.due(late)
    assert (
        outcome.problem is not None and "3 searches for a way round the body were too late" in outcome.problem
    )
    assert actions.player.current_motion == "push_away"


def test_a_way_no_pass_from_mid_transition_clears_plays_the_transition_on_to_where_it_arrives(
    pointer: RobotModel, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The pointer's face may nod only over its raised arm (as if a low arm were in the way). Chosen
    while the arm is still rising to "raise", "nod" has no way clear from there: every way nods
    before the arm is up. The way to "raise" is played on to where it arrives, and nods from there."""
    lift, nod = pointer.joint_names.index("arm_lift"), pointer.joint_names.index("nod")
    raised = pointer.rest_pose.copy()
    raised[lift] = 1.5
    nodding = raised.copy()
    nodding[nod] = 0.4
    clips = {
        name: Clip.fit(name, np.array([0.0, 1.0]), np.array([pose, pose]), pointer)
        for name, pose in (("raise", raised), ("nod", nodding))
    }
    library = ActionLibrary(pointer, clips, yaw_offsets=(0.0,))
    real = pointer.collisions

    def arm_in_the_way(q: np.ndarray) -> list:
        return [*real(q), *([("face", "arm", 0.0)] if q[lift] < 1.4 and q[nod] > 0.05 else [])]

    monkeypatch.setattr(pointer, "collisions", arm_in_the_way)
    actions = Actions(library, plan_lead=0.0)
    rising = actions.play(0.0, "raise", 0.0).motion
    assert rising is not None
    chosen = round(rising.duration / 2, 2)
    assert actions.player.state(chosen)[1][lift] > 0.5  # the arm is rising fast
    assert (
        RoutePlanner(pointer)
        .plan(actions.player.state(chosen + 0.01), library.clip("nod", 0).state(0.0))
        .touching
    )
    nodded = actions.play(chosen, "nod", 0.0).motion
    assert nodded is not None and nodded.duration > rising.t + rising.duration - nodded.t
    commands = [actions.player.step(chosen + k / 100) for k in range(1, round(nodded.duration * 100) + 100)]
    arrived = rising.t + rising.duration
    for command in commands:
        assert not arm_in_the_way(np.array(command.positions))
        if command.t <= arrived:  # the way to raise, as it was
            assert command.positions[nod] == pytest.approx(pointer.rest_pose[nod])
    assert commands[-1].positions == pytest.approx(tuple(nodding))


def test_a_rest_whose_way_is_not_found_at_once_is_searched_as_a_motions_and_never_refused(
    library: ActionLibrary, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The stop's or the watchdog's rest, its way not found within the steps a way gets at once:
    the wave plays on while it is searched for, and the way starts when due. Searched too late
    every time, it is searched whole at the last, not refused."""
    actions = Actions(library)
    assert actions.play(0.0, "wave_hand_big", 0.0).motion is not None
    monkeypatch.setattr(stage, "AT_ONCE", 0)
    lead = actions.plan_lead
    assert actions.rest(3.0) is None and actions.waiting
    assert actions.due(3.0 + lead - 0.01) == Outcome() and actions.player.current_motion == "wave_hand_big"
    actions.search(lambda: True)
    rested = actions.due(3.0 + lead)
    assert rested.rest is not None and not actions.waiting and actions.player.current_motion is None
    end = 3.0 + lead + rested.rest
    assert actions.player.step(end).positions == pytest.approx(tuple(library.robot.rest_pose))
    assert actions.player.step(end - 0.1).positions != pytest.approx(tuple(library.robot.rest_pose))

    assert actions.play(10.0, "wave_hand_big", 0.0) == Outcome()
    actions.search(lambda: True)
    assert actions.due(10.0 + lead).motion is not None
    late = 12.0
    assert actions.rest(late) is None
    for searches in range(stage.LATE_SEARCHES):
        late += lead * 2**searches
        assert actions.due(late) == Outcome()
        actions.search(lambda: True)
        late += 0.01
        outcome = actions.due(late)  # found a tick too late, from the moving wave
    assert outcome.rest is not None and outcome.problem is None and actions.player.current_motion is None


def test_a_later_keyframes_direct_way_is_found_before_any_detour_from_one_nearer(
    robot: RobotModel, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The head may nod only once the right arm is up. Chosen while the arm rises, through a
    keyframe half way up, to the top, "nod" is clear directly only from the top, and no detour
    (43 on the default robot) clears it. The search takes the direct way from the top without
    trying the detours from half way: ARMAR-6's searches had tried about 90 at each keyframe."""
    arm, tilt = robot.joint_names.index("right_shoulder_pitch"), robot.joint_names.index("head_tilt")

    def pose(lift: float, nod: float = 0.0) -> np.ndarray:
        q = robot.rest_pose.copy()
        q[arm], q[tilt] = lift, nod
        return q

    rising = Clip.fit("rise", np.array([0.0, 1.0, 2.0]), np.array([pose(0.0), pose(0.6), pose(1.2)]), robot)
    nodding = Clip.fit("nod", np.array([0.0, 1.0]), np.array([pose(1.2, 0.3), pose(1.2, 0.3)]), robot)
    real, queries = robot.collisions, [0]

    def nod_into_the_arm(q: np.ndarray) -> list:
        queries[0] += 1
        return [*real(q), *([("head", "right_upper_arm", 0.0)] if q[tilt] > 0.05 and q[arm] < 1.1 else [])]

    monkeypatch.setattr(robot, "collisions", nod_into_the_arm)
    planner, target = RoutePlanner(robot), nodding.state(0.0)

    def searched(start: tuple, leaving: tuple[Playing, float] | None = None) -> tuple:
        queries[0] = 0
        return planner.plan(start, target, leaving), queries[0]

    from_now, now_queries = searched(rising.state(0.5))
    from_half_way, half_way_queries = searched(rising.state(1.0))
    assert from_now.touching and from_half_way.touching  # neither directly nor round the body
    found, found_queries = searched(rising.state(0.5), (Playing(rising), 0.5))
    assert found.touching is None and len(found.legs) == 2
    stretch, onward = found.legs
    assert isinstance(stretch, Stretch) and stretch.start + stretch.duration == pytest.approx(2.0)
    assert isinstance(onward, Transition)
    assert found_queries < now_queries + half_way_queries  # the detours from half way were not tried
