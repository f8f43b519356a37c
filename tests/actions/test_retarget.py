"""The retargeted bow and wave, judged from the robot's forward kinematics."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.check import limit_problems
from masquerade.actions.clips import Clip, load_clip, load_clips, motions_folder
from masquerade.actions.library import sampled_collisions
from masquerade.actions.retarget import arm_angles, retarget_bvh
from masquerade.actions.robot import RobotModel, robot_config_path
from masquerade.io import InputError
from masquerade.session import open_runtime

from .conftest import run_cli

MOCAP = "mocap/bandai_namco"


def _path(robot: RobotModel, clip: Clip, link: str) -> np.ndarray:
    return robot.link_positions(clip.sample(clip.sample_times(20))[0], link)


def assert_bows(robot: RobotModel, clip: Clip) -> None:
    head = _path(robot, clip, robot.head)
    deepest = int(np.argmin(head[:, 2]))
    assert head[deepest, 2] < head[0, 2] - 0.05  # down by more than 5 cm
    assert head[deepest, 0] > head[0, 0] + 0.15  # forward by more than 15 cm
    assert np.linalg.norm(head[-1] - head[0]) < 0.05  # and back up


def assert_waves_right_hand(robot: RobotModel, clip: Clip) -> None:
    hand = _path(robot, clip, robot.hands["right"])
    left = _path(robot, clip, robot.hands["left"])
    raised = hand[:, 2] > hand[0, 2] + 0.25
    assert raised.any()  # the right hand goes up...
    side = hand[raised, 1]
    assert side.max() - side.min() > 0.08  # ...and goes side to side while up
    turns = np.sum(np.diff(np.sign(np.diff(side))) != 0)
    assert turns >= 2  # back and forth, not one sweep
    assert left[:, 2].max() < left[0, 2] + 0.1  # the left hand stays down


def test_shipped_bow_and_waves_are_ours_and_move_as_they_should(robot: RobotModel) -> None:
    """Retargeted clips adapt the CC BY-NC mocap, so none ships; ours still read as a bow and waves."""
    folder = motions_folder() / robot.name
    assert not [c.name for c in load_clips(robot, folder).values() if c.source.startswith("retargeted")]
    bow = load_clip(folder / "small_bow.yaml", robot)
    assert bow.source == "hand-keyed"
    assert_bows(robot, bow)
    for name in ("wave_hand_small", "wave_hand_big"):
        wave = load_clip(folder / f"{name}.yaml", robot)
        assert wave.source == "hand-keyed"
        assert_waves_right_hand(robot, wave)
    assert not list(folder.glob("*.bvh"))  # the mocap itself never ships


@pytest.mark.slow
def test_retarget_from_mocap_keeps_limits_and_avoids_the_body(robot: RobotModel, shared_data: Path) -> None:
    bow, _ = retarget_bvh(shared_data / MOCAP / "dataset-1_bow_normal_001.bvh", robot, "small_bow")
    wave, _ = retarget_bvh(shared_data / MOCAP / "dataset-1_bye_normal_001.bvh", robot, "wave_hand_small")
    assert_bows(robot, bow)
    assert_waves_right_hand(robot, wave)
    for clip in (bow, wave):
        assert limit_problems(robot, *clip.sample(clip.sample_times(1000))) == []
        assert sampled_collisions(robot, clip) == []


def test_cli_retarget_writes_a_clip_that_loads(robot: RobotModel, shared_data: Path, tmp_path: Path) -> None:
    out = tmp_path / "bow.yaml"
    bvh = shared_data / MOCAP / "dataset-1_bow_happy_001.bvh"
    assert (
        run_cli(
            ["actions", "retarget", str(bvh), "--robot", "default", "--name", "small_bow", "-o", str(out)]
        )
        == 0
    )
    assert_bows(robot, load_clip(out, robot))


def test_closed_form_arm_reproduces_the_directions(robot: RobotModel) -> None:
    """Angles from directions and FK of those angles agree (the left arm of the default robot)."""
    rng = np.random.default_rng(7)
    names = ["left_shoulder_pitch", "left_shoulder_roll", "left_shoulder_yaw", "left_elbow"]
    columns = [robot.joint_names.index(n) for n in names]
    for _ in range(20):
        q = robot.rest_pose.copy()
        q[columns] = rng.uniform(robot.lower[columns] + 0.1, robot.upper[columns] - 0.1)
        q[columns[3]] = rng.uniform(0.9, 2.0)  # bent enough for the twist to count fully
        shoulder, elbow, hand = (
            robot.link_pose(q, link)[:3, 3] for link in ("left_upper_arm", "left_forearm", "left_hand")
        )
        upper = (elbow - shoulder) / np.linalg.norm(elbow - shoulder)
        fore = (hand - elbow) / np.linalg.norm(hand - elbow)
        angles = arm_angles(upper[None], fore[None], robot.lower[columns], robot.upper[columns])[0]
        q2 = q.copy()
        q2[columns] = angles
        assert np.allclose(robot.link_pose(q2, "left_hand")[:3, 3], hand, atol=1e-6)


def test_a_bvh_without_arms_is_an_input_error(robot: RobotModel, tmp_path: Path) -> None:
    bvh = tmp_path / "stick.bvh"
    bvh.write_text(
        "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
        "  End Site\n  {\n    OFFSET 0 10 0\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.033\n0 0 0\n"
    )
    with pytest.raises(InputError, match="no joint for the neck"):
        retarget_bvh(bvh, robot, "x")


def test_a_bvh_of_one_frame_is_an_input_error(robot: RobotModel, shared_data: Path, tmp_path: Path) -> None:
    """A pose, not a motion: the clip's fit had failed in scipy ("`x` must contain at least 2 elements")."""
    text = (shared_data / MOCAP / "dataset-1_bow_happy_001.bvh").read_text()
    head, _, motion = text.partition("MOTION\n")
    rows = motion.splitlines()
    bvh = tmp_path / "pose.bvh"
    bvh.write_text(f"{head}MOTION\nFrames: 1\n{rows[1]}\n{rows[2]}\n")
    with pytest.raises(InputError, match=r"pose\.bvh: one frame of motion, a pose"):
        retarget_bvh(bvh, robot, "small_bow")


@pytest.mark.slow
def test_a_retargeted_clip_plays_in_a_run_through_a_robot_config(shared_data: Path, tmp_path: Path) -> None:
    """The README's recipe: the shipped clips copied, one replaced by a retargeted bow, a robot config
    naming that folder, then `simulate --robot`."""

    motions = tmp_path / "motions"
    shutil.copytree(motions_folder() / "default", motions)
    bvh = shared_data / MOCAP / "dataset-1_bow_happy_001.bvh"
    args = ["actions", "retarget", str(bvh), "--name", "small_bow", "-o", str(motions / "small_bow.yaml")]
    assert run_cli(args) == 0
    shipped = robot_config_path("default")
    config = tmp_path / "my_robot.yaml"
    config.write_text(
        shipped.read_text().replace("urdf: default.urdf", f"urdf: {shipped.parent / 'default.urdf'}")
        + "motions: motions\n"
    )
    runtime = open_runtime("minion", "sim:greeting", robot=str(config))
    assert runtime.library.clips["small_bow"].source.startswith("retargeted")
    assert run_cli(["simulate", "--persona", "minion", "--scenario", "greeting", "--robot", str(config)]) == 0
