"""NAO and Pepper, the robots the issue names, from the URDFs qibullet ships (Apache-2.0; their
meshes are under SoftBank's EULA and not installed): `init-robot` alone configures them with
approximated shapes, and the library passes the same checks as the example-robot-data robots."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.gesture_ik import GestureSolver
from masquerade.actions.gestures import Hand, hand_target, measure_body
from masquerade.actions.library import ActionLibrary, load_library
from masquerade.actions.robot import load_robot
from masquerade.actions.robot_names import QIBULLET, named_robots, qibullet_robots_folder
from masquerade.actions.transitions import Playing, RoutePlanner, Stretch, route_collisions
from masquerade.actions.urdf import origin_pose

from .conftest import run_cli
from .test_any_robot import unread, variant_problems

pytestmark = pytest.mark.slow


def qibullet_urdf(name: str, folder: Path) -> Path:
    """A copy of qibullet's URDF away from its package, so that its meshes resolve nowhere even where
    the EULA'd meshes were installed: the shapes are always approximated."""
    found = qibullet_robots_folder()
    if found is None:
        pytest.skip("qibullet is not installed (a test dependency)")
    urdf = folder / f"{name}.urdf"
    urdf.write_text((found / f"{name}.urdf").read_text())
    return urdf


@pytest.fixture(scope="module")
def configs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("softbank")
    found = {}
    for name in ("nao", "pepper"):
        config = folder / f"{name}.yaml"
        assert run_cli(["actions", "init-robot", str(qibullet_urdf(name, folder)), "-o", str(config)]) == 0
        found[name] = config
    return found


_libraries: dict[str, ActionLibrary] = {}


def library(configs: dict[str, Path], name: str) -> ActionLibrary:
    if name not in _libraries:
        _libraries[name] = load_library(configs[name])
    return _libraries[name]


def test_nao_turns_its_head_and_pepper_its_base(configs: dict[str, Path]) -> None:
    """NAO's fixed joints carry an axis of zeros: they are no frozen wheels, and NAO, with no waist
    yaw, faces people with its head. Pepper rolls on three continuous wheels."""
    nao, pepper = load_robot(configs["nao"]), load_robot(configs["pepper"])
    assert (nao.heading_by, nao.heading_joint) == ("head", "HeadYaw")
    assert (pepper.heading_by, pepper.heading_joint) == ("base", "base_yaw")


@pytest.mark.parametrize("name", ["nao", "pepper"])
def test_the_rest_pose_hangs_the_arms(configs: dict[str, Path], name: str) -> None:
    """NAO's zero pose points the arms straight ahead; a rest whose hanging pose touched the body
    used to keep it."""
    robot = load_robot(configs[name])
    body = measure_body(robot)
    for side, link in robot.hands.items():
        below = (
            body.shoulders[side][2] - (robot.link_positions(robot.rest_pose[None], link)[0] @ body.front)[2]
        )
        assert below > 0.4 * body.arm_length, side


@pytest.mark.parametrize("name", ["nao", "pepper"])
def test_thirteen_motions_in_seven_variants_within_limits_and_collision_free(
    configs: dict[str, Path], name: str
) -> None:
    """NAO names a joint and a link alike (its ankles): pinocchio's model reduction refused it."""
    lib = library(configs, name)
    assert len(lib.clips) == 13 and len(lib.variants) == 91
    assert variant_problems(lib) == []


def test_pepper_reads_every_motion(configs: dict[str, Path]) -> None:
    """With the elbow's two joints at one place, the approximated upper arm and forearm touched as
    soon as the elbow bent, and the torso's one cylinder ran into the left shoulder. Its torso reaches
    0.46 arm lengths ahead of its shoulders: folded at a person's depth, its forearms were in it, and
    swung straight across from beside its hips, its hands ran into its legs."""
    lib = library(configs, "pepper")
    assert unread(lib) == []


def test_a_way_found_clear_is_clear_on_the_samples_the_check_takes(configs: dict[str, Path]) -> None:
    """Out of Pepper's folded arms, some ways leave from a later keyframe of the fold: the onward
    way had been checked on its own samples, and whole, sampled at other instants, its fingers
    grazed its legs (actions check counted 14 such ways as collisions)."""
    lib = library(configs, "pepper")
    planner = RoutePlanner(lib.robot)
    stretched = 0
    for index in range(len(lib.yaw_offsets)):
        clip = lib.clip("cross_arms", index)
        for second in range(int(clip.duration) + 1):
            for target in lib.motion_names:
                if target == "cross_arms":
                    continue
                route = planner.plan(
                    clip.state(float(second)), lib.clip(target, index).state(0.0), (Playing(clip), second)
                )
                stretched += isinstance(route.legs[0], Stretch)
                if route.touching is None:
                    assert route_collisions(lib.robot, route) == [], (second, target, index)
    assert stretched > 0  # the case is there


