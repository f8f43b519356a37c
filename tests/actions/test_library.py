from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from masquerade.actions.clips import Clip, load_clips
from masquerade.actions.gesture_ik import GestureSolver
from masquerade.actions.gestures import gesture, measure_body
from masquerade.actions.library import YAW_OFFSETS, ActionLibrary, load_library, sampled_collisions
from masquerade.actions.player import ActionPlayer
from masquerade.actions.robot import RobotModel, load_robot
from masquerade.actions.stage import Actions
from masquerade.errors import PlanningError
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


def _with_post(robot: RobotModel, at: np.ndarray, radius: float, folder: Path) -> RobotModel:
    """The robot with a ball (`post`) of `radius` fixed to its base link at `at` (base frame, m): an
    obstacle where a test needs one. Its config is written to `folder`, naming its files by path."""
    return _with_obstacle(robot, at, f'<sphere radius="{radius}"/>', robot.urdf.base_link, folder)


def _with_obstacle(robot: RobotModel, at: np.ndarray, geometry: str, parent: str, folder: Path) -> RobotModel:
    """The robot with a shape (`post`) fixed to one of its links at `at` (that link's frame, m)."""
    x, y, z = at
    post = (
        f'<link name="post"><collision><geometry>{geometry}</geometry></collision></link>'
        f'<joint name="post_joint" type="fixed"><parent link="{parent}"/><child link="post"/>'
        f'<origin xyz="{x:.4f} {y:.4f} {z:.4f}"/></joint></robot>'
    )
    (folder / "robot.urdf").write_text(Path(robot.urdf_path).read_text().replace("</robot>", post))
    config = yaml.safe_load(Path(robot.config_path).read_text())
    config["urdf"] = str(folder / "robot.urdf")
    if "motions" in config:
        config["motions"] = str(Path(robot.config_path).parent / config["motions"])
    (folder / "robot.yaml").write_text(yaml.safe_dump(config))
    return load_robot(folder / "robot.yaml")


def test_hands_go_round_a_tray_that_no_pass_in_front_clears(robot: RobotModel, tmp_path: Path) -> None:
    """A tray held across the chest at the height of the elbows, reaching further forward than the
    arms and wider than they are: the hands get from rest to the face only out round its sides,
    which no pass in front finds (Movo's upper arm met its pan-tilt base so). The planner's way
    (OMPL) clears it, and the solved clip touches nothing."""
    tray = _with_obstacle(robot, np.array([0.36, 0.0, 0.16]), '<box size="0.5 1.0 0.02"/>', "torso", tmp_path)
    solver = GestureSolver(tray)
    clip = solver.solve(gesture("hide_away"))
    assert sampled_collisions(tray, clip) == [] and solver.held == []
    head = tray.link_positions(clip.keyframes, tray.head)
    hands = [tray.link_positions(clip.keyframes, hand) for hand in tray.hands.values()]
    at_face = int(np.argmin(sum(np.linalg.norm(hand - head, axis=1) for hand in hands)))
    reach = 0.6 * measure_body(tray).arm_length  # as near as the reading of hide_away asks
    assert all(np.linalg.norm(hand[at_face] - head[at_face]) < reach for hand in hands)
    rest, face = clip.keyframes[0], clip.keyframes[at_face]
    touched = {
        link
        for share in np.linspace(0, 1, 50)
        for *pair, _ in tray.collisions(rest + (face - rest) * share)
        for link in pair
    }
    assert "post" in touched  # the straight way runs into the tray


