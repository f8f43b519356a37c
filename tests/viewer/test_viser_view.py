"""The viser viewer's handling of events, read back from its scene and panel (no browser needed)."""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pytest
from browser_helpers import VIEWPORT
from viewer_synthetic import (
    JOINTS,
    WAVING,
    decision,
    frame,
    joints,
    session_start,
    standing_person,
)

from masquerade.actions.faces import BLEND_SECONDS, FaceTransition, face_shape
from masquerade.events import FaceEvent, FrameEvent, PersonFrame, TransitionStart, WarningEvent, WatchdogEvent
from masquerade.io import InputError
from masquerade.viewer import RuntimeControls, Viewer, model, open_viewer
from masquerade.viewer.face import face_image
from masquerade.viewer.viser_view import ViserViewer

LABEL_HEIGHT = 45  # pixels: a label's two lines in the browser tests' Chromium


@dataclass
class RecordingControls:
    personas: tuple[str, ...] = ("Test", "Scrooge")
    calls: list[tuple[str, object]] = field(default_factory=list)
    clock_adjustable: bool = True
    notices: list[str] = field(default_factory=list)

    def notify(self, message: str) -> None:
        self.notices.append(message)

    def set_paused(self, paused: bool) -> None:
        self.calls.append(("paused", paused))

    def set_speed(self, speed: float) -> None:
        self.calls.append(("speed", speed))

    def set_persona(self, name: str) -> None:
        self.calls.append(("persona", name))


@pytest.fixture
def controls() -> RecordingControls:
    return RecordingControls()


def test_open_viewer_serves_on_loopback_and_is_a_viewer(viewer: ViserViewer) -> None:
    assert isinstance(viewer, Viewer)
    assert viewer.url.startswith("http://127.0.0.1:")
    assert int(viewer.url.rsplit(":", 1)[1]) > 0


def test_an_unknown_viewer_is_an_input_error() -> None:
    with pytest.raises(InputError, match="unknown viewer 'vr'; one of: viser"):
        open_viewer("vr")


def test_recording_controls_satisfy_the_protocol(controls: RecordingControls) -> None:
    assert isinstance(controls, RuntimeControls)


