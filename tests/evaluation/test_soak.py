"""The soak: a short one end to end through the CLI, and its checks catching what they must."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.drivers.base import RobotState
from masquerade.drivers.safety import LimitGuard
from masquerade.evaluation.soak import CheckedDriver, SoakWatch
from masquerade.events import DecisionEvent, FrameEvent
from masquerade.persona.presets import load_persona
from masquerade.vocabulary import default_vocabulary

JOINTS = (JointSpec("elbow", -1.0, 1.0, 2.0, 10.0, 100.0),)
OBSERVATION = "raised_hands=0;distance=far;gaze=gaze;hand_velocity=not_waving;approaching=static"


class StuckDriver:
    """A driver whose robot ends wherever it is told, limits or not (what the check must catch)."""

    def __init__(self) -> None:
        self.guard = LimitGuard(JOINTS)
        self._state = RobotState.at_rest(JOINTS)

    def send(self, command: JointCommand) -> None:
        self._state = self._state.after(command)

    def show_face(self, face: FaceCommand) -> None:
        pass

    def state(self) -> RobotState:
        return self._state

    def close(self) -> None:
        pass


def test_checked_driver_flags_a_robot_state_outside_the_limits():
    driver = CheckedDriver(StuckDriver(), JOINTS)
    driver.send(JointCommand(0.01, ("elbow",), (0.5,), (1.0,), (0.0,)))
    assert driver.violations == 0
    driver.send(JointCommand(0.02, ("elbow",), (1.5,), (1.0,), (0.0,)))
    driver.send(JointCommand(0.03, ("elbow",), (0.5,), (3.0,), (0.0,)))
    assert driver.commands == 3 and driver.violations == 2
    assert "position 1.5 outside limits" in driver.problems[0]
    assert "velocity or acceleration" in driver.problems[1]


def test_soak_watch_flags_invalid_decisions():
    vocabulary = default_vocabulary()
    database = load_persona("scrooge", vocabulary)
    state = database.states[0]
    watch = SoakWatch(database, vocabulary)
    good = DecisionEvent(
        1.0, state.name, state.name, state.motion, state.face, "observation", "p", OBSERVATION, "", 0
    )
    watch.on_event(FrameEvent(0.0, (), None))
    watch.on_event(good)
    watch.on_event(replace(good, state="dance"))
    watch.on_event(replace(good, face="smile" if state.face != "smile" else "cry"))
    watch.on_event(replace(good, observation="raised_hands=3"))
    assert (watch.decisions, watch.invalid) == (4, 3)
    assert "'dance'" in watch.problems[0] and "is not state" in watch.problems[1]
    assert "not in the vocabulary" in watch.problems[2]
    assert watch.memory and watch.memory[0][0] == 0.0  # a memory sample from the first frame


@pytest.mark.slow
def test_a_short_soak_passes(run_cli):
    code, out, err = run_cli(["soak", "--sim-hours", "0.02", "--seed", "1", "--wall-seconds", "4", "--json"])
    report = json.loads(out)
    assert code == 0, (err, report["problems"], report["exception"])
    assert report["passed"] and report["exception"] is None
    assert report["sim_seconds"] >= 72.0
    assert report["visitors"] >= 3 and report["max_people_at_once"] >= 2
    assert report["decisions"] > 10 and report["invalid_decisions"] == 0
    assert report["joint_commands"] >= 100 * 72 and report["limit_violations"] == 0
    assert report["driver_guard"] == {"limited": 0, "rejected": 0}
    assert len(report["memory_samples"]) >= 2 and report["memory_flat"]
    assert report["wall_clock_seconds"] == 4.0 and 0.0 < report["wall_clock_speed_ratio"] <= 1.1


def test_soak_rejects_a_nonpositive_duration(run_cli):
    code, _, err = run_cli(["soak", "--sim-hours", "0"])
    assert code == 1 and "--sim-hours must be a positive number" in err
