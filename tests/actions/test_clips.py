from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.check import limit_problems
from masquerade.actions.clips import Clip, load_clip, load_clips
from masquerade.actions.robot import RobotModel
from masquerade.io import InputError
from masquerade.vocabulary import default_vocabulary

from .conftest import DATA


def test_every_vocabulary_motion_has_a_clip_inside_the_limits(robot: RobotModel) -> None:
    clips = load_clips(robot)
    assert set(default_vocabulary().motion_names) <= set(clips)
    for clip in clips.values():
        assert clip.joint_names == robot.joint_names
        assert limit_problems(robot, *clip.sample(clip.sample_times(1000))) == [], clip.name
    assert {name for name, clip in clips.items() if clip.loop} == {"look_around", "read_book", "standstill"}


def test_loops_are_smooth_across_the_seam(robot: RobotModel) -> None:
    clip = load_clips(robot)["look_around"]
    before = clip.state(clip.duration - 1e-6)
    after = clip.state(clip.duration + 1e-6)
    for a, b in zip(before, after, strict=True):
        assert np.allclose(a, b, atol=1e-3)


def test_non_looping_clip_holds_its_last_pose(robot: RobotModel) -> None:
    clip = load_clips(robot)["cross_arms"]
    position, velocity, acceleration = clip.state(clip.duration + 5.0)
    assert np.allclose(position, clip.keyframes[-1])
    assert not velocity.any() and not acceleration.any()


def test_too_fast_keyframes_are_time_scaled(pointer: RobotModel) -> None:
    clip = load_clip(DATA / "pointer_motions" / "point.yaml", pointer)
    spans = np.diff(clip.times)
    assert spans[0] > 2.0  # turning 1.4 rad in 0.3 s is far beyond 1 rad/s: slowed where it is fast...
    assert spans[-1] == pytest.approx(2.0, rel=0.05)  # ...while the slow nod back keeps (nearly) its own
    assert limit_problems(pointer, *clip.sample(clip.sample_times(1000))) == []
    assert clip.keyframes[1][0] == pytest.approx(1.4)  # the poses stay, only the timing changes
    assert np.allclose(clip.authored, [0.0, 0.3, 0.6, 2.6])


def test_keyframes_naming_unknown_joints_or_leaving_limits_are_errors(
    pointer: RobotModel, tmp_path: Path
) -> None:
    path = tmp_path / "bad.yaml"
    text = (DATA / "pointer_motions" / "point.yaml").read_text()
    path.write_text(text.replace("nod: 0.3", "neck: 0.3"))
    with pytest.raises(InputError, match=r"keyframes.2: 'neck' is not a joint"):
        load_clip(path, pointer)
    path.write_text(text.replace("nod: 0.3", "nod: 0.9"))
    with pytest.raises(InputError, match=r"keyframes.2.nod: 0.9 outside"):
        load_clip(path, pointer)
    path.write_text(text.replace("t: 0.6", "t: 0.2"))
    with pytest.raises(InputError, match="keyframe times must increase"):
        load_clip(path, pointer)
    path.write_text(text.replace("t: 0.6", "t: .nan"))  # nan is never smaller than the time before
    with pytest.raises(InputError, match="keyframe times must be finite"):
        load_clip(path, pointer)


def test_refit_keeps_timing_and_moves_poses(robot: RobotModel) -> None:
    clip: Clip = load_clips(robot)["standstill"]
    shifted = clip.keyframes.copy()
    shifted[:, robot.heading_index] += 0.5
    moved = clip.refit(shifted, robot)
    assert moved.duration == pytest.approx(clip.duration)
    t = clip.duration / 3
    assert moved.state(t)[0][robot.heading_index] == pytest.approx(
        clip.state(t)[0][robot.heading_index] + 0.5
    )


def test_a_turning_keyframe_is_where_the_motion_turns(pointer: RobotModel) -> None:
    """The curve stops at a keyframe where the motion turns back instead of overshooting it (past the
    keyframe, and near a limit past the limit)."""
    keyframes = np.zeros((4, len(pointer.joints)))
    keyframes[:, 0] = [0.0, 1.2, 0.2, 0.0]
    clip = Clip.fit("turn", np.array([0.0, 1.5, 2.0, 3.5]), keyframes, pointer)
    turn = clip.sample(clip.sample_times(1000))[0][:, 0]
    assert turn.max() == pytest.approx(1.2) and turn.min() >= -1e-9


def test_a_hold_between_equal_keyframes_stays_still(pointer: RobotModel) -> None:
    keyframes = np.zeros((5, len(pointer.joints)))
    keyframes[:, 0] = [0.0, 0.6, 1.0, 1.0, 0.0]
    clip = Clip.fit("hold", np.array([0.0, 1.0, 2.0, 4.0, 5.5]), keyframes, pointer)
    held = (clip.times[2] <= (times := clip.sample_times(1000))) & (times <= clip.times[3])
    assert np.allclose(clip.sample(times)[0][held, 0], 1.0)
