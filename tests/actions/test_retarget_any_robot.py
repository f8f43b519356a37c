"""Motion capture retargeted onto robots the project has never seen (example-robot-data's), through the
gestures' IK: a BVH `motion_overrides` entry gives a clip whose hand rises above the shoulder when
the person's does, inside the limits and collision-free in every heading variant."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.capture import body_terms
from masquerade.actions.check import limit_problems
from masquerade.actions.clips import Clip, load_clip
from masquerade.actions.gestures import arm_chain, measure_body
from masquerade.actions.library import load_library, sampled_collisions
from masquerade.actions.retarget import retarget_bvh
from masquerade.actions.robot import RobotModel, load_robot, robot_config_path
from masquerade.actions.robot_names import example_robots_folder
from masquerade.bvh import read_bvh
from masquerade.io import InputError

from .conftest import run_cli
from .test_retarget import MOCAP

if example_robots_folder() is None:
    pytest.skip("example-robot-data is not installed (a test dependency)", allow_module_level=True)

# a goodbye waved with the right hand, an answer given with the left hand raised
CAPTURES = {"dataset-1_bye_happy_001.bvh": "right", "dataset-1_respond_normal_001.bvh": "left"}
# one arm on a mobile base; a humanoid turning at the waist
CASES = [
    ("tiago", "dataset-1_bye_happy_001.bvh"),
    ("tiago", "dataset-1_respond_normal_001.bvh"),
    ("g1", "dataset-1_bye_happy_001.bvh"),
    ("g1", "dataset-1_respond_normal_001.bvh"),
]
# heights of a hand above its shoulder, in arm lengths (the person's or the robot's own)
RAISED = 0.1  # raised, for the person and for the robot
DOWN = -0.3  # the person's hand is down: the robot's must not be raised


def with_override(robot: str, bvh: Path, folder: Path) -> Path:
    """The named robot's config in `folder`, playing `bvh` as its big wave."""
    config = folder / f"{robot}.yaml"
    relative = os.path.relpath(bvh, folder)
    config.write_text(
        robot_config_path(robot).read_text() + f"motion_overrides:\n  wave_hand_big: {{bvh: {relative}}}\n"
    )
    return config


def person_height(bvh: Path, side: str, times: np.ndarray) -> np.ndarray:
    """At clip keyframe times (as authored): the person's hand above their shoulder, in their arm
    lengths (the capture's y axis is up)."""
    capture = read_bvh(bvh)
    positions = capture.world_positions()
    shoulder, elbow, hand = (
        positions[:, capture.index(f"{part}_{side[0].upper()}")] for part in ("UpperArm", "LowerArm", "Hand")
    )
    arm_length = np.linalg.norm(elbow[0] - shoulder[0]) + np.linalg.norm(hand[0] - elbow[0])
    frames = np.minimum(np.round(times / capture.frame_time).astype(int), capture.n_frames - 1)
    return (hand[:, 1] - shoulder[:, 1])[frames] / arm_length


def robot_raised(robot: RobotModel, clip: Clip) -> dict[str, np.ndarray]:
    """At each keyframe, by side: is the robot's hand above its shoulder (the first joint of its arm)?"""
    arm_length = measure_body(robot).arm_length
    raised = {}
    for side, hand in robot.hands.items():
        shoulder = robot.urdf.joint_map[arm_chain(robot, hand)[0]].child
        height = robot.link_positions(clip.keyframes, hand)[:, 2]
        raised[side] = height > robot.link_positions(clip.keyframes, shoulder)[:, 2] + RAISED * arm_length
    return raised


@pytest.mark.slow
@pytest.mark.parametrize(("robot_name", "capture"), CASES)
def test_a_bvh_override_raises_the_hand_the_person_raises(
    robot_name: str, capture: str, shared_data: Path, tmp_path: Path
) -> None:
    bvh = shared_data / MOCAP / capture
    library = load_library(with_override(robot_name, bvh, tmp_path), motion_names=["wave_hand_big"])
    robot, clip = library.robot, library.clips["wave_hand_big"]
    assert clip.source == f"retargeted from {capture} by IK"
    person = person_height(bvh, CAPTURES[capture], clip.authored)
    assert (person > RAISED).any()
    raised = robot_raised(robot, clip)
    # the robot's hand on the person's side, or its only hand, goes up when the person's does
    side = CAPTURES[capture] if CAPTURES[capture] in robot.hands else next(iter(robot.hands))
    assert raised[side][person > RAISED].mean() > 0.8
    assert not raised[side][person < DOWN].any()
    for other in set(robot.hands) - {side}:
        assert not raised[other].any()  # the hand the person keeps down stays down
    problems = []
    for (_, index), variant in library.variants.items():
        problems += [
            f"[{index}] {p}" for p in limit_problems(robot, *variant.sample(variant.sample_times(100)))
        ]
        problems += [f"[{index}] {a}-{b} at {t:.2f}" for t, a, b in sampled_collisions(robot, variant)[:1]]
    assert len(library.variants) == 7 and problems == []


@pytest.mark.slow
def test_cli_retargets_onto_any_robot(shared_data: Path, tmp_path: Path) -> None:
    out = tmp_path / "wave.yaml"
    bvh = shared_data / MOCAP / "dataset-1_bye_happy_001.bvh"
    args = ["actions", "retarget", str(bvh), "--robot", "tiago", "--name", "wave_hand_big", "-o", str(out)]
    assert run_cli(args) == 0
    robot = load_robot("tiago")
    clip = load_clip(out, robot)
    (hand,) = robot.hands  # TIAGo's one arm: the person's raised hand goes to it
    assert robot_raised(robot, clip)[hand].any()


def test_a_bad_bvh_is_one_input_error_line_on_any_robot(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bvh = tmp_path / "stick.bvh"
    bvh.write_text(
        "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
        "  End Site\n  {\n    OFFSET 0 10 0\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.033\n0 0 0\n"
    )
    with pytest.raises(InputError, match="no joint for the neck"):
        retarget_bvh(bvh, load_robot("tiago"), "x")
    config = with_override("tiago", bvh, tmp_path)
    capsys.readouterr()
    assert run_cli(["actions", "check", "--robot", str(config)]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "motion_overrides.wave_hand_big.bvh" in err and "stick.bvh" in err


def test_the_person_is_read_in_body_terms(shared_data: Path) -> None:
    """A bow leans the chest and drops the gaze further; a goodbye raises one hand above the shoulder
    while the other hangs about an arm length below it, out beside the body."""
    path = shared_data / MOCAP / "dataset-1_bow_normal_001.bvh"
    bow = body_terms(read_bvh(path), path)
    deepest = int(np.argmax(bow["lean"]))
    assert bow["lean"][deepest] > 0.3 and bow["gaze"][deepest, 0] > bow["lean"][deepest]
    assert abs(bow["lean"][-1]) < 0.1
    path = shared_data / MOCAP / "dataset-1_bye_happy_001.bvh"
    bye = body_terms(read_bvh(path), path)
    assert bye["right"][:, 2].max() > 0.1
    assert np.all(bye["left"][:, 2] < -0.8) and np.all(bye["left"][:, 1] > 1.0)
