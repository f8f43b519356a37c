"""The viser front end: the robot from its URDF, the people's skeletons, the face, the panel.

It subscribes to the runtime's events and draws them; it never drives the runtime except through
the `RuntimeControls` the panel's controls call. Joint and face updates are throttled on the events'
own clock (`model.RateLimiter`), so a runtime faster than real time does not flood the browser, and a
face change blends over its `FaceTransition` by event time, so a replay or a paused run blends alike.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import viser
import viser.transforms as vtf
import yourdfpy
from viser.extras import ViserUrdf

from masquerade.actions.faces import FaceTransition, emoji, face_shape
from masquerade.events import (
    DecisionEvent,
    Event,
    FaceEvent,
    FrameEvent,
    JointsEvent,
    SessionStart,
    TransitionStart,
    WarningEvent,
    WatchdogEvent,
)
from masquerade.viewer import access, model
from masquerade.viewer.face import face_image
from masquerade.viewer.screen import Screen, find_screen

if TYPE_CHECKING:
    from masquerade.viewer import RuntimeControls

# The first view: from the visitors' side (ahead of the robot, a little to its right) and above their
# heads, so the robot's face screen faces the camera and stays readable (within 30° of its front),
# visitors seldom hide the robot and people coming in from either side are seen. The point looked at sits a
# little to the view's right of the robot, so the scene clears the panel on the right.
CAMERA_POSITION = (4.6, -1.5, 3.2)
CAMERA_LOOK_AT = (0.9, 0.3, 1.0)
CAMERA_FOV = np.radians(50.0)
POI_COLOUR = (255, 200, 0)
MAX_ALERTS = 4
# Places of the panel's sections (the plot is added once there is data).
ROBOT_ORDER, CONTROLS_ORDER, PLOT_ORDER, GRAPH_ORDER = 1.0, 2.0, 3.0, 4.0


def _css(colour: tuple[int, int, int]) -> str:
    return "#{:02x}{:02x}{:02x}".format(*colour)


@dataclass(slots=True)
class PersonNodes:
    """The scene nodes drawing one person."""

    skeleton: viser.LineSegmentsHandle
    head: viser.IcosphereHandle
    nose: viser.IcosphereHandle
    label: viser.LabelHandle


class ViserViewer:
    """A `Viewer` serving a viser scene and panel; `url` is where to open it."""

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 8080,
        controls: RuntimeControls | None = None,
        joint_rate: float = 30.0,
        face_rate: float = 30.0,
        plot_rate: float = 4.0,
        plot_window: float = 60.0,
    ) -> None:
        self._host = host
        self._controls = controls
        self._server = viser.ViserServer(host=host, port=port, verbose=False)
        self._refused = access.guard_connections(self._server, host, self._notify)
        self._joint_limiter = model.RateLimiter(joint_rate)
        self._face_limiter = model.RateLimiter(face_rate)
        self._face: FaceTransition | None = None
        self._face_shown = True
        self._plot_limiter = model.RateLimiter(plot_rate)
        self._history = model.CuriosityHistory(plot_window)
        self._colours = model.PersonColours()
        self.people: dict[str, PersonNodes] = {}
        self._database: dict[str, Any] = {}
        self._urdf_path: str | None = None
        self._urdf: yourdfpy.URDF | None = None
        self._urdf_view: ViserUrdf | None = None
        self._screen: Screen | None = None
        self._configuration = np.zeros(0)
        self._joint_index: dict[str, int] = {}
        self._pending_joints = False
        self._session: SessionStart | None = None
        self._state: str | None = None
        self._previous_state: str | None = None
        self._decision: DecisionEvent | None = None
        self._alerts: tuple[str, ...] = ()
        self._motion: str | None = None
        self._t = 0.0
        self._controls_personas: tuple[str, ...] = ()
        self.persona_control: viser.GuiDropdownHandle[str] | None = None
        self.joint_updates = 0
        """How many joint configurations were sent to the browser (after throttling)."""
        self._build_scene()
        self._build_panel()

    @property
    def url(self) -> str:
        return f"http://{self._host}:{self._server.get_port()}"

    @property
    def configuration(self) -> dict[str, float]:
        """The joint positions last drawn, by actuated joint name."""
        if self._urdf is None:
            return {}
        return {name: float(self._urdf.cfg[i]) for i, name in enumerate(self._urdf.actuated_joint_names)}

    def close(self) -> None:
        self._server.stop()

    # The scene and the panel.

    def _build_scene(self) -> None:
        scene = self._server.scene
        scene.set_up_direction("+z")
        scene.add_grid("/floor", width=8.0, height=8.0, position=(2.0, 0.0, 0.0))
        camera = self._server.initial_camera
        camera.position, camera.look_at, camera.fov = CAMERA_POSITION, CAMERA_LOOK_AT, CAMERA_FOV
        # the world is the robot's body frame (x its front, z = 0 the floor): the URDF goes under this
        # root, turned by the robot config's `front` so the body faces +x, the people's side, and lifted
        # by its `base_height` onto the floor
        self.robot_root = scene.add_frame("/robot", show_axes=False)
        neutral = face_image(face_shape("neutral"))
        self.face_screen = scene.add_image("/robot/face", neutral, 0.16, 0.12, visible=False)
        self.marker = scene.add_icosphere("/person_of_interest", radius=0.06, color=POI_COLOUR, visible=False)

    def _build_panel(self) -> None:
        gui = self._server.gui
        gui.configure_theme(control_width="large", show_share_button=False)
        with gui.add_folder("Robot", order=ROBOT_ORDER):
            self.status_text = gui.add_markdown(model.status_markdown(model.Status()))
            neutral = face_image(face_shape("neutral"))
            self.face_panel = gui.add_image(neutral, label="face: neutral", format="png")
            self.decision_text = gui.add_markdown(model.decision_markdown(None))
        if self._controls is not None:
            self._add_controls(self._controls)
        self.plot: viser.GuiUplotHandle | None = None
        with gui.add_folder("Behaviour graph", order=GRAPH_ORDER):
            self.graph_text = gui.add_markdown("*Waiting for the session to start.*")

    def _add_controls(self, controls: RuntimeControls) -> None:
        """Pause and speed only where the clock may change (a simulated robot); every value checked."""
        gui = self._server.gui
        self.paused_control: viser.GuiCheckboxHandle | None = None
        self.speed_control: viser.GuiSliderHandle[float] | None = None
        with gui.add_folder("Controls", order=CONTROLS_ORDER):
            if controls.clock_adjustable:
                paused = gui.add_checkbox("Paused", initial_value=False)
                speed = gui.add_slider("Speed", min=0.1, max=10.0, step=0.1, initial_value=1.0)
                self._checked(paused, lambda v: isinstance(v, bool), controls.set_paused)
                self._checked(speed, lambda v: access.in_range(v, speed.min, speed.max), controls.set_speed)
                self.paused_control, self.speed_control = paused, speed
            self._controls_personas = tuple(controls.personas)
            if self._controls_personas:
                persona = gui.add_dropdown("Persona", self._controls_personas)
                self._checked(persona, lambda v: v in self._controls_personas, self._choose_persona)
                self.persona_control = persona

    def _checked(self, handle: Any, valid: Callable[[Any], bool], apply: Callable[[Any], None]) -> None:
        """Call `apply` with a control's new value when it comes from an accepted connection and is
        valid; otherwise put the last accepted value back and report the refusal."""
        accepted = [handle.value]

        def update(event: viser.GuiEvent[Any]) -> None:
            value = handle.value
            if value == accepted[0]:
                return  # nothing changed (the value put back after a refusal)
            if event.client_id is not None and (event.client_id in self._refused or not valid(value)):
                self._notify(f"viewer control {handle.label}: value {value!r} refused")
                handle.value = accepted[0]
                return
            accepted[0] = value
            apply(value)

        handle.on_update(update)

    def _choose_persona(self, name: str) -> None:
        if self._controls is not None and (self._session is None or name != self._session.persona):
            self._controls.set_persona(name)

    def _notify(self, message: str) -> None:
        if self._controls is not None:
            self._controls.notify(message)

    # Events.

    def on_event(self, event: Event) -> None:
        self._t = event.t
        if isinstance(event, SessionStart):
            self._start_session(event)
        elif isinstance(event, JointsEvent):
            self._set_joints(event)
        elif isinstance(event, FrameEvent):
            self._show_people(event)
        elif isinstance(event, FaceEvent):
            self._change_face(event.t, event.face, event.emoji)
        elif isinstance(event, DecisionEvent):
            self._show_decision(event)
        elif isinstance(event, TransitionStart):
            self._motion = f"`{event.from_motion}` → `{event.to_motion}` ({event.duration:.1f} s)"
            self._refresh_text()
        elif isinstance(event, WatchdogEvent):
            self._alert(f"watchdog {event.status}: {event.message}")
        elif isinstance(event, WarningEvent):
            self._alert(event.message)
        if self._pending_joints and self._joint_limiter.due(event.t):
            self._render_joints()
        self._render_face(event.t)

    def _start_session(self, event: SessionStart) -> None:
        self._session = event
        self._database = event.database
        self._state = event.database.get("initial_state")
        self._previous_state = None
        self._decision = None
        self._face = None
        if event.robot_urdf != self._urdf_path:
            self._load_robot(event.robot_urdf)
        self.robot_root.wxyz = vtf.SO3.from_z_radians(-event.robot_front).wxyz
        self.robot_root.position = (0.0, 0.0, event.robot_base_height)
        if self.persona_control is not None and event.persona in self._controls_personas:
            # viser declares `value` with a setter that mypy reads as read-only through its generics.
            self.persona_control.value = event.persona  # type: ignore[misc]
        self._refresh_text()

    def _load_robot(self, path: str) -> None:
        if self._urdf_view is not None:
            with warnings.catch_warnings():
                # ViserUrdf.remove() removes each link after its parent took it along, and warns so.
                warnings.simplefilter("ignore", UserWarning)
                self._urdf_view.remove()
        self._urdf, self._urdf_view, self._screen = None, None, None
        self.face_screen.visible = False
        self._urdf_path = path
        try:
            urdf = yourdfpy.URDF.load(
                path,
                build_scene_graph=True,
                load_meshes=True,
                filename_handler=partial(yourdfpy.filename_handler_magic, dir=Path(path).parent),
            )
        except Exception as error:
            # yourdfpy trips over a malformed file with whatever its parser raises (KeyError, lxml's
            # errors, ValueError); an observer reports it and must not stop the runtime.
            self._alert(f"robot model {path} could not be loaded: {error}")
            return
        self._urdf = urdf
        self._urdf_view = ViserUrdf(self._server, urdf, root_node_name="/robot")
        self._configuration = np.zeros(len(urdf.actuated_joint_names))
        self._joint_index = {name: i for i, name in enumerate(urdf.actuated_joint_names)}
        self._screen = find_screen(urdf)
        if self._screen is not None:
            self.face_screen.render_width = self._screen.width
            self.face_screen.render_height = self._screen.height
            self.face_screen.visible = True
        self._render_joints()

    def _set_joints(self, event: JointsEvent) -> None:
        if self._urdf is None:
            return
        for name, position in zip(event.names, event.positions, strict=True):
            index = self._joint_index.get(name)
            if index is not None:
                self._configuration[index] = position
        self._pending_joints = True

    def _render_joints(self) -> None:
        if self._urdf_view is None or self._urdf is None:
            return
        with self._server.atomic():
            self._urdf_view.update_cfg(self._configuration)
            if self._screen is not None:
                pose = self._urdf.get_transform(self._screen.link) @ self._screen.pose
                self.face_screen.wxyz = vtf.SO3.from_matrix(pose[:3, :3]).wxyz
                self.face_screen.position = pose[:3, 3]
        self._pending_joints = False
        self.joint_updates += 1

    def _show_people(self, event: FrameEvent) -> None:
        present = {person.id for person in event.people}
        for gone in set(self.people) - present:
            nodes = self.people.pop(gone)
            for handle in (nodes.skeleton, nodes.head, nodes.nose, nodes.label):
                handle.remove()
        self.marker.visible = False
        for person in event.people:
            of_interest = person.id == event.person_of_interest
            segments = model.skeleton_segments(person.keypoints)
            head = model.head_position(person.keypoints)
            nodes = self.people.get(person.id) or self._add_person(person.id, segments)
            nodes.skeleton.points = segments
            nodes.head.visible = head is not None
            tip = model.nose_tip(person.keypoints, head) if head is not None else None
            nodes.nose.visible = tip is not None
            if head is not None:
                nodes.head.position = head
            if tip is not None:
                nodes.nose.position = tip
            nodes.label.text = model.person_label(person, of_interest)
            nodes.label.position = model.label_position(person.keypoints)
            if of_interest:
                self.marker.position = model.above_head(person.keypoints, 0.22)
                self.marker.visible = True
        if self._plot_limiter.due(event.t):
            self._history.add(event.t, event.people)
            self._draw_plot()
            self._refresh_text()

    def _add_person(self, person: str, segments: np.ndarray) -> PersonNodes:
        scene = self._server.scene
        colour = self._colours(person)
        nodes = PersonNodes(
            # limbs as thick as a person's (world units), and a dark nose on the head where they look
            scene.add_line_segments(f"/people/{person}/skeleton", segments, colour, thickness=0.09),
            scene.add_icosphere(f"/people/{person}/head", radius=model.HEAD_RADIUS, color=colour),
            scene.add_icosphere(f"/people/{person}/nose", radius=0.045, color=(40, 40, 40)),
            # the label runs up and left from its pin (`model.label_position`), away from the panel
            scene.add_label(f"/people/{person}/label", "", anchor="bottom-right"),
        )
        self.people[person] = nodes
        return nodes

    def _draw_plot(self) -> None:
        """One chart, changed in place atomically: a chart made anew (as people came and went) was
        drawn before its box was measured, as a column of legend text (uPlot at zero width)."""
        times, values = self._history.series()
        ids = tuple(values)
        if len(times) < 2 or not ids:
            return
        data = (times, *(values[i] for i in ids))
        # Ranges given: uPlot cannot range y over the NaN of a person's absence, and viser's client
        # (keeping a zoom across updates) kept the old x range when a series was added.
        scales: dict[str, viser.uplot.Scale] = {
            "x": {"time": False, "range": (float(times[0]), float(times[-1]))},
            "y": {"auto": False, "range": (0.0, model.plot_top(values.values()))},
        }
        series = (
            viser.uplot.Series(label="t (s)"),
            *(viser.uplot.Series(label=i, stroke=_css(self._colours(i)), width=2) for i in ids),
        )
        if self.plot is None:
            self.plot = self._server.gui.add_uplot(
                data, series, title="refined curiosity", scales=scales, aspect=1.6, order=PLOT_ORDER
            )
            return
        with self._server.atomic():
            if tuple(s["label"] for s in self.plot.series[1:]) != ids:
                self.plot.series = series
            self.plot.scales, self.plot.data = scales, data

    def _change_face(self, t: float, face: str, face_emoji: str) -> None:
        """Blend to `face` unless shown. A decision's face is taken from the decision (its FaceEvent
        comes after the motion's start), so the panel never shows the previous state's face beside it;
        a face with no decision (the robot going to rest) is named under the decision line."""
        previous = self._face.face if self._face is not None else None
        if face != previous:
            self._face = FaceTransition(previous, face, t)
            self._face_shown = False
        self.face_panel.label = f"face: {face} {face_emoji}".rstrip()
        if self._decision is not None and face != self._decision.face:
            self.decision_text.content = model.decision_markdown(self._decision, (t, face))

    def _render_face(self, t: float) -> None:
        """Draw the face's blend at t (throttled), and its end once when the blend is over."""
        if self._face is None or self._face_shown:
            return
        done = self._face.done(t)
        if done or self._face_limiter.due(t):
            picture = face_image(self._face.shape(t))
            self.face_screen.image = picture
            self.face_panel.image = picture
            self._face_shown = done

    def _show_decision(self, event: DecisionEvent) -> None:
        self._previous_state, self._state = event.previous_state, event.state
        self._decision = event
        self.decision_text.content = model.decision_markdown(event)
        self._change_face(event.t, event.face, emoji(event.face))
        self._refresh_text()

    def _alert(self, message: str) -> None:
        self._alerts = (*self._alerts, f"{self._t:.1f} s: {message}")[-MAX_ALERTS:]
        self._refresh_text()

    def _refresh_text(self) -> None:
        session = self._session
        self.status_text.content = model.status_markdown(
            model.Status(
                persona=session.persona if session else "",
                source=session.source if session else "",
                state=self._state,
                motion=self._motion,
                t=self._t,
                alerts=self._alerts,
            )
        )
        if self._database:
            self.graph_text.content = model.graph_markdown(self._database, self._state, self._previous_state)
