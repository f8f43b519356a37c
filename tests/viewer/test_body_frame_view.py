"""The viewer's world is the robot's body frame: whichever way a URDF's base frame faces, the robot is
turned by its config's `front` so its face screen looks along +x, at the visitors a scenario puts
there. What the viewer sends is read from the server's scene nodes, without a browser."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import viser.transforms as vtf
from tests.actions.test_body_frame import turned_default

from masquerade.actions.robot import RobotModel, load_robot
from masquerade.actions.robot_names import example_robots_folder
from masquerade.events import SessionStart
from masquerade.perception.sources import open_source
from masquerade.viewer.viser_view import ViserViewer

VISIT = """
name: straight_ahead
description: one visitor standing straight ahead of the robot, 2 m away
visitors:
  - id: ana
    timeline:
      - {at: 0, do: enter, side: left, distance: 2.0, heading: 0, duration: 1}
"""


def _nose_of_the_visitor(tmp_path: Path) -> np.ndarray:
    scenario = tmp_path / "straight_ahead.yaml"
    scenario.write_text(VISIT)
    source = open_source(f"sim:{scenario}")
    frame = None
    for t in np.arange(0.0, 3.0, 1.0 / source.frame_rate):
        frame = source.read(float(t)) or frame
    assert frame is not None and len(frame.skeletons) == 1
    return np.array(frame.skeletons[0].keypoints["nose"])


def _face_in_the_world(view: ViserViewer, robot: RobotModel) -> tuple[np.ndarray, np.ndarray]:
    """Where the face screen is drawn and the way it looks, in the world (under the turned root)."""
    view.on_event(
        SessionStart(
            0.0, "Test", str(robot.display_urdf_path), "sim:test", {}, robot_front=robot.config.front
        )
    )
    root = vtf.SO3(np.asarray(view.robot_root.wxyz)).as_matrix()
    face = root @ np.asarray(view.face_screen.position)
    facing = root @ vtf.SO3(np.asarray(view.face_screen.wxyz)).as_matrix() @ np.array([0.0, 0.0, -1.0])
    assert view.face_screen.visible
    return face, facing


def _assert_the_face_looks_at_the_visitor(view: ViserViewer, robot: RobotModel, tmp_path: Path) -> None:
    face, facing = _face_in_the_world(view, robot)
    head = robot.to_body(robot.link_pose(np.zeros(len(robot.joints)), robot.head)[:3, 3])
    assert face[0] > head[0] + 0.03 and facing[0] > 0.95  # ahead of the head, looking along +x
    towards = _nose_of_the_visitor(tmp_path)[:2] - face[:2]
    assert float(facing[:2] @ towards) > 0.95 * float(np.linalg.norm(towards))


def test_a_base_frame_facing_backwards_is_turned_to_face_the_visitors(
    view: ViserViewer, tmp_path: Path
) -> None:
    robot = turned_default(tmp_path)
    _assert_the_face_looks_at_the_visitor(view, robot, tmp_path)
    turned_face = _face_in_the_world(view, robot)
    default_face = _face_in_the_world(view, load_robot("default"))
    assert np.allclose(turned_face, default_face, atol=1e-6)  # drawn where the default robot's is


@pytest.mark.slow
@pytest.mark.parametrize("name", ["icub", "tiago"])
def test_an_example_robot_faces_the_visitors(
    name: str, view: ViserViewer, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    if example_robots_folder() is None:
        pytest.skip("example-robot-data is not installed (a test dependency)")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    _assert_the_face_looks_at_the_visitor(view, load_robot(name), tmp_path)
