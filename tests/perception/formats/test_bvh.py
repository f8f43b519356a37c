from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from masquerade.bvh import BvhClip, read_bvh
from masquerade.io import InputError
from masquerade.perception.formats.bvh import place_bvh

SMALL = """HIERARCHY
ROOT hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT arm
  {
    OFFSET 10 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 5 0 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
0 100 0 0 0 0 0 0 0
1 100 0 90 0 0 0 90 0
"""


@pytest.fixture(scope="module")
def mocap_clip(shared_data: Path) -> BvhClip:
    return read_bvh(shared_data / "mocap" / "bandai_namco" / "dataset-1_bow_normal_001.bvh")


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "clip.bvh"
    path.write_text(text)
    return path


def test_bandai_namco_clips_are_30_fps_upright_in_centimetres(shared_data: Path) -> None:
    files = sorted((shared_data / "mocap" / "bandai_namco").glob("*.bvh"))
    assert len(files) >= 10
    for file in files:
        clip = read_bvh(file)
        assert clip.frame_time == pytest.approx(1 / 30, rel=1e-3)
        assert clip.n_frames > 10
        assert all(parent < j for j, parent in enumerate(clip.parents))
        positions = clip.world_positions()
        assert positions.shape == (clip.n_frames, len(clip.joint_names), 3)
        head_height = positions[:, clip.index("Head"), 1]
        toe_height = positions[:, clip.index("Toes_L"), 1]
        # Y up, centimetres: a standing adult's head is 1.2-1.8 m above the toes.
        assert 120 < np.median(head_height - toe_height) < 180, file.name
        rotations = clip.world_rotations()
        assert np.allclose(rotations @ np.swapaxes(rotations, -1, -2), np.eye(3), atol=1e-9)


def test_forward_kinematics_composes_parent_rotation_and_position_channels(tmp_path: Path) -> None:
    clip = read_bvh(write(tmp_path, SMALL))
    assert clip.joint_names == ("hips", "arm")
    assert clip.parents == (-1, 0)
    positions = clip.world_positions()
    assert positions[0, 1] == pytest.approx([10, 100, 0])
    # Frame 1: the root turned 90° about Z (x → y) and moved 1 along x.
    assert positions[1, 0] == pytest.approx([1, 100, 0])
    assert positions[1, 1] == pytest.approx([1, 110, 0])
    # The arm adds 90° about its local X after the root's Z: the end site still points along y.
    end = clip.end_site_positions()[1]
    assert end[1] == pytest.approx([1, 115, 0])
    assert clip.world_rotations()[1, 1] @ np.array([0, 1, 0]) == pytest.approx([0, 0, 1])


@pytest.mark.parametrize(
    ("broken", "line"),
    [
        (SMALL.replace("OFFSET 10 0 0", "OFFSET 10 zero 0"), 8),
        (SMALL.replace("CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation"), 9),
        (SMALL.replace("1 100 0 90 0 0 0 90 0", "1 100 0 90 0 0 0 90"), 20),
        (SMALL.replace("1 100 0 90 0 0 0 90 0", "1 100 0 nan 0 0 0 90 0"), 20),
        (SMALL.replace("Frames: 2", "Frames: 3"), 17),
        (SMALL.replace("MOTION", "ROOT again"), 16),
        (SMALL[: SMALL.index("MOTION")], 15),
        (
            SMALL.replace(
                "CHANNELS 3 Zrotation Xrotation Yrotation",
                "CHANNELS 4 Zrotation Xrotation Yrotation Zrotation",
            ),
            9,
        ),
        (SMALL.replace("Frames: 2", "Frames: 0").split("0 100 0")[0], 17),
    ],
)
def test_bad_files_name_the_file_and_line(tmp_path: Path, broken: str, line: int) -> None:
    path = write(tmp_path, broken)
    with pytest.raises(InputError, match=rf"clip\.bvh: line {line}:"):
        read_bvh(path)


def test_missing_file_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such file"):
        read_bvh(tmp_path / "absent.bvh")


def test_placement_puts_the_performer_ahead_facing_the_robot(mocap_clip: BvhClip) -> None:
    for heading in (0.0, 0.6, -1.0):
        (first, *_) = place_bvh(mocap_clip, distance=2.5, heading=heading, person_id="p")
        kp = first.skeletons[0].keypoints
        assert first.skeletons[0].id == "p"
        assert math.atan2(kp["pelvis"][1], kp["pelvis"][0]) == pytest.approx(heading, abs=0.05)
        assert math.hypot(kp["pelvis"][0], kp["pelvis"][1]) == pytest.approx(2.5, abs=0.05)
        assert 1.2 < kp["nose"][2] < 1.8 and 0.8 < kp["pelvis"][2] < 1.1  # metres, z up
        # The nose, inferred from the head's orientation, is nearer the robot than the neck.
        assert math.hypot(*kp["nose"][:2]) < math.hypot(*kp["neck"][:2]) - 0.05
        # Facing the robot, their left hand is on the robot's right.
        to_robot = (-math.cos(heading), -math.sin(heading))
        left = (
            kp["left_shoulder"][0] - kp["right_shoulder"][0],
            kp["left_shoulder"][1] - kp["right_shoulder"][1],
        )
        assert to_robot[0] * left[1] - to_robot[1] * left[0] > 0.2  # left = up × forward


def test_facing_turns_the_performer_in_place(mocap_clip: BvhClip) -> None:
    ahead = place_bvh(mocap_clip, distance=2.0)[0].skeletons[0].keypoints
    turned = place_bvh(mocap_clip, distance=2.0, facing=math.pi / 2)[0].skeletons[0].keypoints
    assert turned["pelvis"] == pytest.approx(ahead["pelvis"], abs=1e-6)
    # Turned to their left, the nose points to the robot's right (−y).
    assert turned["nose"][1] - turned["neck"][1] < -0.05


MIXAMO = """HIERARCHY
ROOT mixamorig:Hips
{
  OFFSET 0 100 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT mixamorig:Neck
  {
    OFFSET 0 45 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT mixamorig:Head
    {
      OFFSET 0 10 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      End Site
      {
        OFFSET 0 15 0
      }
    }
  }
  JOINT mixamorig:LeftArm
  {
    OFFSET 18 40 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 25 0 0
    }
  }
  JOINT mixamorig:RightArm
  {
    OFFSET -18 40 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET -25 0 0
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.04
0 100 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
"""


def test_other_rigs_map_by_name_and_the_table_can_be_overridden(tmp_path: Path) -> None:
    clip = read_bvh(write(tmp_path, MIXAMO))
    assert clip.frame_rate == pytest.approx(25)
    kp = place_bvh(clip, distance=2.0)[0].skeletons[0].keypoints
    assert {"pelvis", "neck", "left_shoulder", "right_shoulder", "nose", "left_eye", "right_eye"} <= set(kp)
    assert "left_wrist" not in kp  # the rig has no hands: absent, not guessed
    # Overriding: call the neck the pelvis (a silly rig), and the placement follows.
    moved = place_bvh(clip, distance=2.0, names={"pelvis": "mixamorig:Neck"})[0].skeletons[0].keypoints
    assert moved["pelvis"][2] == pytest.approx(kp["neck"][2])
    with pytest.raises(InputError, match="cannot map 'tail'"):
        place_bvh(clip, names={"tail": "mixamorig:Neck"})