@pytest.mark.parametrize("name", ["nao", "pepper"])
def test_a_way_left_half_way_is_not_refused_for_what_plays_anyway(
    configs: dict[str, Path], name: str
) -> None:
    """A motion chosen while the arms are still on their way to another: a way from there that plays
    the way under way on is checked from where it leaves it, as that part plays whether the new way
    is taken or not. Sampled from the new way's start, at other instants than the way under way was,
    it came nearer NAO's and Pepper's bodies than the margin (their arms move at up to 7.5 rad/s),
    and `actions check` found 28 and 21 motions refused so."""
    lib = library(configs, name)
    robot, names = lib.robot, lib.motion_names
    planner = RoutePlanner(robot)
    grazed_in_what_plays = 0
    for source in names:
        clip = lib.clip(source, 0)
        for second in range(int(clip.duration) + 1):
            for target in names:
                if target == source:
                    continue
                goal = lib.clip(target, 0)
                way = planner.plan(clip.state(float(second)), goal.state(0.0), (Playing(clip), second))
                if way.touching is not None or way.duration == 0.0:
                    continue
                after, at = names[(names.index(target) + 1) % len(names)], way.duration / 2
                onward = planner.plan(way.state(at), lib.clip(after, 0).state(0.0), (Playing(goal, way), at))
                stretch = onward.legs[0]
                if onward.touching is None and isinstance(stretch, Stretch):
                    assert route_collisions(robot, onward) == []
                    samples = np.arange(1.0, stretch.duration * 10) / 10  # at the check's 10 Hz
                    grazed_in_what_plays += any(robot.collisions(onward.state(t)[0]) for t in samples)
    assert grazed_in_what_plays > 0  # taken now; refused before


def test_nao_folds_its_thick_arms_apart(configs: dict[str, Path]) -> None:
    """NAO's hands are a fifth of its arm length thick: crossed at a person's spacing, its forearms
    touched, and a crossed hand only came forward to clear; crossed hands now part in height. Its
    elbow folds 88.5° at most (its hand comes no nearer its shoulder than 0.6 arm lengths), and its
    hands brought before its face touch each other and the head: the motions to the face and the
    beckoning curl do not all read yet, and only those may not."""
    lib = library(configs, "nao")
    missed = set(unread(lib))
    assert "cross_arms" not in missed and missed <= {"cry", "hide_away", "teasing", "attract_closer"}


def test_approximated_shapes_follow_the_body(configs: dict[str, Path]) -> None:
    """A link between two joints at one place has no shape, nor has one of a placeholder's mass; a
    torso has the box of its inertia, which holds its centre of mass and leaves the joints of the arms
    and the head outside."""
    robot = load_robot(configs["nao"])
    root = ET.fromstring(robot.prepared.text)
    links = {link.get("name"): link for link in root.findall("link")}
    assert links["LElbow"].find("collision") is None and links["LShoulder"].find("collision") is None
    # a finger of 2 mg is a placeholder: it had been a 4 cm box (longer than the finger) by the face
    assert links["LFinger13_link"].find("collision") is None
    assert links["l_wrist"].find("collision/geometry/box") is not None  # the hand's box covers them
    torso = links["torso"].find("collision")
    assert torso is not None and torso.find("geometry/box") is not None
    size = np.array([float(v) for v in torso.find("geometry/box").get("size").split()])  # type: ignore[union-attr]
    pose = origin_pose(torso)

    def inside(element: ET.Element) -> bool:
        point = np.linalg.solve(pose, origin_pose(element)[:, 3])[:3]
        return bool((np.abs(point) <= size / 2).all())

    assert inside(links["torso"].find("inertial"))  # type: ignore[arg-type]
    arms_and_head = [j for j in root.findall("joint") if j.find("parent").get("link") == "torso"]  # type: ignore[union-attr]
    assert [j.get("name") for j in arms_and_head if j.get("type") == "revolute" and inside(j)] == []


def test_a_hand_sent_out_of_reach_settles_as_near_as_the_arm_allows(configs: dict[str, Path]) -> None:
    """NAO's folded arm cannot reach the face target of cry; undamped Gauss-Newton steps swung its
    shoulders from limit to limit and stopped with the hands at chest height, a whole arm length from
    the face. Damped, they settle by the face, within half an arm length of the target."""
    robot = load_robot(configs["nao"])
    solver = GestureSolver(robot)
    body = measure_body(robot)
    face = Hand(0.35, 0.35, -0.2, "head")
    q = solver.full(solver.solve_pose({"main": face, "other": face}, solver.rest_q))
    for side, link in robot.hands.items():
        reached = robot.link_positions(q[None], link)[0]
        target = hand_target(body, side, face)
        assert np.linalg.norm(reached - target) < 0.5 * body.arm_length, side
        assert np.linalg.norm(reached @ body.front - body.head) < 0.6 * body.arm_length, side


def test_nao_and_pepper_go_by_name(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """`--robot nao` configures qibullet's URDF on first use; Romeo stays example-robot-data's, which
    has its meshes."""
    qibullet_urdf("nao", tmp_path)  # skips without qibullet
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    robots = named_robots()
    assert (robots["nao"].origin, robots["pepper"].origin) == (QIBULLET, QIBULLET)
    assert robots["romeo"].origin != QIBULLET
    assert load_robot(robots["nao"].config_path()).heading_by == "head"