def test_a_clip_no_lift_clears_is_held_to_a_way_round_the_body(robot: RobotModel, tmp_path: Path) -> None:
    """Any clip (hand-keyed, retargeted), not only a solved one: a tray wider than the arms reach out
    to stands across the chest, and the hand-keyed hide_away's hands run into it on their way up. No
    lift of an arm clears it; the planner's ways round its front edge do, and the hands still come to
    the face."""
    tray = _with_obstacle(
        robot, np.array([0.28, 0.0, 0.16]), '<box size="0.34 1.6 0.02"/>', "torso", tmp_path
    )
    clip = load_clips(robot)["hide_away"]
    assert sampled_collisions(tray, clip)
    library = ActionLibrary(tray, {"hide_away": clip}, yaw_offsets=(0.0,))
    assert [r.kind for r in library.repairs] == ["way_routed"] and library.touching == {}
    routed = library.clip("hide_away", 0)
    assert sampled_collisions(tray, routed) == []
    head = tray.link_positions(routed.keyframes, tray.head)
    reach = 0.6 * measure_body(tray).arm_length  # as near as the reading of hide_away asks
    near = [
        np.linalg.norm(tray.link_positions(routed.keyframes, hand) - head, axis=1) < reach
        for hand in tray.hands.values()
    ]
    assert np.any(near[0] & near[1])


def test_a_lift_leaves_a_motions_ends_where_the_way_to_them_would_touch(
    robot: RobotModel, tmp_path: Path
) -> None:
    """Touching from 0.7 s to 3.7 s, the lift's stretch reaches both ends of the clip. Turned out 0.4
    rad there, its start is clear, but the way into it from where the clip began passes a post (as
    ARMAR-6's hands passed its platform): the keyframes between are lifted instead."""
    clip = load_clips(robot)["cross_arms"]
    keyframes = clip.keyframes.copy()
    roll = robot.joint_names.index("right_shoulder_roll")
    keyframes[1:-1, roll] = -0.02  # press the upper arm inward, between the ends
    keyframes[1:-1, robot.joint_names.index("right_shoulder_yaw")] = -1.4
    pressed = clip.refit(keyframes, robot)
    q = pressed.keyframes[0].copy()
    q[roll] += 0.2  # half way out to where the ends would be lifted
    with_post = _with_post(robot, robot.link_pose(q, "right_hand")[:3, 3], 0.02, tmp_path)
    assert sampled_collisions(with_post, pressed) and not with_post.collisions(pressed.keyframes[0])
    library = ActionLibrary(with_post, {"cross_arms": pressed}, yaw_offsets=(0.0,))
    (repair,) = library.repairs
    assert repair.kind == "arm_lifted" and "on keyframes 1..2" in repair.detail
    lifted = library.clip("cross_arms", 0)
    assert np.array_equal(lifted.keyframes[[0, -1]], pressed.keyframes[[0, -1]])
    assert sampled_collisions(with_post, lifted) == []
    # without the post, lifting the ends too is kept: the ways to them are clear
    (repair,) = ActionLibrary(robot, {"cross_arms": pressed}, yaw_offsets=(0.0,)).repairs
    assert "on keyframes 0..3" in repair.detail


def test_a_variant_that_touches_beyond_the_arms_repair_is_turned_less_far(
    pointer: RobotModel, tmp_path: Path
) -> None:
    """A head turned far to face someone and bowed can meet the chest (the OpenLoong's), which no arm
    repair clears: that variant turns less far, says so, and touches nothing. Here a post on the
    pointer's base stands where its forearm passes when the body turns 1.2 rad."""
    q = pointer.rest_pose.copy()
    q[pointer.joint_names.index("turn")] = 1.2
    pose = pointer.link_pose(q, "forearm")
    robot = _with_post(pointer, pose[:3, :3] @ [0.0, 0.0, -0.1] + pose[:3, 3], 0.03, tmp_path)
    sway = load_clips(robot)["sway"]  # turns 0 to 0.4 rad and back
    assert sampled_collisions(robot, sway.shifted(np.eye(len(robot.joints))[0] * 1.0))
    library = ActionLibrary(robot, {"sway": sway}, yaw_offsets=(0.0, 1.0))
    (repair,) = library.repairs
    assert (repair.motion, repair.yaw_index, repair.kind) == ("sway", 1, "yaw_reduced")
    assert "forearm touches post" in repair.detail or "post touches forearm" in repair.detail
    turned = library.clip("sway", 1)
    assert sampled_collisions(robot, turned) == []
    assert 0.0 < turned.state(0.0)[0][0] < 1.0
    assert sampled_collisions(robot, library.clip("sway", 0)) == []


