"""Two machines on one network: the other computer in a Linux network namespace joined by a veth pair.

With its loopback-only default, masquerade neither receives the stand-in ZED wrapper's skeletons
from the far side nor sends its joint trajectories there; once `CYCLONEDDS_URI` opens the
interface on both sides (`masquerade drivers ros2-config --interface ... --peer ...`, as
docs/ros2.md sets it up), both get through. Needs root and iproute2 (skipped without them).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from rosbags.rosbag2 import StoragePlugin
from tests.ros2.test_ros2_source import CLI, environment, zed_publisher
from tests.ros2.zed_data import walk_messages, write_bag

from masquerade.perception.skeleton import Frame
from masquerade.ros2.config import network_config

LISTENER = Path(__file__).parents[1] / "drivers" / "ros2_listener.py"
TAG = f"mq{os.getpid() % 100000}"
SUBNET = f"10.{200 + os.getpid() % 50}.{os.getpid() % 250}"
HOST, CAMERA = f"{SUBNET}.1", f"{SUBNET}.2"


def ip(*args: str) -> None:
    subprocess.run(["ip", *args], check=True, capture_output=True)


@pytest.fixture
def camera_namespace() -> Iterator[str]:
    """A namespace holding the camera computer's end of a veth pair; this side is `TAG`a."""
    if os.geteuid() != 0 or shutil.which("ip") is None:
        pytest.skip("needs root and iproute2 to make a second network namespace")
    try:
        ip("netns", "add", TAG)
    except subprocess.CalledProcessError as error:
        pytest.skip(f"cannot create a network namespace: {error.stderr.decode().strip()}")
    try:
        ip("link", "add", f"{TAG}a", "type", "veth", "peer", "name", f"{TAG}b")
        ip("link", "set", f"{TAG}b", "netns", TAG)
        ip("addr", "add", f"{HOST}/24", "dev", f"{TAG}a")
        ip("link", "set", f"{TAG}a", "up")
        ip("netns", "exec", TAG, "ip", "addr", "add", f"{CAMERA}/24", "dev", f"{TAG}b")
        ip("netns", "exec", TAG, "ip", "link", "set", f"{TAG}b", "up")
        ip("netns", "exec", TAG, "ip", "link", "set", "lo", "up")
        yield TAG
    finally:
        subprocess.run(["ip", "link", "del", f"{TAG}a"], capture_output=True)
        subprocess.run(["ip", "netns", "del", TAG], capture_output=True)


def walkers(env: dict[str, str], topic: str) -> set[str]:
    observe = subprocess.run(
        [sys.executable, *CLI, "observe", f"ros2:{topic}", "--seconds", "3", "--json"],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
    )
    assert observe.returncode == 0, observe.stderr
    return {p["id"] for line in observe.stdout.splitlines() for p in json.loads(line)["people"]}


@pytest.mark.slow
def test_the_default_stays_on_this_machine_and_an_opened_interface_reaches_the_camera(
    camera_namespace: str, shared_data: Path
) -> None:
    domain = 60 + os.getpid() % 60
    topic = "/zed/zed_node/body_trk/skeletons"
    camera_env = environment(domain) | {"CYCLONEDDS_URI": network_config(f"{TAG}b", [HOST])}
    with zed_publisher(domain, topic, shared_data, camera_env, ["ip", "netns", "exec", camera_namespace]):
        assert walkers(environment(domain), topic) == set()  # loopback only: the camera is not reached
        opened = environment(domain) | {"CYCLONEDDS_URI": network_config(f"{TAG}a", [CAMERA])}
        assert walkers(opened, topic) == {"7"}


@pytest.mark.slow
def test_the_drivers_commands_stay_on_this_machine_unless_the_interface_is_opened(
    camera_namespace: str, tmp_path: Path, zed_store: Any, walk_frames: tuple[Frame, ...]
) -> None:
    """The robot computer's controllers stand on the far side of the link this time."""
    bag = write_bag(tmp_path / "bag", zed_store, walk_messages(zed_store, walk_frames, 2), StoragePlugin.MCAP)
    domain = 120 + os.getpid() % 60
    far_env = environment(domain) | {"CYCLONEDDS_URI": network_config(f"{TAG}b", [HOST])}

    def trajectories_across(env: dict[str, str]) -> int:
        listener = subprocess.Popen(
            [
                "ip",
                "netns",
                "exec",
                camera_namespace,
                sys.executable,
                str(LISTENER),
                "--domain",
                str(domain),
                "--count",
                "1000000",
                "--timeout",
                "60",
            ],
            stdout=subprocess.PIPE,
            text=True,
            env=far_env,
        )
        try:
            assert listener.stdout is not None
            assert listener.stdout.readline().strip() == "ready"
            run = subprocess.run(
                [
                    sys.executable,
                    *CLI,
                    "run",
                    "-p",
                    "scrooge",
                    "--source",
                    f"rosbag:{bag}",
                    "--driver",
                    "ros2",
                    "--assume-rest",  # no robot here publishes joint_states
                    "--seconds",
                    "3",
                ],
                capture_output=True,
                text=True,
                env=env,
                timeout=120,
            )
            assert run.returncode == 0, run.stderr
        finally:
            listener.kill()
            out, _ = listener.communicate()
        return sum(json.loads(line)["topic"] == "joint_trajectory" for line in out.splitlines())

    assert trajectories_across(environment(domain)) == 0
    opened = environment(domain) | {"CYCLONEDDS_URI": network_config(f"{TAG}a", [CAMERA])}
    assert trajectories_across(opened) > 0
