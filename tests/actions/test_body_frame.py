"""The body frame: the people, their headings, the camera config and the viewer's world have x at the
body's front (z up, the origin on the floor below the URDF base) whichever way the URDF's base frame
faces and however high it is; only the robot model and the action library turn that into the base
frame by the config's `front` and `base_height`."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from masquerade.actions.init_robot import guess_config
from masquerade.actions.library import ActionLibrary
from masquerade.actions.robot import RobotModel, load_robot
from masquerade.actions.robot_names import example_robots_folder
from masquerade.events import FrameEvent, JointsEvent
from masquerade.session import open_runtime

ROBOTS = Path(__file__).parents[2] / "src" / "masquerade" / "data" / "robots"
HEADINGS = np.linspace(-math.pi, math.pi, 73)


def _turned_urdf(folder: Path, *, turn: float = 0.0, waist_axis: str | None = None) -> Path:
    """The default robot's URDF under a new root turned by `turn` about z (its base frame then faces
    backwards for π), or with the waist yaw's axis replaced."""
    root = ET.parse(ROBOTS / "default.urdf").getroot()
    if turn:
        ET.SubElement(root, "link", name="turned_base")
        joint = ET.SubElement(root, "joint", name="turned_base_joint", type="fixed")
        ET.SubElement(joint, "parent", link="turned_base")
        ET.SubElement(joint, "child", link="base_link")
        ET.SubElement(joint, "origin", xyz="0 0 0", rpy=f"0 0 {turn}")
    if waist_axis is not None:
        axis = root.find("joint[@name='waist_yaw']/axis")
        assert axis is not None
        axis.set("xyz", waist_axis)
    path = folder / "turned.urdf"
    path.write_text(ET.tostring(root, encoding="unicode"))
    return path


def _config(folder: Path, urdf: Path, front: float) -> Path:
    """The default robot's config (its name, so its own clips) on another URDF and front."""
    config = yaml.safe_load((ROBOTS / "default.yaml").read_text())
    config.update(urdf=str(urdf), front=front)
    path = folder / "turned.yaml"
    path.write_text(yaml.safe_dump(config))
    return path


def turned_default(folder: Path) -> RobotModel:
    """The default robot described in a base frame facing backwards, with front π."""
    return load_robot(_config(folder, _turned_urdf(folder, turn=math.pi), math.pi))


@pytest.fixture
def turned(tmp_path: Path) -> RobotModel:
    return turned_default(tmp_path)


def _body_turn(robot: RobotModel, yaw_index: int, library: ActionLibrary) -> float:
    """How far the head turns about z (rad, + = left) when the heading joint takes a variant's offset."""
    q = robot.rest_pose.copy()
    before = robot.link_pose(q, robot.head)[:3, :3]
    q[robot.heading_index] += library.yaw_offsets[yaw_index]
    turn = robot.link_pose(q, robot.head)[:3, :3] @ before.T
    return math.atan2(turn[1, 0], turn[0, 0])


def test_a_base_frame_facing_backwards_with_front_pi_reads_as_the_default(turned: RobotModel) -> None:
    original = load_robot("default")
    for robot in (original, turned):
        assert robot.heading_turn == 1.0
    for link in (original.head, original.face_screen, *original.hands.values()):
        assert link is not None
        here, there = (r.to_body(r.link_pose(r.rest_pose, link)[:3, 3]) for r in (original, turned))
        assert np.allclose(here, there, atol=1e-9)
    assert not np.allclose(
        original.link_pose(original.rest_pose, original.hands["left"])[:3, 3],
        turned.link_pose(turned.rest_pose, turned.hands["left"])[:3, 3],
    )  # in the base frames the left hand is on opposite sides
    assert [ActionLibrary(turned, {}).nearest_variant(h) for h in HEADINGS] == [
        ActionLibrary(original, {}).nearest_variant(h) for h in HEADINGS
    ]
    screen = [r.link_pose(r.rest_pose, r.head) @ r.screen_pose() for r in (original, turned)]
    assert np.allclose(original.to_body(screen[0][:3, 0]), turned.to_body(screen[1][:3, 0]), atol=1e-9)


