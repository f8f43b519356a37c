"""`ros2:TOPIC`: a stand-in ZED wrapper in another process reaches `masquerade observe` over loopback DDS."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

import pytest
from tests.conftest import REPO

from masquerade.io import InputError
from masquerade.perception.sources import open_source

PUBLISHER = Path(__file__).with_name("zed_publisher.py")
CLI = ["-c", "from masquerade.cli import main; main()"]


def environment(domain: int) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "CYCLONEDDS_URI"}  # the loopback-only default
    env["ROS_DOMAIN_ID"] = str(domain)
    env["PYTHONPATH"] = os.pathsep.join([str(REPO / "src"), str(REPO)])
    return env


@contextmanager
def zed_publisher(
    domain: int, topic: str, shared_data: Path, env: dict[str, str], prefix: Sequence[str] = ()
) -> Iterator[subprocess.Popen[str]]:
    """The stand-in ZED wrapper in its own process (run under `prefix`, e.g. `ip netns exec NS`), ready."""
    command = [*prefix, sys.executable, str(PUBLISHER), "--domain", str(domain), "--topic", topic]
    publisher = subprocess.Popen(
        [*command, "--shared-data", str(shared_data)], stdout=subprocess.PIPE, text=True, env=env
    )
    try:
        assert publisher.stdout is not None
        assert publisher.stdout.readline().strip() == "ready"
        yield publisher
    finally:
        publisher.kill()
        publisher.wait()


@pytest.mark.slow
def test_a_live_publisher_in_another_process_reaches_observe(shared_data: Path) -> None:
    domain = 130 + os.getpid() % 90  # apart from other test runs on this machine
    topic = f"/zed_test_{os.getpid()}/zed_node/body_trk/skeletons"
    env = environment(domain)
    with zed_publisher(domain, topic, shared_data, env):
        observe = subprocess.run(
            [sys.executable, *CLI, "observe", f"ros2:{topic}", "--seconds", "4", "--json"],
            capture_output=True,
            text=True,
            env=env,
            timeout=60,
        )
    assert observe.returncode == 0, observe.stderr
    lines = [json.loads(line) for line in observe.stdout.splitlines()]
    seen = [line for line in lines if line["people"]]
    assert len(seen) >= 20  # frames with the walker, out of at most 4 s × 30 Hz
    assert {p["id"] for line in seen for p in line["people"]} == {"7"}  # the OFF track is not a person
    assert all(p["observation"].count("=") == 5 for line in seen for p in line["people"])


@pytest.mark.parametrize("spec", ["ros2:zed/body", "ros2:/zed/9body", "ros2:/"])
def test_a_bad_topic_is_a_clear_error(spec: str) -> None:
    with pytest.raises(InputError, match="ros2 wants a ROS topic"):
        open_source(spec)


def test_a_bad_domain_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ROS_DOMAIN_ID", "300")
    with pytest.raises(InputError, match="ROS_DOMAIN_ID='300'"):
        open_source("ros2")


@pytest.mark.parametrize(
    ("spec", "library", "extra"), [("ros2", "cyclonedds", "ros2"), ("rosbag:{tmp}", "rosbags", "rosbag")]
)
def test_a_missing_library_names_the_extra(
    spec: str, library: str, extra: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    for module in [name for name in sys.modules if name == library or name.startswith(library + ".")]:
        monkeypatch.setitem(sys.modules, module, None)
    monkeypatch.setitem(sys.modules, library, None)
    with pytest.raises(InputError, match=rf"needs {library}: install masquerade\[{extra}\]"):
        open_source(spec.format(tmp=tmp_path))
