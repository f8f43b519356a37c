"""Real processes, a real robot on the stream driver's far side measuring speeds on the wall clock.

A `masquerade run` subprocess drives a stream robot on 127.0.0.1; a `SpeedMonitor` client takes
every joint command with its arrival time. Frozen (SIGSTOP for 3 s, then SIGCONT) or stopped by
SIGTERM or SIGHUP, the robot never sees more than 1.1 × a joint's max velocity, and a stopped run
ends at the rest pose at zero velocity. A hostile recording replayed to a stream robot forwards
nothing outside this robot's limits. A page from another site cannot reach the live view.
"""

from __future__ import annotations

import contextlib
import json
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import msgspec
import pytest
import viser
import zstandard
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import ClientConnection, connect

from masquerade.actions.robot import load_robot
from masquerade.drivers.monitor import WINDOW, SpeedMonitor, window_speeds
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
def running(tmp_path: Path, seconds: float, *options: str) -> Iterator[Run]:
    """`masquerade run` on a scripted greeting, driving a stream robot that a monitor listens to."""
    log = tmp_path / "events.jsonl"
    arguments = ["--persona", "minion", "--source", "sim:greeting", "--driver", "stream:ws://127.0.0.1:0"]
    process = subprocess.Popen(
        [*CLI, "run", *arguments, "--seconds", str(seconds), "--log", str(log), *options],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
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