def test_init_robot_finds_the_front_and_guesses_the_camera_in_the_body_frame(tmp_path: Path) -> None:
    """The default robot under a base frame turned each quarter turn (iCub's faces backwards, pib's
    has its left arm at +x): init-robot finds the front from the arms named left and right, and
    guesses the same camera and the same arms in the body frame."""
    guesses = {}
    for turn in (0.0, math.pi / 2, math.pi, -math.pi / 2):
        folder = tmp_path / f"turn{turn:g}"
        folder.mkdir()
        guesses[turn] = guess_config(_turned_urdf(folder, turn=turn), folder / "robot.yaml").config
    for turn, guess in guesses.items():
        assert guess.front == pytest.approx(turn, abs=1e-5)
        assert guess.camera == guesses[0.0].camera and guess.hands == guesses[0.0].hands
        assert guess.rest_pose == pytest.approx(guesses[0.0].rest_pose, abs=0.01)
    assert guesses[0.0].base_height == guesses[math.pi].base_height == 0.0  # its base stands on the floor
    robot = load_robot("default")
    head = robot.link_pose(robot.rest_pose, robot.head)[:3, 3]
    camera = np.array(guesses[math.pi].camera.position)
    assert camera[0] > head[0] + 0.03 and abs(camera[1] - head[1]) < 0.01  # at the face, ahead of the head


def test_a_heading_joint_turning_right_still_turns_the_body_toward_the_person(tmp_path: Path) -> None:
    downward = load_robot(_config(tmp_path, _turned_urdf(tmp_path, waist_axis="0 0 -1"), 0.0))
    assert downward.heading_turn == -1.0
    for robot in (load_robot("default"), downward):
        library = ActionLibrary(robot, {})
        for heading in (-0.9, -0.35, 0.0, 0.35, 0.9):
            index = library.nearest_variant(heading)
            assert abs(_body_turn(robot, index, library) - heading) <= math.pi / 18 + 1e-6


def _visit(robot: str | Path) -> tuple[list[FrameEvent], list[JointsEvent]]:
    runtime = open_runtime("minion", "sim:greeting", robot=str(robot))
    frames: list[FrameEvent] = []
    joints: list[JointsEvent] = []

    class Collect:
        def on_event(self, event: object) -> None:
            if isinstance(event, FrameEvent):
                frames.append(event)
            elif isinstance(event, JointsEvent):
                joints.append(event)

    runtime.bus.subscribe(Collect())
    runtime.run(seconds=8.0)
    return frames, joints


def test_the_same_visit_moves_the_turned_robot_as_the_default(turned: RobotModel) -> None:
    frames, joints = _visit("default")
    turned_frames, turned_joints = _visit(turned.config_path)
    assert frames == turned_frames and len(joints) > 100
    assert [j.names for j in joints] == [j.names for j in turned_joints]
    assert np.allclose([j.positions for j in joints], [j.positions for j in turned_joints], atol=1e-9)
    assert np.ptp([j.positions for j in joints], axis=0).max() > 0.1  # the robot did move


@pytest.mark.slow
def test_icub_faces_a_visitor_on_either_side_and_sees_from_its_face(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """iCub's base frame faces backwards (front π) and its torso yaw turns the body right."""
    if example_robots_folder() is None:
        pytest.skip("example-robot-data is not installed (a test dependency)")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    robot = load_robot("icub")
    assert robot.config.front == pytest.approx(math.pi, abs=1e-5) and robot.heading_turn == -1.0
    library = ActionLibrary(robot, {})
    assert library.nearest_variant(0.0) == len(library.yaw_offsets) // 2  # straight ahead: the middle
    for heading in (-0.7, -0.35, 0.35, 0.7):
        assert (
            abs(_body_turn(robot, library.nearest_variant(heading), library) - heading) <= math.pi / 18 + 1e-6
        )
    head = robot.to_body(robot.head_centre())  # the middle of the head's shapes, not its link's origin
    camera = np.array(robot.config.camera.position)
    assert camera[0] > head[0] + 0.03 and np.allclose(camera[1:], head[1:], atol=0.01)
    # its base is its pelvis: the body frame's floor is under its feet, where the visitors stand
    assert robot.config.base_height > 0.5
    assert robot.to_body(np.array([0.0, 0.0, robot.lowest_point(robot.rest_pose)]))[2] == pytest.approx(
        0.0, abs=2e-3
    )
    assert 0.7 < camera[2] < 1.2  # a child-sized robot's eyes
