"""Opening drivers by spec: every backend behind the one protocol, clear messages for bad specs."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from masquerade.actions.commands import JointCommand, JointSpec
from masquerade.drivers import DRIVERS, RobotDriver, open_driver
from masquerade.drivers.sim import SimDriver
from masquerade.io import InputError


@pytest.mark.parametrize(
    "spec", ["sim", "record:{tmp}/r.jsonl", "stream:ws://127.0.0.1:0", "ros2:/lab/robot"]
)
def test_every_spec_opens_a_robot_driver(spec: str, joints: tuple[JointSpec, ...], tmp_path: Path) -> None:
    with open_driver(spec.format(tmp=tmp_path), joints, assume_rest=True) as driver:
        assert isinstance(driver, RobotDriver)
        assert driver.state().positions == (0.0, 0.0, 0.0)
    with pytest.raises(RuntimeError, match="closed"):
        driver.send(JointCommand(1.0, ("head_pan",), (0.0,), (), ()))
    assert set(DRIVERS) == {"sim", "record", "stream", "ros2"}


def test_the_sim_starts_at_rest_inside_the_limits() -> None:
    sim = SimDriver(
        [JointSpec("elbow", 0.2, 2.0, 1.0, 1.0, 1.0), JointSpec("wrist", -2.0, -0.1, 1.0, 1.0, 1.0)]
    )
    assert sim.state().positions == (0.2, -0.1)
    assert sim.state().face is None


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("teleport", "unknown driver 'teleport'"),
        ("sim:fast", "sim takes no argument"),
        ("record", "record needs a file"),
        ("record:{tmp}/a_file/below.jsonl", "cannot write"),
    ],
)
def test_bad_specs_are_clear_errors(
    spec: str, message: str, joints: tuple[JointSpec, ...], tmp_path: Path
) -> None:
    (tmp_path / "a_file").write_text("", encoding="utf-8")
    with pytest.raises(InputError, match=message):
        open_driver(spec.format(tmp=tmp_path), joints)


@pytest.mark.parametrize(
    ("spec", "library", "modules"),
    [
        ("ros2", "cyclonedds", ["masquerade.drivers.ros2", "masquerade.ros2.dds", "masquerade.ros2.msgs"]),
        ("stream", "websockets", ["masquerade.drivers.stream"]),
    ],
)
def test_a_missing_extra_says_what_to_install(
    spec: str,
    library: str,
    modules: list[str],
    joints: tuple[JointSpec, ...],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    for module in modules:
        monkeypatch.delitem(sys.modules, module, raising=False)
    for module in [name for name in sys.modules if name == library or name.startswith(library + ".")]:
        monkeypatch.setitem(sys.modules, module, None)
    monkeypatch.setitem(sys.modules, library, None)
    with pytest.raises(InputError, match=rf"needs {library}: install masquerade\[{spec}\]"):
        open_driver(spec, joints)


def test_invalid_joint_specs_are_an_input_error() -> None:
    with pytest.raises(InputError, match="driver sim: joint j"):
        open_driver("sim", [JointSpec("j", 1.0, 0.0, 1.0, 1.0, 1.0)])
