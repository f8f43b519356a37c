from __future__ import annotations

import math

import numpy as np
import pytest

from masquerade.actions.clips import load_clips
from masquerade.actions.library import YAW_OFFSETS, ActionLibrary, load_library, sampled_collisions
from masquerade.actions.robot import RobotModel
from masquerade.io import InputError

from .conftest import DATA


def test_paper_yaw_offsets_and_91_variants(library: ActionLibrary) -> None:
    assert pytest.approx([-math.pi / 3 + math.pi * i / 9 for i in range(7)]) == YAW_OFFSETS
    assert YAW_OFFSETS[3] == pytest.approx(0.0)
    assert len(library.clips) == 13 and len(library.variants) == 91
    robot = library.robot
    base = library.clips["push_away"]
    variant = library.clip("push_away", 0)
    t = base.duration / 2
    yaw = robot.heading_index
    assert variant.state(t)[0][yaw] == pytest.approx(base.state(t)[0][yaw] + YAW_OFFSETS[0])


def test_nearest_variant_maps_the_heading(library: ActionLibrary) -> None:
    assert library.nearest_variant(0.0) == 3
    assert library.nearest_variant(math.radians(40)) == 5  # 40° is nearest 40° = -60 + 5·20
    assert library.nearest_variant(-math.radians(29)) == 2
    assert library.nearest_variant(math.radians(170)) == 6  # behind on the left: turn as far as allowed
    assert library.nearest_variant(-math.pi / 2) == 0


def test_unknown_motion_or_yaw_is_an_error(library: ActionLibrary) -> None:
    with pytest.raises(ValueError, match="unknown motion 'dance'"):
        library.clip("dance", 3)
    with pytest.raises(ValueError, match="yaw index 7"):
        library.clip("small_bow", 7)


def test_a_yaw_beyond_the_waist_limit_is_clamped_and_reported(pointer: RobotModel) -> None:
    library = load_library(pointer, motion_names=("point", "sway"))  # its config names the clip folder
    clamped = [r for r in library.repairs if r.kind == "yaw_clamped"]
    assert {(r.motion, r.yaw_index) for r in clamped} == {
        ("point", 4),
        ("point", 5),
        ("point", 6),
    }  # 1.4 + π/18 > 1.5
    top = library.clip("point", 6).sample(library.clip("point", 6).sample_times(1000))[0][:, 0]
    assert top.max() <= pointer.upper[0] + 1e-9


def test_an_arm_in_the_body_is_lifted_clear(robot: RobotModel) -> None:
    clip = load_clips(robot)["cross_arms"]
    keyframes = clip.keyframes.copy()
    keyframes[1:, robot.joint_names.index("right_shoulder_roll")] = -0.02  # press the upper arm inward
    keyframes[1:, robot.joint_names.index("right_shoulder_yaw")] = -1.4
    pressed = clip.refit(keyframes, robot)
    assert sampled_collisions(robot, pressed)
    library = ActionLibrary(robot, {"cross_arms": pressed}, yaw_offsets=(0.0,))
    (repair,) = library.repairs
    assert repair.kind == "arm_lifted" and repair.detail.startswith("right_shoulder_roll +")
    assert sampled_collisions(robot, library.clip("cross_arms", 0)) == []


def test_a_motion_without_clip_or_description_is_an_input_error(pointer: RobotModel) -> None:
    with pytest.raises(InputError, match="robot pointer: no clip and no body-term description for juggle"):
        load_library(pointer, DATA / "pointer_motions", motion_names=("point", "sway", "juggle"))


def test_motions_without_a_clip_are_solved_for_the_robot(pointer: RobotModel) -> None:
    library = load_library(pointer, DATA / "pointer_motions")
    assert library.clips["point"].source != library.clips["wave_hand_big"].source
    assert "IK" in library.clips["wave_hand_big"].source
    assert len(library.variants) == 7 * (13 + 2)


def test_shipped_variants_needed_no_repair(library: ActionLibrary) -> None:
    assert library.repairs == ()
    assert np.all([clip.duration > 1.0 for clip in library.variants.values()])
