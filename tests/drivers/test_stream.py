"""The stream driver: a real WebSocket client on 127.0.0.1 receives the documented messages."""

from __future__ import annotations

import base64
import json
import socket
import time
import xml.etree.ElementTree as ET

import pytest
from driver_clock import ManualClock
from websockets.sync.client import connect

from masquerade.actions.commands import JointCommand, JointSpec
from masquerade.actions.faces import face_command
from masquerade.drivers import open_driver
from masquerade.drivers.messages import DriverMessage, FaceMessage, HelloMessage, JointsMessage, decode
from masquerade.drivers.stream import StreamDriver
from masquerade.io import InputError

NAMES = ("waist_yaw", "head_pan", "r_shoulder")


def joint_command(t: float, x: float) -> JointCommand:
    return JointCommand(t, NAMES, (x, -x / 2, -x), (0.1, 0.0, -0.1), (0.0, 0.0, 0.0))


def wait_for_subscribers(driver: StreamDriver, count: int) -> None:
    deadline = time.monotonic() + 5.0
    while driver.subscribers < count:
        assert time.monotonic() < deadline, "the subscriber never registered"
        time.sleep(0.01)


def test_a_client_receives_hello_face_and_joints(joints: tuple[JointSpec, ...], clock: ManualClock) -> None:
    driver = open_driver("stream:ws://127.0.0.1:0", joints, clock=clock)
    assert isinstance(driver, StreamDriver)
    assert driver.url.startswith("ws://127.0.0.1:")
    try:
        with connect(driver.url, open_timeout=5) as client:
            hello = json.loads(client.recv(timeout=5))
            assert hello["type"] == "hello" and hello["format"] == "masquerade.drivers/1"
            assert [j["name"] for j in hello["joints"]] == list(NAMES)
            assert HelloMessage.model_validate(hello).joints[2].spec() == joints[2]
            wait_for_subscribers(driver, 1)

            driver.show_face(face_command(0.0, "excited"))
            start = clock.now
            for k in range(20):
                clock.now = start + 0.01 * k
                driver.send(joint_command(0.01 * k, 0.0005 * k))
            clock.now = start + 0.2
            driver.send(joint_command(0.2, 7.0))  # out of range: refused
            driver.send(joint_command(0.21, 0.9))  # too far for 10 ms: arrives as a limited move

            face = decode(client.recv(timeout=5))
            assert isinstance(face, FaceMessage)
            assert (face.face, face.emoji) == ("excited", "🤩")
            assert face.svg is not None and ET.fromstring(face.svg).tag.endswith("svg")
            received = [decode(client.recv(timeout=5)) for _ in range(21)]
            assert all(isinstance(m, JointsMessage) for m in received)
            commands = [m.command() for m in received if isinstance(m, JointsMessage)]
            assert [c.t for c in commands] == [0.01 * k for k in range(20)] + [0.21]
            assert commands[5] == joint_command(0.05, 0.0025)
            last = commands[-1]
            for spec, position in zip(joints, last.positions, strict=True):
                assert spec.lower <= position <= spec.upper
            assert last.positions[0] < 0.1
    finally:
        driver.close()


def test_a_late_subscriber_gets_the_current_face_and_state(joints: tuple[JointSpec, ...]) -> None:
    with open_driver("stream:ws://127.0.0.1:0", joints, rest=(0.3, -0.15, -0.3)) as driver:
        assert isinstance(driver, StreamDriver)
        driver.show_face(face_command(1.0, "cry"))
        driver.send(joint_command(1.0, 0.3))
        with connect(driver.url, open_timeout=5) as client:
            kinds = [DriverMessage.model_validate_json(client.recv(timeout=5)).root for _ in range(3)]
        assert [m.type for m in kinds] == ["hello", "face", "joints"]
        assert isinstance(kinds[2], JointsMessage) and kinds[2].positions == (0.3, -0.15, -0.3)


def stalled_subscriber(url: str) -> socket.socket:
    """A WebSocket client that completes the opening handshake and then never reads again."""
    host, port = url.removeprefix("ws://").split(":")
    stalled = socket.create_connection((host, int(port)), timeout=5)
    stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    key = base64.b64encode(b"masquerade-test!").decode()
    stalled.sendall(
        f"GET / HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n".encode()
    )
    response = b""
    while b"\r\n\r\n" not in response:
        response += stalled.recv(1)
    assert response.startswith(b"HTTP/1.1 101")
    return stalled


def test_send_never_waits_for_a_subscriber_that_does_not_read(joints: tuple[JointSpec, ...]) -> None:
    with open_driver("stream:ws://127.0.0.1:0", joints) as driver:
        assert isinstance(driver, StreamDriver)
        with stalled_subscriber(driver.url):
            wait_for_subscribers(driver, 1)
            start = time.perf_counter()
            for k in range(5000):
                driver.send(joint_command(0.01 * k, 0.0))
            elapsed = time.perf_counter() - start
    assert elapsed < 2.0, f"5000 sends took {elapsed:.3f} s"


def test_the_message_schema_is_published() -> None:
    schema = DriverMessage.model_json_schema()
    kinds = {name for name in schema["$defs"]}
    assert {"HelloMessage", "JointsMessage", "FaceMessage", "JointLimits"} <= kinds
    assert schema["discriminator"]["propertyName"] == "type"


def test_a_taken_port_or_a_bad_url_is_a_clear_error(joints: tuple[JointSpec, ...]) -> None:
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        with pytest.raises(InputError, match=f"cannot listen on 127.0.0.1:{port}"):
            open_driver(f"stream:ws://127.0.0.1:{port}", joints)
    for bad in ("stream:http://127.0.0.1:80", "stream:ws://127.0.0.1:port", "stream:ws://:80"):
        with pytest.raises(InputError, match="stream"):
            open_driver(bad, joints)
