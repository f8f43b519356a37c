"""Real processes, a real robot on the stream driver's far side measuring speeds on the wall clock.

A `masquerade run` subprocess drives a stream robot on 127.0.0.1; a `SpeedMonitor` client takes
every joint command with its arrival time. Frozen (SIGSTOP for 3 s, then SIGCONT) or stopped by
SIGTERM or SIGHUP, the robot never sees more than 1.1 × a joint's max velocity, and a stopped run
ends at the rest pose at zero velocity. Watching a video pipe that freezes (a FIFO kept open, nothing
written), the robot keeps getting a command every tick, goes to rest and back, and SIGTERM during
the freeze still ends at rest. A hostile recording replayed to a stream robot forwards
nothing outside this robot's limits. A page from another site cannot reach the live view.
"""

from __future__ import annotations

import contextlib
import http.server
import itertools
import json
import math
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import msgspec
import numpy as np
import pytest
import viser
import zstandard
from tests.ros2.test_ros2_source import environment, zed_publisher
from tests.test_safety_runtime import rest_seconds
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import ClientConnection, connect

from masquerade.actions.robot import load_robot
from masquerade.drivers.monitor import WINDOW, Arrival, SpeedMonitor, window_speeds
from masquerade.drivers.record import read_recording
from masquerade.events import WarningEvent, WatchdogEvent, read_event_log

pytestmark = pytest.mark.slow

CLI = [sys.executable, "-c", "from masquerade.cli import main; main()"]
START_TIMEOUT = 120.0  # a loaded CI machine takes its time loading the action library


@dataclass
class Run:
    process: subprocess.Popen[str]
    monitor: SpeedMonitor
    log: Path