def test_session_start_loads_the_robot_and_puts_the_face_on_its_screen(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    assert set(viewer.configuration) == set(JOINTS)
    assert viewer.face_screen.visible
    # The test robot's screen faces forward 0.105 m + half its 0.02 m depth in front of the head, 1.04 m up.
    assert viewer.face_screen.position == pytest.approx([0.117, 0.0, 1.04], abs=1e-3)
    assert "**State** `read_book`" in viewer.status_text.content
    assert "| ▶ | **read_book** |" in viewer.graph_text.content


def test_joints_are_drawn_at_30_hz_of_event_time_and_the_last_one_arrives(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    drawn_at_start = viewer.joint_updates
    for i in range(1000):  # one second at 1 kHz, as a fast simulation publishes it
        viewer.on_event(joints(i / 1000, lift=i / 1000))
    assert viewer.joint_updates - drawn_at_start == pytest.approx(30, abs=1)
    viewer.on_event(frame(1.05, waving=False))
    assert viewer.configuration["left_shoulder_pitch"] == pytest.approx(-0.999)


def test_joints_turn_the_face_with_the_head(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    viewer.on_event(joints(0.5, lift=0.0))
    assert viewer.configuration["head_yaw"] == pytest.approx(0.18)
    x, y, _ = viewer.face_screen.position
    assert np.arctan2(y, x) == pytest.approx(0.18, abs=1e-3)


def test_each_person_is_drawn_labelled_and_the_one_of_interest_marked(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    other = PersonFrame("9", standing_person(x=2.5, y=-1.0), WAVING, 0.3, 0.25, -0.4)
    event = frame(1.0, waving=True)
    viewer.on_event(FrameEvent(1.0, (*event.people, other), person_of_interest="9"))
    assert set(viewer.people) == {"7", "9"}
    assert viewer.people["7"].skeleton.points.shape == (18, 2, 3)
    assert not np.array_equal(viewer.people["7"].skeleton.colors, viewer.people["9"].skeleton.colors)
    assert viewer.people["9"].label.text.startswith("★ 9  curiosity 0.30")
    assert not viewer.people["7"].label.text.startswith("★")
    assert viewer.marker.visible
    assert viewer.marker.position == pytest.approx([2.4, -1.0, 1.66 + 0.22], abs=0.05)
    viewer.on_event(FrameEvent(2.0, (), person_of_interest=None))
    assert viewer.people == {}
    assert not viewer.marker.visible


def on_screen(camera: Any, point: np.ndarray, size: dict[str, int] = VIEWPORT) -> np.ndarray:
    """Pixel (x right, y down) of a world point in the initial view (a pinhole of vertical fov)."""
    forward = np.asarray(camera.look_at) - np.asarray(camera.position)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, (0.0, 0.0, 1.0))
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    offset = np.asarray(point) - np.asarray(camera.position)
    scale = size["height"] / 2 / np.tan(camera.fov / 2) / float(offset @ forward)
    return np.array(
        [size["width"] / 2 + scale * (offset @ right), size["height"] / 2 - scale * (offset @ up)]
    )


def test_labels_stay_on_their_person_clear_of_the_robots_face_and_the_panel(viewer: ViserViewer) -> None:
    """In the first view, from the visitors' side and above, a label over a visitor's head is drawn
    over the robot's face behind them: pinned at the bottom of their body it runs up it, never above
    their own head (so over the robot's face only where the visitor stands over it), and leftwards."""
    viewer.on_event(session_start())
    viewer.on_event(joints(0.0, lift=0.0))
    camera = viewer._server.initial_camera
    face = on_screen(camera, np.asarray(viewer.face_screen.position))
    clear = 0
    for x in (1.0, 1.5, 2.0, 2.5, 3.0):
        for y in (-1.5, -0.75, 0.0, 0.75, 1.5):
            person = PersonFrame("9", standing_person("9", x=x, y=y), WAVING, 0.5, 0.5, 0.0)
            viewer.on_event(FrameEvent(1.0, (person,), person_of_interest=None))
            label = viewer.people["9"].label
            top = on_screen(camera, np.asarray(label.position))[1] - LABEL_HEIGHT
            head_top = model.head_position(person.keypoints) + np.array([0.0, 0.0, model.HEAD_RADIUS])
            assert top > on_screen(camera, head_top)[1], (
                f"the label of the visitor at ({x}, {y}) rises above their head"
            )
            clear += top > face[1] + 40
            assert label.anchor == "bottom-right", "the label runs left of its pin: away from the panel"
    assert clear >= 20, "most visitors' labels are well below the robot's face"


def test_curiosity_plot_follows_the_people(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    for i in range(400):  # 100 frames a second
        viewer.on_event(frame(i / 100, waving=i >= 200))
    assert viewer.plot is not None
    times, curiosity = viewer.plot.data
    assert len(times) == 16  # 4 Hz of event time over 4 s
    assert curiosity[0] == pytest.approx(0.18) and curiosity[-1] == pytest.approx(0.72)


def test_the_plot_takes_people_coming_and_going_in_place(viewer: ViserViewer) -> None:
    """The browser draws a chart made anew before measuring its box (a column of legend text): the
    one chart the server holds takes the new series instead, its x range given (the client keeps
    the x range it had before a new series, shown in Chromium)."""
    viewer.on_event(session_start())
    charts = []
    for i in range(40):
        who = (frame(i / 4, waving=i >= 10).people[0],)
        if 10 <= i < 30:  # a second visitor for a while, whose curiosity raises the axis
            who = (*who, PersonFrame("9", standing_person("9", x=2.4, y=-1.0), WAVING, 3.0, 2.0, 0.0))
        viewer.on_event(FrameEvent(i / 4, who, person_of_interest="7"))
        if i in (9, 20, 39):
            assert viewer.plot is not None
            labels = [series["label"] for series in viewer.plot.series]
            assert labels == ["t (s)", "7", *(["9"] if i >= 10 else [])], (
                "people stay once seen in the window"
            )
            assert len(viewer.plot.data) == len(labels)
            assert viewer.plot.scales["y"]["range"] == (0.0, 1.0 if i < 10 else 2.0)
            times = viewer.plot.data[0]
            assert viewer.plot.scales["x"]["range"] == (times[0], times[-1]), "the x axis spans the samples"
            charts.append(viewer.plot._impl.uuid)
    assert len(set(charts)) == 1, "one chart, never removed and made anew"
    messages = viewer._server._websock_server._broadcast_buffer.message_from_id.values()
    assert [type(m).__name__ for m in messages].count("GuiUplotMessage") == 1


def test_a_decision_moves_the_highlight_and_shows_its_reason(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    viewer.on_event(decision(2.0, "read_book", "greet", "wave_hand_big", "smile"))
    assert "**State** `greet`" in viewer.status_text.content
    assert "| ▶ | **greet** ← from read_book |" in viewer.graph_text.content
    assert "person 7 waves from close by" in viewer.decision_text.content


def test_a_face_event_changes_the_screen_and_the_panel(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    viewer.on_event(FaceEvent(2.0, "angry", "😠"))
    assert np.array_equal(viewer.face_screen.image, face_image(face_shape("angry")))
    assert np.array_equal(viewer.face_panel.image, face_image(face_shape("angry")))
    assert viewer.face_panel.label == "face: angry 😠"


def test_the_next_face_blends_in_over_the_blend_time_of_the_events(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    viewer.on_event(FaceEvent(2.0, "angry", "😠"))
    angry, smile = face_image(face_shape("angry")), face_image(face_shape("smile"))
    viewer.on_event(FaceEvent(3.0, "smile", "😊"))
    assert viewer.face_panel.label == "face: smile 😊"
    assert np.array_equal(viewer.face_screen.image, angry), "the blend starts from the face shown"
    viewer.on_event(frame(3.0 + BLEND_SECONDS / 2, waving=False))
    half = face_image(FaceTransition("angry", "smile", 3.0).shape(3.0 + BLEND_SECONDS / 2))
    assert np.array_equal(viewer.face_screen.image, half)
    assert not np.array_equal(half, angry) and not np.array_equal(half, smile)
    viewer.on_event(frame(3.0 + BLEND_SECONDS, waving=False))
    assert np.array_equal(viewer.face_screen.image, smile)
    assert np.array_equal(viewer.face_panel.image, smile)


def test_a_transition_shows_the_motions_it_joins(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    viewer.on_event(TransitionStart(2.0, "read_book", "wave_hand_big", 0.8, 0))
    assert "**motion** `read_book` → `wave_hand_big` (0.8 s)" in viewer.status_text.content


def test_watchdog_and_warnings_are_shown(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    viewer.on_event(WatchdogEvent(3.0, "lost", "no frame for 0.5 s: robot to idle"))
    viewer.on_event(WarningEvent(3.5, "camera frame dropped"))
    assert "watchdog lost: no frame for 0.5 s" in viewer.status_text.content
    assert "camera frame dropped" in viewer.status_text.content


def test_a_robot_model_that_cannot_be_read_is_reported_not_raised(viewer: ViserViewer, tmp_path) -> None:
    broken = tmp_path / "robot.urdf"
    broken.write_text("<robot name='x'><link></robot>")
    viewer.on_event(session_start(urdf=broken))
    assert "could not be loaded" in viewer.status_text.content
    viewer.on_event(joints(0.1, lift=1.0))
    assert viewer.configuration == {}


def test_controls_call_the_runtime(viewer: ViserViewer, controls: RecordingControls) -> None:
    viewer.on_event(session_start())
    assert viewer.paused_control is not None and viewer.speed_control is not None
    viewer.paused_control.value = True
    viewer.speed_control.value = 2.5
    assert viewer.persona_control is not None
    viewer.persona_control.value = "Scrooge"
    assert controls.calls == [("paused", True), ("speed", 2.5), ("persona", "Scrooge")]


def test_the_session_persona_shows_in_the_selector_without_asking_for_it(
    viewer: ViserViewer, controls: RecordingControls
) -> None:
    start = session_start()
    viewer.on_event(type(start)(1.0, "Scrooge", start.robot_urdf, start.source, start.database))
    assert viewer.persona_control is not None and viewer.persona_control.value == "Scrooge"
    assert controls.calls == []


def test_without_controls_the_panel_has_none() -> None:
    viewer = open_viewer(port=0)
    try:
        assert isinstance(viewer, ViserViewer)
        assert viewer.persona_control is None
    finally:
        viewer.close()


def test_a_missing_viewer_dependency_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delitem(sys.modules, "masquerade.viewer.viser_view")
    monkeypatch.setitem(sys.modules, "viser", None)
    with pytest.raises(InputError, match=r"needs viser: install masquerade\[viewer\]"):
        open_viewer(port=0)


def test_a_new_session_with_an_unreadable_robot_drops_the_old_one(viewer: ViserViewer, tmp_path) -> None:
    viewer.on_event(session_start())
    assert viewer.configuration
    missing = tmp_path / "nowhere.urdf"
    viewer.on_event(session_start(t=5.0, urdf=missing))
    assert viewer.configuration == {}
    assert not viewer.face_screen.visible
    assert f"robot model {missing} could not be loaded" in viewer.status_text.content


def test_a_person_with_few_keypoints_is_drawn_with_what_there_is(viewer: ViserViewer) -> None:
    viewer.on_event(session_start())
    viewer.on_event(FrameEvent(0.1, (PersonFrame("x", {}, "nobody", 0.0, 0.0, 0.0),), "x"))
    assert viewer.people["x"].skeleton.points.shape == (0, 2, 3)
    assert not viewer.people["x"].head.visible
    viewer.on_event(
        FrameEvent(0.2, (PersonFrame("x", {"nose": (1.0, 0.0, 1.6)}, WAVING, 0.1, 0.1, 0.0),), "x")
    )
    assert viewer.people["x"].head.visible
    assert viewer.people["x"].head.position == pytest.approx([1.0, 0.0, 1.6])


def test_the_first_camera_sees_the_default_robots_face_from_the_visitors_side_over_their_heads() -> None:
    """Within 30° of the screen's front (+x, where visitors stand), and higher than any visitor."""
    import yourdfpy

    from masquerade.actions.robot import load_robot
    from masquerade.viewer import viser_view
    from masquerade.viewer.screen import find_screen

    urdf = yourdfpy.URDF.load(str(load_robot("default").urdf_path), build_scene_graph=True, load_meshes=False)
    screen = find_screen(urdf)
    assert screen is not None
    pose = urdf.get_transform(screen.link) @ screen.pose
    towards_camera = np.asarray(viser_view.CAMERA_POSITION) - pose[:3, 3]
    facing = pose[:3, :3] @ np.array([0.0, 0.0, -1.0])  # the picture shows towards its local -z
    cosine = towards_camera @ facing / np.linalg.norm(towards_camera)
    assert facing[0] > 0.9 and cosine > np.cos(np.radians(30.0))
    assert viser_view.CAMERA_POSITION[2] > 2.5
