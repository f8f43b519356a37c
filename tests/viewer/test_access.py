"""The live view's connection and control layer, spoken to over a real WebSocket in viser's protocol.

A page from another site is refused at once; its control messages never reach the runtime. A
value outside a control's range is refused and put back. Without an adjustable clock (a real
robot) there is no pause and no speed control at all.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import msgspec
import pytest
import viser
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import ClientConnection, connect

from masquerade.viewer import open_viewer
from masquerade.viewer.access import in_range, refusal
from masquerade.viewer.viser_view import ViserViewer


@dataclass
class Controls:
    clock_adjustable: bool = True
    personas: tuple[str, ...] = ("Minion",)
    calls: list[tuple[str, object]] = field(default_factory=list)
    notices: list[str] = field(default_factory=list)

    def set_paused(self, paused: bool) -> None:
        self.calls.append(("paused", paused))

    def set_speed(self, speed: float) -> None:
        self.calls.append(("speed", speed))

    def set_persona(self, name: str) -> None:
        self.calls.append(("persona", name))

    def notify(self, message: str) -> None:
        self.notices.append(message)


@pytest.fixture
def controls() -> Controls:
    return Controls()


def client(viewer: ViserViewer, origin: str | None) -> ClientConnection:
    """A viser client: viser counts a client as connected once it has reported its camera."""
    url = viewer.url.replace("http://", "ws://")
    connection = connect(
        url,
        origin=origin,  # type: ignore[arg-type]
        subprotocols=[f"viser-v{viser.__version__}"],  # type: ignore[list-item]
        open_timeout=10,
    )
    camera = {
        "type": "ViewerCameraMessage",
        "wxyz": (1.0, 0.0, 0.0, 0.0),
        "position": (3.0, 0.0, 1.0),
        "fov": 1.0,
        "near": 0.01,
        "far": 100.0,
        "image_height": 480,
        "image_width": 640,
        "look_at": (0.0, 0.0, 0.0),
        "up_direction": (0.0, 0.0, 1.0),
    }
    with contextlib.suppress(ConnectionClosed):  # refused already
        connection.send(msgspec.msgpack.encode(camera))
    return connection


def set_value(connection: ClientConnection, handle: object, value: object) -> None:
    uuid = handle._impl.uuid  # type: ignore[attr-defined]
    message = {"type": "GuiUpdateMessage", "uuid": uuid, "updates": {"value": value}}
    connection.send(msgspec.msgpack.encode(message))


def eventually(condition: Callable[[], bool], timeout: float = 10.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, "the view never got there"
        time.sleep(0.02)


def test_a_page_from_another_site_is_refused_and_cannot_change_the_speed(
    viewer: ViserViewer, controls: Controls
) -> None:
    with client(viewer, "http://evil.example") as evil, pytest.raises(ConnectionClosed) as closed:
        set_value(evil, viewer.speed_control, 10.0)
        while True:
            evil.recv(timeout=10)
    assert closed.value.rcvd is not None and closed.value.rcvd.code == 1008
    eventually(lambda: bool(controls.notices))
    assert "cross-origin connection from 'http://evil.example'" in controls.notices[0]
    assert controls.calls == []
    assert viewer.speed_control is not None and viewer.speed_control.value == 1.0


def test_a_value_outside_the_controls_range_is_refused_and_put_back(
    viewer: ViserViewer, controls: Controls
) -> None:
    own_page = viewer.url
    with client(viewer, own_page) as page:
        set_value(page, viewer.speed_control, 1000.0)
        eventually(lambda: bool(controls.notices))
        assert viewer.speed_control is not None
        eventually(lambda: viewer.speed_control is not None and viewer.speed_control.value == 1.0)
        set_value(page, viewer.speed_control, 2.0)
        eventually(lambda: bool(controls.calls))
    assert controls.calls == [("speed", 2.0)]
    assert "value 1000.0 refused" in controls.notices[0]


def test_without_an_adjustable_clock_there_is_no_pause_and_no_speed() -> None:
    real = Controls(clock_adjustable=False)
    viewer = open_viewer("viser", port=0, controls=real)
    try:
        assert isinstance(viewer, ViserViewer)
        assert viewer.speed_control is None and viewer.paused_control is None
        assert viewer.persona_control is not None
    finally:
        viewer.close()


@pytest.mark.parametrize(
    ("headers", "refused"),
    [
        ({"Host": "127.0.0.1:8080"}, None),
        ({"Host": "localhost:8080", "Origin": "http://localhost:8080"}, None),
        ({"Host": "127.0.0.1:8080", "Origin": "http://evil.example"}, "cross-origin"),
        ({"Host": "127.0.0.1:8080", "Origin": "http://127.0.0.1:9999"}, "cross-origin"),
        (
            {"Host": "evil.example:8080", "Origin": "http://evil.example:8080"},
            "is not this view",
        ),  # rebinding
        ({}, "is not this view"),
    ],
)
def test_host_and_origin_must_name_this_view(headers: dict[str, str], refused: str | None) -> None:
    reason = refusal(headers, "127.0.0.1", 8080)
    assert reason is None if refused is None else refused in str(reason)


def test_in_range_wants_a_finite_number_within_bounds() -> None:
    assert in_range(2.0, 0.1, 10.0) and in_range(10, 0.1, 10.0)
    assert not any(in_range(v, 0.1, 10.0) for v in (1000.0, 0.0, float("nan"), float("inf"), True, "2"))