def test_a_variant_straight_ahead_that_no_repair_clears_is_tried_once(
    pointer: RobotModel, tmp_path: Path
) -> None:
    """Turning less far cannot change the variant that does not turn: its touch is reported once,
    not as a turn reduced from +0.000 to +0.000 rad after five tries. A post sits on the head."""
    robot = _with_post(pointer, np.array([0.0, 0.0, 1.47]), 0.03, tmp_path)
    sway = load_clips(robot)["sway"]
    library = ActionLibrary(robot, {"sway": sway}, yaw_offsets=(0.0,))
    assert [r.kind for r in library.repairs] == ["unrepaired"]
    assert "face" in library.repairs[0].detail and "post" in library.repairs[0].detail


def test_a_variant_no_repair_clears_is_never_played(pointer: RobotModel, tmp_path: Path) -> None:
    """The player refuses it as it refuses a way that touches the body, and the stage goes on with
    what it plays, saying why: a robot must not be sent into itself."""
    q = pointer.rest_pose.copy()
    q[[pointer.joint_names.index("turn"), pointer.joint_names.index("nod")]] = 0.4, -0.2  # as far as it sways
    face = pointer.link_pose(q, "face")  # a post just off the side of the face there
    robot = _with_post(pointer, face[:3, :3] @ [0.05, 0.07, 0.05] + face[:3, 3], 0.01, tmp_path)
    rest = robot.rest_pose
    still = Clip.fit("still", np.array([0.0, 1.0]), np.array([rest, rest]), robot)
    library = ActionLibrary(robot, {"still": still, "sway": load_clips(robot)["sway"]}, yaw_offsets=(0.0,))
    _, *links = library.touching["sway", 0]
    assert set(links) == {"face", "post"} and list(library.touching) == [("sway", 0)]
    with pytest.raises(PlanningError, match=r"sway\[0\] touches the body \((face and post|post and face)"):
        ActionPlayer(library).play(0.0, "sway", 0)
    actions = Actions(library)
    assert actions.play(0.0, "still", 0.0).motion is not None
    refused = actions.play(1.0, "sway", 0.0)
    assert refused.motion is None and refused.problem is not None and "touches the body" in refused.problem
    assert actions.player.current_motion == "still"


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


def test_a_bow_the_head_cannot_take_whole_is_taken_as_far_as_it_clears(
    robot: RobotModel, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The chin meets the chest past 60 % of a deep bow (as Romeo's head meets its torso): the bow is
    taken nearly that far, not cut to a quarter (Romeo's had read as no bow at all)."""
    solver = GestureSolver(robot, restarts=0)
    bow = {"gaze": (0.8, 0.0), "lean": 0.3}
    rest_forward = robot.link_pose(robot.rest_pose, robot.head)[:3, 0]

    def head_down(q: np.ndarray) -> float:
        forward = robot.link_pose(q, robot.head)[:3, 0]
        return math.acos(float(np.clip(forward @ rest_forward, -1.0, 1.0)))

    whole = head_down(solver.full(solver.solve_pose(bow, solver.rest_q)))
    real = robot.collisions

    def chin_on_chest(q: np.ndarray) -> list:
        return [*real(q), *([(robot.head, "chest", 0.0)] if head_down(q) > 0.6 * whole else [])]

    monkeypatch.setattr(robot, "collisions", chin_on_chest)
    notes: list[tuple[str, str]] = []
    q, _ = solver.solve_clear(bow, solver.rest_q, notes=notes)
    assert not chin_on_chest(solver.full(q))
    assert 0.5 * whole < head_down(solver.full(q)) <= 0.6 * whole
    assert [kind for kind, _ in notes] == ["gaze_softened"] and "chest" in notes[0][1]
