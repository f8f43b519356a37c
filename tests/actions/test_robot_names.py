"""`--robot NAME`: the project's robots and example-robot-data's, configured by init-robot into the
user cache on first use, again when the URDF or masquerade's version changes."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from masquerade.actions import robot_names
from masquerade.actions.robot import load_robot, robot_config_path
from masquerade.actions.robot_config import RobotConfig
from masquerade.actions.robot_names import EXAMPLE_ROBOT_DATA, NamedRobot, example_robots_folder, named_robots
from masquerade.io import InputError, load_model

from .conftest import run_cli

# the robots the issue names; each is one description folder of example-robot-data
EXAMPLE_NAMES = ("tiago", "talos", "icub", "g1", "romeo")


@pytest.fixture(autouse=True)
def cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A user cache of the test's own (platformdirs follows XDG_CACHE_HOME)."""
    folder = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(folder))
    return folder


@pytest.fixture
def examples() -> Path:
    folder = example_robots_folder()
    if folder is None:
        pytest.skip(f"{EXAMPLE_ROBOT_DATA} is not installed (a test dependency)")
    return folder


def test_the_names_are_found_from_the_package_files(examples: Path) -> None:
    robots = named_robots()
    assert robots["default"].origin == "masquerade"
    for name in EXAMPLE_NAMES:
        robot = robots[name]
        assert robot.origin == EXAMPLE_ROBOT_DATA and robot.path.suffix == ".urdf"
        assert robot.path.is_relative_to(examples) and robot.path.is_file()
        assert not robot.configured
    # a folder of several URDFs gives the one named after the robot, or the chosen one
    assert robots["tiago"].path.name == "tiago.urdf" and robots["talos"].path.name == "talos_full_v2.urdf"


def test_a_name_is_what_init_robot_writes_for_its_urdf(examples: Path, tmp_path: Path, cache: Path) -> None:
    tiago = named_robots()["tiago"]
    written = tmp_path / "tiago.yaml"
    assert run_cli(["actions", "init-robot", str(tiago.path), "-o", str(written)]) == 0
    robot = load_robot("tiago")
    assert robot.config_path.is_relative_to(cache)
    assert robot.config == load_model(RobotConfig, written)
    assert robot.urdf_path == tiago.path and robot.prepared.approximated_links == ()  # meshes resolve
    assert named_robots()["tiago"].configured


def test_the_cached_config_is_reused_and_made_again_when_the_urdf_or_version_changes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    urdf = tmp_path / "mine.urdf"
    shutil.copy(robot_config_path("default").parent / "default.urdf", urdf)
    robot = NamedRobot("mine", EXAMPLE_ROBOT_DATA, urdf)
    first = robot.config_path()
    first.write_text(first.read_text() + "# seen\n")  # reused as it is, not written again
    assert robot.config_path() == first and first.read_text().endswith("# seen\n")
    urdf.write_text(urdf.read_text() + "<!-- edited -->\n")
    second = robot.config_path()
    assert second != first and second.is_file() and not first.exists()
    monkeypatch.setattr(robot_names, "__version__", "99.0")
    third = robot.config_path()
    assert third not in (first, second) and not second.exists()
    assert load_model(RobotConfig, third).urdf == str(urdf.resolve())
    # the same URDF installed elsewhere (a new virtual environment, the old one removed): the config
    # naming the old place is not taken for it
    moved = tmp_path / "elsewhere" / "mine.urdf"
    moved.parent.mkdir()
    shutil.move(urdf, moved)
    fourth = NamedRobot("mine", EXAMPLE_ROBOT_DATA, moved).config_path()
    assert fourth != third and load_model(RobotConfig, fourth).urdf == str(moved.resolve())


def test_a_joint_named_like_a_link_configures(tmp_path: Path) -> None:
    """NAO names its ankle joints like their links: pinocchio's frame lookup refused the name."""
    urdf = tmp_path / "same.urdf"
    default = (robot_config_path("default").parent / "default.urdf").read_text()
    urdf.write_text(default.replace('joint name="head_tilt"', 'joint name="head"'))
    config = NamedRobot("same", EXAMPLE_ROBOT_DATA, urdf).config_path()
    assert "head" in load_model(RobotConfig, config).joints


def test_a_urdf_init_robot_refuses_is_one_line(tmp_path: Path) -> None:
    urdf = tmp_path / "armless.urdf"
    urdf.write_text('<robot name="armless"><link name="base"/></robot>')
    with pytest.raises(InputError, match=r"armless\.urdf: no arms found"):
        NamedRobot("armless", EXAMPLE_ROBOT_DATA, urdf).config_path()


def test_an_unknown_name_is_one_line_naming_the_choices(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(["actions", "robot", "--robot", "no_such_robot"]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "unknown robot 'no_such_robot'" in err
    assert all(name in err for name in named_robots())


def test_without_the_robot_packages_only_the_own_robots_resolve(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(robot_names, "example_robots_folder", lambda: None)
    monkeypatch.setattr(robot_names, "qibullet_robots_folder", lambda: None)
    assert list(named_robots()) == ["default"]
    with pytest.raises(InputError, match=f"install {EXAMPLE_ROBOT_DATA}"):
        robot_config_path("tiago")


def test_the_listing_shows_what_resolves_and_what_is_configured(
    examples: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    capsys.readouterr()
    assert run_cli(["actions", "robots", "--json"]) == 0
    before = {row["name"]: row for row in json.loads(capsys.readouterr().out)}
    assert set(EXAMPLE_NAMES) | {"default"} <= set(before)
    assert before["default"]["configured"] and not before["icub"]["configured"]
    load_robot("icub")
    assert run_cli(["actions", "robots", "--json"]) == 0
    after = {row["name"]: row for row in json.loads(capsys.readouterr().out)}
    assert after["icub"]["configured"] and Path(after["icub"]["config"]).is_file()


@pytest.mark.slow
def test_the_commands_take_a_name(examples: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    capsys.readouterr()
    assert run_cli(["actions", "robot", "--robot", "g1", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert {"head", "hands", "joints"} <= summary.keys() and summary["urdf"] == str(named_robots()["g1"].path)
    out = tmp_path / "bow.csv"
    args = ["actions", "export", "standstill", "small_bow", "--robot", "tiago", "-o", str(out)]
    assert run_cli(args) == 0
    assert out.read_text().splitlines()[0].split(",")[1:] == list(load_robot("tiago").joint_names)
    assert run_cli(["simulate", "--persona", "minion", "--scenario", "greeting", "--robot", "tiago"]) == 0


def test_the_listing_loads_each_robot_on_request(
    examples: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    found = robot_names._example_robots()
    chosen = [r for r in found if r.name in ("tiago", "a1")]  # a robot with arms and a head, a quadruped
    monkeypatch.setattr(robot_names, "_example_robots", lambda: chosen)
    capsys.readouterr()
    assert run_cli(["actions", "robots", "--load", "--json"]) == 0
    loads = {row["name"]: row["loads"] for row in json.loads(capsys.readouterr().out)}
    assert loads["default"] == loads["tiago"] == "yes" and "no arms found" in loads["a1"]
