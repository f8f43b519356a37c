"""A robot config's `motion_overrides`: a motion from its own clip file or from real motion capture
retargeted as the library loads, winning over the robot's motions folder and over the IK gesture."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.clips import load_clip, motions_folder
from masquerade.actions.library import load_library
from masquerade.actions.robot import RobotModel, robot_config_path
from masquerade.io import InputError

from .conftest import run_cli
from .test_retarget import MOCAP, assert_bows

BOW = "dataset-1_bow_normal_001.bvh"


def robot_config(folder: Path, extra: str) -> Path:
    """The default robot's config in `folder`, its URDF named by absolute path, with `extra` appended."""
    shipped = robot_config_path("default")
    config = folder / "my_robot.yaml"
    text = shipped.read_text().replace("urdf: default.urdf", f"urdf: {shipped.parent / 'default.urdf'}")
    config.write_text(text + extra)
    return config


def overrides(folder: Path, bvh: Path) -> str:
    """A small wave played as the big one, and a bow from mocap played as the yawn; paths relative."""
    (folder / "clips").mkdir()
    (folder / "clips" / "my_wave.yaml").write_text(
        (motions_folder() / "default" / "wave_hand_small.yaml").read_text()
    )
    relative_bvh = os.path.relpath(bvh, folder)
    return (
        f"motion_overrides:\n  wave_hand_big: {{clip: clips/my_wave.yaml}}\n  yawn: {{bvh: {relative_bvh}}}\n"
    )


@pytest.mark.parametrize("motions", ["shipped folder", "solved by IK"])
def test_an_override_wins(motions: str, tmp_path: Path, shared_data: Path, robot: RobotModel) -> None:
    extra = overrides(tmp_path, shared_data / MOCAP / BOW)
    if motions == "solved by IK":  # an empty motions folder: every other motion is solved by IK
        (tmp_path / "none").mkdir()
        extra += "motions: none\n"
    library = load_library(robot_config(tmp_path, extra))
    clips = library.clips
    assert len(clips) == 13
    small = load_clip(motions_folder() / "default" / "wave_hand_small.yaml", robot)
    assert clips["wave_hand_big"].name == "wave_hand_big"
    assert np.array_equal(clips["wave_hand_big"].keyframes, small.keyframes)
    assert clips["yawn"].name == "yawn" and clips["yawn"].source == f"retargeted from {BOW}"
    assert_bows(library.robot, clips["yawn"])
    for name in set(clips) - {"wave_hand_big", "yawn"}:
        if motions == "shipped folder":
            shipped = load_clip(motions_folder() / "default" / f"{name}.yaml", robot)
            assert np.array_equal(clips[name].keyframes, shipped.keyframes)
        else:
            assert clips[name].source.startswith("solved by IK")
    assert library.clip("yawn", 0).duration == pytest.approx(clips["yawn"].duration)


BAD = {
    "missing file": ("  yawn: {bvh: nowhere.bvh}\n", "motion_overrides.yawn.bvh: no such file"),
    "missing clip": ("  yawn: {clip: nowhere.yaml}\n", "motion_overrides.yawn.clip: no such file"),
    "unknown motion": ("  jump: {clip: clips/my_wave.yaml}\n", "motion_overrides: jump not a motion"),
    "bad bvh": ("  yawn: {bvh: broken.bvh}\n", r"motion_overrides.yawn.bvh: .*broken.bvh: line 2"),
    "both": ("  yawn: {clip: clips/my_wave.yaml, bvh: broken.bvh}\n", "motion_overrides.yawn"),
    "neither": ("  yawn: {}\n", "motion_overrides.yawn"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_override_is_one_line_naming_the_field(
    case: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    entry, message = BAD[case]
    (tmp_path / "clips").mkdir()
    (tmp_path / "clips" / "my_wave.yaml").write_text(
        (motions_folder() / "default" / "wave_hand_small.yaml").read_text()
    )
    (tmp_path / "broken.bvh").write_text("HIERARCHY\nnot a joint\n")
    config = robot_config(tmp_path, "motion_overrides:\n" + entry)
    with pytest.raises(InputError, match=message):
        load_library(config)
    capsys.readouterr()
    assert run_cli(["actions", "check", "--robot", str(config)]) == 1
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and str(config) in err