@contextmanager
def running(
    tmp_path: Path,
    seconds: float,
    *options: str,
    source: str = "sim:greeting",
    env: dict[str, str] | None = None,
) -> Iterator[Run]:
    """`masquerade run` (on a scripted greeting), driving a stream robot that a monitor listens to."""
    log = tmp_path / "events.jsonl"
    arguments = ["--persona", "minion", "--source", source, "--driver", "stream:ws://127.0.0.1:0"]
    process = subprocess.Popen(
        [*CLI, "run", *arguments, "--seconds", str(seconds), "--log", str(log), *options],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        assert process.stdout is not None
        line = process.stdout.readline()
        if "stream is at ws://" not in line:
            process.kill()
            pytest.fail(f"no stream URL: {line}{process.stderr.read() if process.stderr else ''}")
        monitor = SpeedMonitor(line.rsplit(" ", 1)[1].strip())
        try:
            yield Run(process, monitor, log)
        finally:
            monitor.close()
    finally:
        if process.poll() is None:
            process.kill()
        process.wait(timeout=30)


def wait_for_motion(monitor: SpeedMonitor, timeout: float = 60.0) -> None:
    """Until some joint has moved faster than 0.1 rad/s over the last window."""
    deadline = time.monotonic() + timeout
    names = [spec.name for spec in monitor.joints]
    while time.monotonic() < deadline:
        now = time.monotonic()
        recent = [a for a in list(monitor.arrivals) if a.at >= now - 2 * WINDOW]
        if len(recent) > 2 and max(window_speeds(recent, names)) > 0.1:
            return
        time.sleep(0.05)
    pytest.fail("the robot never moved")


def test_a_frozen_run_resumes_without_a_burst(tmp_path: Path) -> None:
    with running(tmp_path, seconds=40.0) as run:
        wait_for_motion(run.monitor)
        run.process.send_signal(signal.SIGSTOP)
        time.sleep(3.0)
        run.process.send_signal(signal.SIGCONT)
        resumed = time.monotonic()
        time.sleep(2.0)
        run.process.send_signal(signal.SIGTERM)
        run.process.wait(timeout=60)
        ratio = run.monitor.ratio(load_robot("default").joints)
        after = [a for a in run.monitor.arrivals if resumed <= a.at <= resumed + WINDOW]
    assert ratio <= 1.1, f"the robot saw {ratio:.2f} × max velocity"
    assert len(after) < 1.5 * WINDOW * 100  # about one command a tick, not the 3 s missed at once
    events = read_event_log(run.log)
    assert any(isinstance(e, WatchdogEvent) and "the loop was held" in e.message for e in events)


@pytest.mark.parametrize("number", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_and_sighup_bring_the_robot_to_rest_within_its_limits(tmp_path: Path, number: int) -> None:
    robot = load_robot("default")
    with running(tmp_path, seconds=40.0) as run:
        wait_for_motion(run.monitor)
        run.process.send_signal(number)
        run.process.wait(timeout=60)
        assert run.process.stderr is not None
        stderr = run.process.stderr.read()
        arrivals = list(run.monitor.arrivals)
    assert run.process.returncode == 128 + number, stderr
    assert "Traceback" not in stderr
    last = arrivals[-1].command
    assert last.positions == tuple(robot.rest_pose.tolist())
    assert not any(last.velocities) and not any(last.accelerations)
    ratio = run.monitor.ratio(robot.joints)
    assert ratio <= 1.1, f"the robot saw {ratio:.2f} × max velocity"
    lines = run.log.read_text(encoding="utf-8").splitlines()
    assert lines and json.loads(lines[-1])  # the event log was closed whole


def viser_client(url: str, origin: str) -> ClientConnection:
    return connect(
        url,
        origin=origin,  # type: ignore[arg-type]
        subprotocols=[f"viser-v{viser.__version__}"],  # type: ignore[list-item]
        open_timeout=10,
    )


def viser_messages(frames: list[bytes]) -> list[dict[str, object]]:
    """The messages in viser's frames: 8 bytes of size, 8 of compressed size, zstd msgpack, buffers."""
    messages = []
    for frame in frames:
        size, packed = int.from_bytes(frame[:8], "little"), int.from_bytes(frame[8:16], "little")
        inner = zstandard.ZstdDecompressor().decompress(frame[16 : 16 + packed], max_output_size=size)
        messages.extend(msgspec.msgpack.decode(inner)["messages"])
    return messages


def test_a_page_from_another_site_cannot_touch_a_real_robots_run(tmp_path: Path) -> None:
    with running(tmp_path, 40.0, "--viewer", "--port", "0") as run:
        assert run.process.stdout is not None
        line = ""
        while "the live view is at http://" not in line:  # after viser's own banner
            line = run.process.stdout.readline()
            assert line, "the view never started"
        page = line.split(" at ", 1)[1].split()[0]
        ws = page.replace("http://", "ws://")
        frames: list[bytes] = []
        with viser_client(ws, "http://evil.example") as evil, pytest.raises(ConnectionClosed) as closed:
            while True:
                frames.append(evil.recv(timeout=10))  # type: ignore[arg-type]
        assert closed.value.rcvd is not None and closed.value.rcvd.code == 1008 and not frames
        with viser_client(ws, page) as own:  # the view's own page gets its panel: no pause, no speed
            deadline = time.monotonic() + 5.0
            with contextlib.suppress(TimeoutError):
                while time.monotonic() < deadline:
                    frames.append(own.recv(timeout=1))  # type: ignore[arg-type]
        kinds = {message["type"] for message in viser_messages(frames)}
        assert "GuiDropdownMessage" in kinds  # the persona selector
        assert not kinds & {"GuiSliderMessage", "GuiCheckboxMessage"}
        wait_for_motion(run.monitor)
        run.process.send_signal(signal.SIGINT)
        run.process.wait(timeout=60)
        ratio = run.monitor.ratio(load_robot("default").joints)
    assert run.process.returncode == 128 + signal.SIGINT
    assert ratio <= 1.1
    warnings = [e.message for e in read_event_log(run.log) if isinstance(e, WarningEvent)]
    assert any(
        "viewer connection refused: cross-origin connection from 'http://evil.example'" in w for w in warnings
    )


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def hostile_recording(path: Path) -> None:
    """4 s at the rest pose (time for the robot to connect), then a jump to 10.2 rad on every joint,
    with a hello line claiming ±100 rad and 100 rad/s."""
    robot = load_robot("default")
    rest = robot.rest_pose.tolist()
    hello = {
        "type": "hello",
        "format": "masquerade.drivers/1",
        "joints": [
            {"name": s.name, "lower": -100.0, "upper": 100.0}
            | {"max_velocity": 100.0, "max_acceleration": 1000.0, "max_jerk": 1e4}
            for s in robot.joints
        ],
    }
    names = list(robot.joint_names)
    lines = [json.dumps(hello)]
    for k in range(400):
        lines.append(json.dumps({"type": "joints", "t": 0.01 * k, "names": names, "positions": rest}))
    for k in range(400, 450):
        wild = [10.2 if k % 2 else r + 0.5 for r in rest]
        lines.append(json.dumps({"type": "joints", "t": 0.01 * k, "names": names, "positions": wild}))
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    assert len(read_recording(path).commands) == 450


def test_a_hostile_replay_forwards_nothing_outside_this_robots_limits(tmp_path: Path) -> None:
    robot = load_robot("default")
    recording = tmp_path / "hostile.jsonl"
    hostile_recording(recording)
    url = f"ws://127.0.0.1:{free_port()}"
    process = subprocess.Popen(
        [*CLI, "drivers", "replay", str(recording), "--driver", f"stream:{url}"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + START_TIMEOUT
        while True:
            try:
                monitor = SpeedMonitor(url, open_timeout=2.0)
                break
            except OSError:
                assert process.poll() is None and time.monotonic() < deadline, "the replay never listened"
                time.sleep(0.1)
        _, err = process.communicate(timeout=60)
        time.sleep(0.2)
        monitor.close()
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 0, err
    assert "limits are not this robot's" in err and "past limit" in err
    assert monitor.joints == robot.joints  # the hello the robot gets carries this machine's limits
    assert monitor.arrivals, "nothing reached the robot"
    for arrival in monitor.arrivals:
        for spec, position in zip(robot.joints, arrival.command.positions, strict=True):
            assert spec.lower <= position <= spec.upper
    assert monitor.ratio(robot.joints) <= 1.1


class Encoder:
    """Writes a clip as y4m at the clip's rate, again and again, to each stream it is given (a pipe,
    an HTTP response); cleared, `flowing` freezes it: the stream stays open and nothing is written."""

    def __init__(self, clip: Path, size: tuple[int, int] = (320, 240)) -> None:
        import cv2

        capture = cv2.VideoCapture(str(clip))
        self.frame_rate = capture.get(cv2.CAP_PROP_FPS)
        self._frames = []
        while (read := capture.read())[0]:
            self._frames.append(cv2.cvtColor(cv2.resize(read[1], size), cv2.COLOR_BGR2YUV_I420).tobytes())
        self._header = f"YUV4MPEG2 W{size[0]} H{size[1]} F{round(self.frame_rate)}:1 Ip A1:1 C420jpeg\n"
        self.flowing = threading.Event()
        self.flowing.set()
        self.last_write = math.inf
        self._closed = threading.Event()

    def write_to(self, stream: BinaryIO) -> None:
        with contextlib.suppress(OSError):  # the reader went away
            stream.write(self._header.encode())
            for k in itertools.count():
                while not self.flowing.wait(0.05):
                    if self._closed.is_set():
                        return
                if self._closed.is_set():
                    return
                stream.write(b"FRAME\n" + self._frames[k % len(self._frames)])
                stream.flush()
                self.last_write = time.monotonic()
                time.sleep(1.0 / self.frame_rate)

    def freeze(self) -> float:
        """Stop writing; returns when the last frame went out (monotonic)."""
        self.flowing.clear()
        time.sleep(2.0 / self.frame_rate)
        return self.last_write

    def close(self) -> None:
        self._closed.set()


@contextmanager
def video_feed(kind: str, encoder: Encoder, folder: Path) -> Iterator[str]:
    """The `video:` source spec of the encoder's output: a named pipe, or a stream over HTTP."""
    if kind == "pipe":
        path = folder / "camera.y4m"
        os.mkfifo(path)

        def feed() -> None:
            with path.open("wb") as pipe:  # waits for the reader
                encoder.write_to(pipe)

        threading.Thread(target=feed, name="pipe", daemon=True).start()
        yield f"video:{path}"
        return

    class Camera(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:
            self.send_response(200)
            self.send_header("Content-Type", "video/x-yuv4mpeg")
            self.end_headers()
            encoder.write_to(self.wfile)

        def log_message(self, *_: object) -> None:
            return None

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Camera)
    threading.Thread(target=server.serve_forever, name="http", daemon=True).start()
    try:
        yield f"video:http://127.0.0.1:{server.server_address[1]}/camera.y4m"
    finally:
        encoder.close()
        server.shutdown()
        server.server_close()


@dataclass
class Frozen:
    """What a robot-side client saw of a run whose source froze twice, the second time until SIGTERM."""

    frozen: float  # when the first freeze began (monotonic)
    stopped: float  # seconds from SIGTERM to the process's end
    stderr: str
    arrivals: list[Arrival]


def freeze_twice_then_stop(run: Run, freeze: Callable[[], float], thaw: Callable[[], None]) -> Frozen:
    """A source frozen for 3 s while the robot plays, thawed for 3 s, frozen again: SIGTERM 1 s in."""
    wait_for_motion(run.monitor)
    time.sleep(2.0)  # the person seen and answered
    frozen = freeze()
    time.sleep(3.0)
    thaw()
    time.sleep(3.0)
    freeze()
    time.sleep(1.0)  # into the second freeze: the robot stands at rest, the source says nothing
    stopping = time.monotonic()
    run.process.send_signal(signal.SIGTERM)
    run.process.wait(timeout=30)
    stopped = time.monotonic() - stopping
    assert run.process.stderr is not None
    return Frozen(frozen, stopped, run.process.stderr.read(), list(run.monitor.arrivals))


# from the last frame sent to the frame handed to the loop: reading, decoding and the pose model
# (~25 ms a frame on a quiet machine; far more on a loaded one)
PIPELINE = 0.5


def assert_at_rest_through_the_freezes(run: Run, seen: Frozen) -> None:
    """Commands every tick through the freeze, the rest pose within the staleness bound plus the way
    to rest, said once a freeze; SIGTERM during the freeze still ends at rest, within the limits."""
    robot = load_robot("default")
    rest = tuple(robot.rest_pose.tolist())
    assert run.process.returncode == 128 + signal.SIGTERM, seen.stderr
    assert "Traceback" not in seen.stderr
    assert seen.stopped < 5.0  # the rest pose is already held: what is left is closing
    last = seen.arrivals[-1].command
    assert last.positions == rest and not any(last.velocities) and not any(last.accelerations)
    during = [a.at for a in seen.arrivals if seen.frozen <= a.at <= seen.frozen + 3.0]
    assert len(during) > 0.8 * 3.0 * 100 and max(np.diff(during)) < 0.1  # every tick, freeze or not
    watchdog = [e for e in read_event_log(run.log) if isinstance(e, WatchdogEvent)]
    assert [e.status for e in watchdog] == ["lost", "resumed", "lost"]
    assert all("no frame for 0.5 s" in e.message for e in watchdog if e.status == "lost")
    assert seen.stderr.count("watchdog lost") == 2 and seen.stderr.count("watchdog resumed") == 1
    at_rest_by = seen.frozen + PIPELINE + 0.5 + rest_seconds(watchdog[0]) + 0.02
    rested = [a.command for a in seen.arrivals if at_rest_by <= a.at <= seen.frozen + 3.0]
    assert rested and all(c.positions == rest for c in rested)
    for arrival in seen.arrivals:
        for spec, position in zip(robot.joints, arrival.command.positions, strict=True):
            assert spec.lower <= position <= spec.upper
    assert run.monitor.ratio(robot.joints) <= 1.1


@pytest.mark.parametrize("kind", ["pipe", "http"])
def test_a_frozen_video_feed_never_holds_the_loop_and_sigterm_still_ends_at_rest(
    tmp_path: Path, shared_data: Path, kind: str
) -> None:
    """A video pipe (a FIFO kept open) or a network stream (an HTTP response kept open) that freezes."""
    pytest.importorskip("mediapipe", reason="the camera extra (opencv, mediapipe) is not installed")
    if kind == "pipe" and not hasattr(os, "mkfifo"):
        pytest.skip("needs named pipes")
    encoder = Encoder(shared_data / "video" / "tfjs_pose_1.mp4")
    model = shared_data / "mediapipe" / "pose_landmarker_full.task"
    try:
        with (
            video_feed(kind, encoder, tmp_path) as source,
            running(tmp_path, 120.0, "--pose-model", str(model), source=source) as run,
        ):
            seen = freeze_twice_then_stop(run, encoder.freeze, encoder.flowing.set)
    finally:
        encoder.close()
    assert_at_rest_through_the_freezes(run, seen)
    assert "the capture is still blocked; left to the process's exit" in seen.stderr  # never joined


def test_a_ros2_topic_that_goes_silent_never_holds_the_loop(tmp_path: Path, shared_data: Path) -> None:
    pytest.importorskip("cyclonedds", reason="the ros2 extra (cyclonedds) is not installed")
    domain = 40 + os.getpid() % 90  # apart from other test runs on this machine
    topic = f"/zed_silent_{os.getpid()}/zed_node/body_trk/skeletons"
    env = environment(domain)
    with zed_publisher(domain, topic, shared_data, env) as publisher:

        def freeze() -> float:  # the wrapper stopped (SIGSTOP): its topic goes silent
            publisher.send_signal(signal.SIGSTOP)
            return time.monotonic()

        with running(tmp_path, 120.0, source=f"ros2:{topic}", env=env) as run:
            seen = freeze_twice_then_stop(run, freeze, lambda: publisher.send_signal(signal.SIGCONT))
        publisher.send_signal(signal.SIGCONT)
    assert_at_rest_through_the_freezes(run, seen)


@pytest.mark.parametrize("kind", ["pipe", "http"])
def test_a_video_feed_that_ends_brings_the_robot_to_rest_then_one_error(
    tmp_path: Path, shared_data: Path, kind: str
) -> None:
    """The encoder goes away (the pipe or the connection closes): for a live feed that is a failed
    source, not the end of a file: the robot goes to rest, then one line and exit status 1."""
    pytest.importorskip("mediapipe", reason="the camera extra (opencv, mediapipe) is not installed")
    if kind == "pipe" and not hasattr(os, "mkfifo"):
        pytest.skip("needs named pipes")
    robot = load_robot("default")
    encoder = Encoder(shared_data / "video" / "tfjs_pose_1.mp4")
    model = shared_data / "mediapipe" / "pose_landmarker_full.task"
    with (
        video_feed(kind, encoder, tmp_path) as source,
        running(tmp_path, 120.0, "--pose-model", str(model), source=source) as run,
    ):
        wait_for_motion(run.monitor)
        closing = time.monotonic()
        encoder.close()
        run.process.wait(timeout=30)
        ended = time.monotonic() - closing
        assert run.process.stderr is not None
        stderr = run.process.stderr.read()
        arrivals = list(run.monitor.arrivals)
    assert run.process.returncode == 1, stderr
    assert ended < 5.0
    errors = [line for line in stderr.splitlines() if line.startswith("error:")]
    assert errors == [f"error: pose source {source} failed: no more frames: the capture ended"]
    last = arrivals[-1].command
    assert last.positions == tuple(robot.rest_pose.tolist()) and not any(last.velocities)
    assert run.monitor.ratio(robot.joints) <= 1.1
