"""`masquerade demo --robot tiago`: an example-robot-data robot drawn with its own meshes and a face.

viser sends the scene to the browser over its WebSocket, one GLB message per mesh (no mesh URLs), so
these tests read what the server holds for any browser that connects: every mesh file the URDF
names arrives with its geometry, and the face screen is drawn in front of the head, facing forward.
"""

from __future__ import annotations

import io
import math
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import trimesh
import viser.transforms as vtf

from masquerade.actions.robot import RobotModel, load_robot
from masquerade.actions.robot_names import example_robots_folder
from masquerade.actions.urdf import resolve_mesh
from masquerade.events import SessionStart
from masquerade.session import open_runtime
from masquerade.viewer.viser_view import ViserViewer

pytestmark = pytest.mark.slow
ROBOTS = ("tiago", "talos", "icub", "g1", "romeo")


@pytest.fixture(autouse=True)
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    if example_robots_folder() is None:
        pytest.skip("example-robot-data is not installed (a test dependency)")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))


def sent_meshes(view: ViserViewer) -> list[trimesh.Trimesh]:
    """The GLB meshes the server holds for every browser (viser keeps the scene's messages)."""
    messages = view._server._websock_server._broadcast_buffer.message_from_id.values()
    return [
        trimesh.load(io.BytesIO(m.props.glb_data), file_type="glb", force="mesh")
        for m in messages
        if type(m).__name__ == "GlbMessage"
    ]


def assert_face_ahead_of_the_head(view: ViserViewer, robot: RobotModel, q: np.ndarray) -> None:
    head = robot.link_pose(q, robot.head)[:3, 3]
    front = np.array([math.cos(robot.config.front), math.sin(robot.config.front), 0.0])
    face = np.asarray(view.face_screen.position)
    facing = vtf.SO3(np.asarray(view.face_screen.wxyz)).as_matrix() @ np.array([0.0, 0.0, -1.0])  # viser's -z
    assert view.face_screen.visible
    assert 0.03 < float((face - head) @ front) < 0.35 and float(facing @ front) > 0.95


@pytest.mark.parametrize("name", ROBOTS)
def test_the_view_draws_every_mesh_of_the_robot_and_its_face(name: str, view: ViserViewer) -> None:
    robot = load_robot(name)
    view.on_event(SessionStart(0.0, "Test", str(robot.display_urdf_path), "sim:test", {}))
    meshes = [m.get("filename", "") for m in ET.parse(robot.urdf_path).findall("link/visual/geometry/mesh")]
    files = [resolve_mesh(m, robot.urdf_path.parent, []) for m in meshes]
    assert meshes and None not in files  # package:// paths resolve in example-robot-data's folders
    # each geometry of each mesh file, by its vertex count, among the meshes sent
    wanted = Counter(
        len(geometry.vertices)
        for path in files
        for geometry in trimesh.load(path, force="scene").geometry.values()
    )
    assert wanted - Counter(len(mesh.vertices) for mesh in sent_meshes(view)) == Counter()
    # the view starts at the zero pose (drawn before any joint command)
    assert_face_ahead_of_the_head(view, robot, np.zeros(len(robot.joints)))


def test_the_demo_session_shows_tiago_moving(view: ViserViewer) -> None:
    """What `masquerade demo --robot tiago` wires up: the café in a loop, the view subscribed."""
    runtime = open_runtime("minion", "loop:sim:cafe", robot="tiago")
    runtime.bus.subscribe(view)
    runtime.run(seconds=3.0)
    robot = runtime.library.robot
    assert set(robot.joint_names) <= set(view.configuration)
    q = np.array([view.configuration[n] for n in robot.joint_names])
    assert np.abs(q - robot.rest_pose).max() < 2.0 and np.abs(q).max() > 0.1  # the commands reach the view
    # the face moves with the head
    screen = robot.link_pose(q, robot.head) @ robot.screen_pose()
    facing = vtf.SO3(np.asarray(view.face_screen.wxyz)).as_matrix() @ np.array([0.0, 0.0, -1.0])
    assert view.face_screen.visible and float(facing @ screen[:3, 0]) > 0.99
    assert np.linalg.norm(np.asarray(view.face_screen.position) - screen[:3, 3]) < 0.02
