from __future__ import annotations

import json
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from masquerade.actions.robot import RobotModel, load_robot
from masquerade.actions.urdf import prepared_urdf
from masquerade.io import InputError

from .conftest import DATA, run_cli


def test_default_robot_has_waist_head_and_two_arms(robot: RobotModel) -> None:
    assert (robot.heading_by, robot.heading_joint) == ("waist", "waist_yaw")
    assert {"waist_pitch", "head_pan", "head_tilt"} <= set(robot.joint_names)
    for side in ("left", "right"):
        assert {
            f"{side}_shoulder_pitch",
            f"{side}_shoulder_roll",
            f"{side}_shoulder_yaw",
            f"{side}_elbow",
        } <= set(robot.joint_names)
    for joint in robot.joints:
        assert joint.lower < joint.upper
        assert joint.max_velocity > 0 and joint.max_acceleration > 0 and joint.max_jerk > 0
    assert np.all((robot.rest_pose >= robot.lower) & (robot.rest_pose <= robot.upper))
    assert robot.urdf_path.name == "default.urdf" and robot.urdf_path.is_file()


def test_forward_kinematics_follows_rep103(robot: RobotModel) -> None:
    rest = robot.rest_pose
    head = robot.link_pose(rest, robot.head)[:3, 3]
    screen = robot.link_pose(rest, robot.face_screen)[:3, 3]
    left, right = (robot.link_pose(rest, robot.hands[s])[:3, 3] for s in ("left", "right"))
    assert screen[0] > head[0]  # the face looks forward (+x)
    assert left[1] > 0 > right[1]  # left is +y
    assert head[2] > left[2] and head[2] > right[2]  # z is up
    raised = rest.copy()
    raised[robot.joint_names.index("right_shoulder_pitch")] = np.pi / 2
    hand = robot.link_pose(raised, "right_hand")[:3, 3]
    assert hand[0] > right[0] + 0.3  # shoulder pitch + raises the arm forward


def test_collision_geometry_finds_an_arm_in_the_body(robot: RobotModel) -> None:
    assert robot.collisions(robot.rest_pose) == []
    inside = robot.rest_pose.copy()
    for joint, value in (("left_shoulder_yaw", -1.5), ("left_elbow", 2.4), ("left_shoulder_roll", -0.1)):
        inside[robot.joint_names.index(joint)] = value
    touching = {frozenset(pair[:2]) for pair in robot.collisions(inside)}
    assert frozenset(("torso", "left_forearm")) in touching


def test_a_second_robot_loads_the_same_way(pointer: RobotModel) -> None:
    assert pointer.joint_names == ("turn", "nod", "arm_lift", "arm_bend")
    assert pointer.heading_joint == "turn"
    assert pointer.joints[3].max_velocity == 1.5  # the config overrides the URDF's 2.0
    assert pointer.rest_pose[3] == pytest.approx(0.2)
    assert pointer.link_pose(pointer.rest_pose, "tip")[2, 3] < 1.25


def test_bad_config_names_file_and_field(tmp_path: Path) -> None:
    text = (DATA / "pointer.yaml").read_text().replace("joint: turn", "joint: spin")
    (tmp_path / "pointer.urdf").write_text((DATA / "pointer.urdf").read_text())
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(InputError, match=r"bad.yaml: heading.joint: 'spin'"):
        load_robot(bad)
    bad.write_text(text.replace("joint: spin", "joint: turn").replace("  nod: {", "  nodd: {"))
    with pytest.raises(InputError, match="nodd not actuated joints of the URDF"):
        load_robot(bad)
    with pytest.raises(InputError, match="unknown robot"):
        load_robot("no_such_robot")
    bad.write_text(text.replace("joint: spin", "joint: nod"))  # it would nod at each person
    with pytest.raises(
        InputError, match=r"bad.yaml: heading.joint: 'nod' turns about .*, not about the vertical"
    ):
        load_robot(bad)
    # a pair naming no link would leave the pair meant checked; a camera at nan puts every person there
    bad.write_text(f"{(DATA / 'pointer.yaml').read_text()}allowed_collisions: [[face, tpi]]\n")
    with pytest.raises(InputError, match=r"bad.yaml: allowed_collisions\[0\]: 'tpi' is not a link"):
        load_robot(bad)
    bad.write_text(f"{(DATA / 'pointer.yaml').read_text()}camera: {{position: [.nan, 0, 1.2]}}\n")
    with pytest.raises(InputError, match=r"bad.yaml: camera.position.0: Input should be a finite number"):
        load_robot(bad)
    bad.write_text(
        text.replace("joint: spin", "joint: turn").replace("hands: {right: tip}", "hands: {right: face}")
    )
    with pytest.raises(InputError, match=r"bad.yaml: hands: .*each arm ends in a hand of its own"):
        load_robot(bad)  # the head, pulled by IK to where a hand goes
    bad.write_text(f"{(DATA / 'pointer.yaml').read_text()}package_dirs: [not_here]\n")  # meshes left unfound
    with pytest.raises(InputError, match=r"bad.yaml: package_dirs\[0\]: no such folder .*not_here"):
        load_robot(bad)


def test_a_vector_that_is_not_three_numbers_is_named_with_its_joint(
    robot: RobotModel, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """ARMAR-6's URDF writes `rpy="1.5707963, 1.3089969 1.5707963"`, which urdfdom refuses too: the
    message names the joint and the value, whether init-robot or the library reads it."""
    text = robot.urdf_path.read_text()
    mounted = '<origin xyz="0 0.21 0.4" rpy="0 0 0"/>'
    assert text.count(mounted) == 1
    urdf = tmp_path / "comma.urdf"
    urdf.write_text(text.replace(mounted, '<origin xyz="0 0.21 0.4" rpy="0, 0 0"/>'))
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "comma.yaml")]) == 1
    message = 'joint "left_shoulder_pitch", <origin rpy>: "0, 0 0" is not three numbers separated by spaces'
    assert message in capsys.readouterr().err
    assert not (tmp_path / "comma.yaml").exists()
    config = tmp_path / "robot.yaml"
    config.write_text(robot.config_path.read_text().replace("urdf: default.urdf", f"urdf: {urdf}"))
    with pytest.raises(InputError, match=re.escape(message)):
        load_robot(config)


@pytest.mark.parametrize("macro", ["property", "substitution"])
def test_a_xacro_file_is_refused_with_how_to_expand_it(
    robot: RobotModel, tmp_path: Path, capsys: pytest.CaptureFixture[str], macro: str
) -> None:
    """urdfdom reads a xacro file's includes and macros as missing links; what to do is expand it."""
    text = robot.urdf_path.read_text()
    mounted = '<origin xyz="0 0.21 0.4" rpy="0 0 0"/>'
    assert text.count(mounted) == 1 and text.count('<robot name="masquerade_default">') == 1
    text = text.replace('<robot name="masquerade_default">', XACRO_ROBOT)
    if macro == "property":
        text = text.replace(mounted, f'<xacro:property name="mount" value="0.21"/>{mounted}')
    else:
        text = text.replace(mounted, '<origin xyz="0 ${mount} 0.4" rpy="0 0 0"/>')
    urdf = tmp_path / "robot.urdf.xacro"
    urdf.write_text(text)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "robot.yaml")]) == 1
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "robot.urdf.xacro: not a valid URDF: a xacro file, not yet" in error[0]
    assert "expanded" in error[0] and "xacro FILE" in error[0] and not (tmp_path / "robot.yaml").exists()
    config = tmp_path / "config.yaml"
    config.write_text(robot.config_path.read_text().replace("urdf: default.urdf", f"urdf: {urdf}"))
    with pytest.raises(InputError, match="a xacro file, not yet expanded"):
        load_robot(config)


XACRO_ROBOT = '<robot name="masquerade_default" xmlns:xacro="http://www.ros.org/wiki/xacro">'


@pytest.mark.parametrize(
    ("broken", "reason"),
    [
        (('velocity="1.2"', ""), "joint [waist_yaw]: limit has no velocity"),
        (('<child link="head"/>', '<child link="hed"/>'), "child link [hed] of joint [head_tilt] not found"),
    ],
)
def test_a_urdf_urdfdom_refuses_gets_its_reason_in_one_line(
    robot: RobotModel, tmp_path: Path, capfd: pytest.CaptureFixture[str], broken: tuple[str, str], reason: str
) -> None:
    """urdfdom (under pinocchio) prints why it refuses a file on the process's stderr, and pinocchio
    raises only "does not contain a valid URDF model": the one line says urdfdom's reason."""
    text = robot.urdf_path.read_text()
    assert broken[0] in text
    urdf = tmp_path / "broken.urdf"
    urdf.write_text(text.replace(*broken, 1))
    capfd.readouterr()
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "broken.yaml")]) == 1
    error = capfd.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "broken.urdf: not a valid URDF" in error[0] and reason in error[0]
    assert not (tmp_path / "broken.yaml").exists()


GARBAGE_MESH = b"solid broken\n\x00\xff not a mesh"


@pytest.mark.parametrize(
    ("broken", "reason"),
    [
        (
            (
                "</robot>",
                '<joint name="brace" type="fixed"><parent link="head"/><child link="torso"/></joint></robot>',
            ),
            'link "torso" is the child of two joints, "waist_pitch" and "brace"',
        ),
        (
            (
                '<parent link="waist_link"/>\n    <child link="torso"/>',
                '<parent link="head"/>\n    <child link="torso"/>',
            ),
            'joint "head_pan" closes a loop through link "torso"',
        ),
        (
            ('<box size="0.2 0.3 0.42"/>', '<box size="nan 0.3 0.42"/>'),
            'link "torso", <box size>: "nan 0.3 0.42" is no size',
        ),
        (
            ('<cylinder radius="0.12" length="0.8"/>', '<cylinder radius="-0.12" length="0.8"/>'),
            'link "base_link", <cylinder radius>: "-0.12" is no size',
        ),
        (
            ('<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>'),
            'joint "waist_yaw", <axis xyz>: "0 0 0" has no direction',
        ),
        (
            (
                '<geometry><box size="0.2 0.3 0.42"/></geometry>\n    </collision>',
                '<geometry><mesh filename="torso.stl"/></geometry>\n    </collision>',
            ),
            "a collision mesh does not load: Could not load resource",
        ),
    ],
)
def test_a_urdf_no_robot_could_be_is_refused_in_one_line(
    robot: RobotModel,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    broken: tuple[str, str],
    reason: str,
) -> None:
    """What urdfdom takes but no robot can be: pinocchio crashed the process (a segmentation fault) on
    a link with two parents and never returned from a loop of links; a size of nan or below zero and
    a moving joint's axis of zeros made shapes and poses that are no geometry (turned 0.5 rad about
    the zero axis, the links below were scaled by cos 0.5, not turned); a mesh that does not load
    ended in a traceback."""
    text = robot.urdf_path.read_text()
    assert broken[0] in text
    urdf = tmp_path / "knot.urdf"
    urdf.write_text(text.replace(*broken, 1))
    (tmp_path / "torso.stl").write_bytes(GARBAGE_MESH)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "knot.yaml")]) == 1
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "knot.urdf: " in error[0] and reason in error[0]
    assert not (tmp_path / "knot.yaml").exists()
    config = tmp_path / "robot.yaml"
    config.write_text(robot.config_path.read_text().replace("urdf: default.urdf", f"urdf: {urdf}"))
    with pytest.raises(InputError, match=re.escape(reason)):
        loaded = load_robot(config)
        loaded.collisions(loaded.rest_pose)


def test_an_unnamed_material_is_named_so_urdfdom_parses_its_visual_quietly(
    robot: RobotModel, tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    """Unitree's H1-2 writes `<material><color .../></material>`: urdfdom refuses such a visual,
    printing four lines on stderr for each; named, nothing is printed."""
    text = robot.urdf_path.read_text()
    named = '<material name="grey"/>'
    assert text.count(named) > 3
    urdf = tmp_path / "unnamed.urdf"
    urdf.write_text(text.replace(named, '<material><color rgba="0.6 0.6 0.65 1"/></material>'))
    capfd.readouterr()
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "unnamed.yaml")]) == 0
    unnamed = load_robot(tmp_path / "unnamed.yaml")
    assert unnamed.collisions(unnamed.rest_pose) == []  # the model is built (urdfdom parses it here)
    assert "Error" not in capfd.readouterr().err


def test_arms_hanging_lowest_are_arms_when_named_so(robot: RobotModel, tmp_path: Path) -> None:
    """An upper body on a stand (NEXTAGE Open: LARM_JOINT0 to 5, no hand link) hangs its arms below
    everything else at the zero pose, where a quadruped has its feet: arms by their names."""
    text = robot.urdf_path.read_text()
    wrist = '<origin xyz="0 0 -0.24" rpy="0 0 0"/>'
    assert text.count(wrist) == 2 and text.count('_hand"') == 4
    text = text.replace(wrist, '<origin xyz="0 0 -1.2" rpy="0 0 0"/>').replace('_hand"', '_tip"')
    urdf = tmp_path / "stand.urdf"
    urdf.write_text(text)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "stand.yaml")]) == 0
    assert sorted(load_robot(tmp_path / "stand.yaml").config.hands) == ["left", "right"]


def test_a_capsule_is_checked_as_its_cylinder_and_two_spheres(
    robot: RobotModel, tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    """RB-Y1's collision shapes are `<capsule>`s, which urdfdom refuses ("Unknown tag: capsule")."""
    text = robot.urdf_path.read_text()
    arm = '<cylinder radius="0.035" length="0.22"/>'
    assert text.count(arm) == 4  # both upper arms, drawn and checked
    urdf = tmp_path / "capsule.urdf"
    urdf.write_text(text.replace(arm, '<capsule radius="0.035" length="0.15"/>'))
    capfd.readouterr()
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "capsule.yaml")]) == 0
    capsule = load_robot(tmp_path / "capsule.yaml")
    assert capsule.collisions(capsule.rest_pose) == []
    assert "Error" not in capfd.readouterr().err and "capsule" not in capsule.prepared.text
    root = ET.fromstring(capsule.prepared.text)
    upper_arm = next(link for link in root.iter("link") if link.get("name") == "left_upper_arm")
    shapes = [(c.find("geometry")[0].tag, c.find("origin").get("xyz")) for c in upper_arm.iter("collision")]  # type: ignore[index, union-attr]
    assert shapes == [("cylinder", "0 0 -0.14"), ("sphere", "0 0 -0.215"), ("sphere", "0 0 -0.065")]


def test_a_urdf_with_no_collision_shapes_is_checked_by_its_visual_ones(
    robot: RobotModel, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """LuxAI's QTrobot URDF draws its links and gives them no collision shape: every pose would pass.
    The default robot draws what it checks (but for its shoulder balls, left out here), so with its
    collision shapes taken out it touches in the same random poses as before."""
    ball = r'<visual>\s*<origin xyz="0 0 0" rpy="0 0 0"/>\s*<geometry><sphere radius="0.045"/></geometry>'
    text, balls = re.subn(ball + r".*?</visual>", "", robot.urdf_path.read_text(), flags=re.DOTALL)
    assert balls == 2
    (tmp_path / "checked.urdf").write_text(text)
    (tmp_path / "drawn.urdf").write_text(re.sub(r"<collision>.*?</collision>", "", text, flags=re.DOTALL))
    for name in ("checked", "drawn"):
        urdf, config = str(tmp_path / f"{name}.urdf"), str(tmp_path / f"{name}.yaml")
        assert run_cli(["actions", "init-robot", urdf, "-o", config]) == 0
    assert "the URDF has no collision shapes: its visual shapes are checked" in capsys.readouterr().out
    checked = load_robot(tmp_path / "checked.yaml")
    with pytest.warns(UserWarning, match="no link has a collision shape"):
        drawn = load_robot(tmp_path / "drawn.yaml")
    rng = np.random.default_rng(0)
    poses = [rng.uniform(robot.lower, robot.upper) for _ in range(200)]
    touching = [bool(checked.collisions(q)) for q in poses]
    assert sum(touching) >= 5 and [bool(drawn.collisions(q)) for q in poses] == touching


def test_a_urdf_in_other_units_than_metres_is_said_to_be(
    robot: RobotModel, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """InMoov's URDF, exported from Blender, stands 15.6 m tall."""

    def tenfold(match: re.Match[str]) -> str:
        return 'xyz="' + " ".join(f"{10 * float(v):g}" for v in match.group(1).split()) + '"'

    text = re.sub(r'xyz="([^"]*)"', tenfold, robot.urdf_path.read_text())
    urdf = tmp_path / "tenfold.urdf"
    urdf.write_text(text)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "tenfold.yaml")]) == 0
    assert "size: the head is 14 m above the lowest link" in capsys.readouterr().out  # 1.4 m, tenfold


def test_the_hand_is_the_grasp_point_not_a_camera_the_gripper_carries(
    robot: RobotModel, tmp_path: Path
) -> None:
    """Stretch 4's wrist carries `gripper_camera_link` before its `grasp_center_link`: a frame named
    like a sensor is passed over, and a grasp point is a hand."""
    text = robot.urdf_path.read_text()
    hand = '<joint name="left_hand_joint" type="fixed">'
    assert text.count(hand) == 1 and text.count('"left_hand"') == 2
    camera = (
        '<joint name="left_gripper_camera_joint" type="fixed"><parent link="left_forearm"/>'
        '<child link="left_gripper_camera_link"/><origin xyz="0.03 0 -0.2"/></joint>'
        '<link name="left_gripper_camera_link"/>'
    )
    text = text.replace(hand, camera + hand).replace('"left_hand"', '"left_grasp_point"')
    urdf = tmp_path / "camera.urdf"
    urdf.write_text(text)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "camera.yaml")]) == 0
    assert load_robot(tmp_path / "camera.yaml").config.hands == {
        "left": "left_grasp_point",
        "right": "right_hand",
    }


def test_a_continuous_arm_roll_is_moved_within_half_a_turn_either_way(
    robot: RobotModel, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """ARMAR-6's arms turn three continuous joints each, PR2's forearm and wrist rolls are continuous:
    init-robot moves them (held, ARMAR-6's arms had five joints left for its gestures), bounded to half
    a turn either way, and says so."""
    text = robot.urdf_path.read_text()
    yaw = '<joint name="left_shoulder_yaw" type="revolute">'
    assert text.count(yaw) == 1 and text.count('<limit lower="-1.6" upper="1.6" velocity="3.0"') == 2
    text = text.replace(yaw, '<joint name="left_shoulder_yaw" type="continuous">')
    text = text.replace('<limit lower="-1.6" upper="1.6" velocity="3.0"', '<limit velocity="3.0"', 1)
    urdf = tmp_path / "roll.urdf"
    urdf.write_text(text)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "roll.yaml")]) == 0
    assert "turn at most 180° either way from zero" in capsys.readouterr().out
    rolled = load_robot(tmp_path / "roll.yaml")
    assert rolled.joint_names == robot.joint_names
    column = rolled.joint_names.index("left_shoulder_yaw")
    assert (rolled.lower[column], rolled.upper[column]) == pytest.approx((-math.pi, math.pi))
    assert rolled.joints[column].max_velocity == 3.0


def test_cli_robot_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert run_cli(["actions", "robot", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert Path(data["urdf"]).is_file()
    assert len(data["joints"]) == 12
    assert set(data["joints"][0]) == {
        "name",
        "lower",
        "upper",
        "max_velocity",
        "max_acceleration",
        "max_jerk",
    }


def test_pinocchio_and_yourdfpy_agree_on_the_urdf(robot: RobotModel) -> None:
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = rng.uniform(robot.lower, robot.upper)
        robot.urdf.update_cfg(dict(zip(robot.joint_names, q, strict=True)))
        for link in (robot.head, robot.face_screen, *robot.hands.values()):
            assert np.allclose(robot.urdf.get_transform(link), robot.link_pose(q, link), atol=1e-9)


def test_schemas_are_published(capsys: pytest.CaptureFixture[str]) -> None:
    for name, field in (("robot", "heading"), ("clip", "keyframes")):
        assert run_cli(["schema", name]) == 0
        assert field in json.loads(capsys.readouterr().out)["properties"]


def test_a_missing_library_says_which_extra_to_install() -> None:
    from masquerade.errors import require_extra

    with pytest.raises(InputError, match=r"install masquerade\[robot\]"):
        require_extra("masquerade_no_such_library", "robot")


def test_limits_that_limit_nothing_are_refused(tmp_path: Path) -> None:
    """lower above upper, or an infinite acceleration limit: a robot would get commands it cannot follow."""
    config = (DATA / "pointer.yaml").read_text()
    urdf = (DATA / "pointer.urdf").read_text()
    (tmp_path / "pointer.urdf").write_text(
        urdf.replace('lower="-0.5" upper="0.5"', 'lower="0.5" upper="-0.5"')
    )
    (tmp_path / "pointer.yaml").write_text(config)
    with pytest.raises(
        InputError, match=r"joint nod: limit lower 0\.5 must be finite and not above upper -0\.5"
    ):
        load_robot(tmp_path / "pointer.yaml")
    (tmp_path / "pointer.urdf").write_text(urdf)
    (tmp_path / "pointer.yaml").write_text(
        config.replace("nod: {max_acceleration: 3.0", "nod: {max_acceleration: .inf")
    )
    with pytest.raises(InputError, match=r"joints\.nod\.max_acceleration"):
        load_robot(tmp_path / "pointer.yaml")


def test_a_joint_named_like_a_link_is_told_apart(tmp_path: Path) -> None:
    """URDFs may name a joint like a link (Unitree's, ANYbotics'): pinocchio then has two frames of
    that name, and the link's is the one forward kinematics and init-robot mean."""
    urdf = tmp_path / "robot.urdf"
    text = (
        load_robot("default")
        .urdf_path.read_text()
        .replace('<joint name="right_elbow"', '<joint name="right_forearm"')
    )
    urdf.write_text(text)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "robot.yaml")]) == 0
    robot = load_robot(tmp_path / "robot.yaml")
    default = load_robot("default")
    assert np.allclose(
        robot.link_pose(np.zeros(len(robot.joints)), "right_forearm"),
        default.link_pose(np.zeros(len(default.joints)), "right_forearm"),
    )


def test_a_link_without_shapes_joins_its_neighbours(tmp_path: Path) -> None:
    """As in MoveIt, links on either side of a link without collision shapes (an elbow's or a wrist's
    intermediate link) are adjacent: they meet at their joints and are never checked."""
    text = (DATA / "pointer.urdf").read_text()
    (tmp_path / "pointer.yaml").write_text((DATA / "pointer.yaml").read_text())

    def checked(urdf: str) -> set[frozenset[str]]:
        (tmp_path / "pointer.urdf").write_text(urdf)
        robot = load_robot(tmp_path / "pointer.yaml")
        geometry = robot._pinocchio[3]
        names = [robot._link_of(shape.name) for shape in geometry.geometryObjects]
        return {frozenset((names[p.first], names[p.second])) for p in geometry.collisionPairs}

    assert frozenset(("body", "forearm")) in checked(text)
    shapeless_arm = re.sub(r'<link name="arm">.*?</link>', '<link name="arm"/>', text)
    pairs = checked(shapeless_arm)
    assert frozenset(("body", "forearm")) not in pairs and frozenset(("base", "forearm")) in pairs


def test_a_placeholder_velocity_limit_is_not_taken_for_a_real_one(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A URDF's velocity of 100 rad/s (iCub's) stands for "not given": taken at face value, its
    derived acceleration and jerk let transitions swing far past their targets."""
    urdf = tmp_path / "robot.urdf"
    text = load_robot("default").urdf_path.read_text()
    urdf.write_text(
        re.sub(r'(<joint name="left_elbow".*?velocity=")[^"]*"', r'\g<1>100.0"', text, flags=re.S)
    )
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "robot.yaml")]) == 0
    assert "left_elbow" in next(
        line for line in capsys.readouterr().out.splitlines() if "rad/s assumed" in line
    )
    robot = load_robot(tmp_path / "robot.yaml")
    elbow = next(j for j in robot.joints if j.name == "left_elbow")
    assert elbow.max_velocity == 1.0 and elbow.max_acceleration <= 10.0


def test_an_arm_ending_in_its_forearm_has_its_hand_at_the_forearms_far_end(
    robot: RobotModel, tmp_path: Path
) -> None:
    """Unitree H1's arms end in an elbow link whose origin is at the elbow: the default robot without
    its hand links is such a robot. init-robot puts each hand at twice the forearm's mass centre, and
    the robot model places a shapeless link there, so that IK moves the hand, not the elbow."""
    import xml.etree.ElementTree as ET

    root = ET.parse(robot.urdf_path).getroot()
    for element in [*root.findall("link"), *root.findall("joint")]:
        if element.get("name") in ("left_hand", "right_hand", "left_hand_joint", "right_hand_joint"):
            root.remove(element)
    urdf = tmp_path / "handless.urdf"
    urdf.write_text(ET.tostring(root, encoding="unicode"))
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "handless.yaml")]) == 0
    handless = load_robot(tmp_path / "handless.yaml")
    assert handless.config.hands == {"left": "left_forearm", "right": "right_forearm"}
    for side in ("left", "right"):
        assert handless.config.hand_points[side] == pytest.approx((0.0, 0.0, -0.22))
        where = handless.link_positions(handless.rest_pose[None], handless.hands[side])[0]
        forearm = handless.link_pose(handless.rest_pose, f"{side}_forearm")
        assert where == pytest.approx(forearm[:3, :3] @ [0.0, 0.0, -0.22] + forearm[:3, 3])
    config = (tmp_path / "handless.yaml").read_text().replace("hands: {left: left_forearm, ", "hands: {")
    (tmp_path / "one.yaml").write_text(config)
    with pytest.raises(InputError, match=r"hand_points\.left: no hand on that side"):
        load_robot(tmp_path / "one.yaml")


def _arms_mounted_on(
    robot: RobotModel, tmp_path: Path, link: str, joint: str, inner: float, axis: str
) -> RobotModel:
    """The default robot with each shoulder on a new link (`{side}_{link}`), turned about `axis` by a
    revolute joint (`{side}_{joint}`) on the torso `inner` m from the midline (0: both on the spine,
    a girdle), configured by init-robot alone."""
    text = robot.urdf_path.read_text()
    for side, sign in (("left", 1), ("right", -1)):
        mounted = f'<parent link="torso"/>\n    <child link="{side}_shoulder"/>\n    <origin xyz="0 {0.21 * sign} 0.4"'
        assert mounted in text
        text = text.replace(
            mounted,
            f'<parent link="{side}_{link}"/>\n    <child link="{side}_shoulder"/>\n'
            f'    <origin xyz="0 {(0.21 - inner) * sign:g} 0"',
        )
        text = text.replace(
            "</robot>",
            f'<link name="{side}_{link}"/>\n<joint name="{side}_{joint}" type="revolute">'
            f'<parent link="torso"/><child link="{side}_{link}"/><origin xyz="0 {inner * sign:g} 0.4"/>'
            f'<axis xyz="{axis}"/><limit lower="-0.2" upper="0.2" velocity="1.0" effort="10"/></joint>\n</robot>',
        )
    urdf = tmp_path / f"{link}.urdf"
    urdf.write_text(text)
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / f"{link}.yaml")]) == 0
    return load_robot(tmp_path / f"{link}.yaml")


def test_arms_on_a_shoulder_girdle_are_told_apart_and_measured_from_where_they_part(
    robot: RobotModel, tmp_path: Path
) -> None:
    """ARMAR-4's arms start with a joint each on the spine, at one place: an arm's side is where its
    links lie, and its shoulder where the two arms part. The default robot on such a girdle keeps
    both arms, its shoulder width and its arm length."""
    from masquerade.actions.gestures import measure_body

    girdled = _arms_mounted_on(robot, tmp_path, "girdle", "girdle_turn", inner=0.0, axis="0 0 1")
    assert girdled.config.hands == robot.config.hands
    body, default = measure_body(girdled), measure_body(robot)
    assert body.shoulder_width == pytest.approx(default.shoulder_width, abs=0.01)
    assert body.arm_length == pytest.approx(default.arm_length, rel=0.05)


def test_an_arm_with_a_clavicle_bends_its_elbow_to_bring_the_hand_to_the_face(
    robot: RobotModel, tmp_path: Path
) -> None:
    """ARMAR-6's arms start with a clavicle joint near the spine, then three at the shoulder: its
    elbow is the fifth joint. Found where the arm bends, not counted, the elbow is moved by IK, and
    the default robot on clavicles covers its face as it does without them."""
    from masquerade.actions.gesture_ik import REACHED, GestureSolver
    from masquerade.actions.gestures import Hand, measure_body, shoulder_to_elbow

    clavicled = _arms_mounted_on(robot, tmp_path, "clavicle", "shrug", inner=0.08, axis="1 0 0")
    for side, hand in clavicled.hands.items():
        assert shoulder_to_elbow(clavicled, hand) == [
            f"{side}_shrug",
            *(f"{side}_shoulder_{turn}" for turn in ("pitch", "roll", "yaw")),
            f"{side}_elbow",
        ]
    solver = GestureSolver(clavicled)
    covering = {"main": Hand(0.35, 0.4, -0.05, "head"), "other": Hand(0.35, 0.4, -0.05, "head")}
    q = solver.solve_pose(covering, solver.rest_q)
    assert solver._miss(covering, q) <= 2 * REACHED * measure_body(clavicled).arm_length


@pytest.mark.parametrize(("renamed", "head"), [("upper_neck", "upper_neck"), ("skull", "skull")])
def test_a_robot_whose_head_is_not_named_so_is_configured_from_its_neck(
    robot: RobotModel, tmp_path: Path, renamed: str, head: str
) -> None:
    """JVRC-1 names its head links NECK_Y_S, NECK_R_S and NECK_P_S: with no link named like a head,
    the head is where the neck's joints end (past a joint below a link named neck, to a skull), and
    the arms are found below it (the highest link, a screen fixed to the head, has none)."""
    text = robot.urdf_path.read_text()
    assert text.count('"head"') == 3
    urdf = tmp_path / "necked.urdf"
    urdf.write_text(text.replace('"head"', f'"{renamed}"'))
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "necked.yaml")]) == 0
    necked = load_robot(tmp_path / "necked.yaml")
    assert necked.head == head and necked.config.hands == robot.config.hands
    assert necked.joint_names == robot.joint_names  # the head's own tilt too
    assert f"took the end of the neck, {head}" in (tmp_path / "necked.yaml").read_text()


def test_with_no_head_or_neck_named_the_arms_are_found_below_the_joints_the_highest_link_is_on(
    robot: RobotModel, tmp_path: Path
) -> None:
    """Kinova's Movo names its head links pan_link and tilt_link, and its highest link is a camera on
    them: the arms hang from the torso below those joints, not from the camera."""
    text = robot.urdf_path.read_text()
    assert text.count('"head"') == 3 and text.count('"neck"') == 3
    urdf = tmp_path / "pan_tilt.urdf"
    urdf.write_text(text.replace('"head"', '"tilt_link"').replace('"neck"', '"pan_link"'))
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "pan_tilt.yaml")]) == 0
    pan_tilt = load_robot(tmp_path / "pan_tilt.yaml")
    assert pan_tilt.config.hands == robot.config.hands and pan_tilt.joint_names == robot.joint_names


def test_an_eye_that_turns_in_the_head_is_not_the_head(robot: RobotModel, tmp_path: Path) -> None:
    """InMoov's eyes are links named i01.head.eyeRight_link on joints below its skull."""
    eye = (
        '<joint name="head_eye_joint" type="revolute"><parent link="head"/><child link="head_eye_left"/>'
        '<origin xyz="0.1 0.04 0.05"/><axis xyz="0 0 1"/><limit lower="-0.5" upper="0.5" velocity="2" '
        'effort="1"/></joint><link name="head_eye_left"/>\n</robot>'
    )
    urdf = tmp_path / "eyed.urdf"
    urdf.write_text(robot.urdf_path.read_text().replace("</robot>", eye))
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "eyed.yaml")]) == 0
    assert load_robot(tmp_path / "eyed.yaml").head == "head"


@pytest.mark.parametrize("kind", ["floating", "planar"])
def test_a_base_left_free_for_a_simulator_is_fixed_where_its_origin_puts_it(
    robot: RobotModel, tmp_path: Path, kind: str
) -> None:
    """URDFs made for simulators may join the base to a world link by a floating or planar joint: it is
    frozen at its origin like any joint the library does not move, not refused."""
    base = f'<link name="world"/><joint name="free_base" type="{kind}"><parent link="world"/>'
    base += '<child link="base_link"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/></joint>\n</robot>'
    urdf = tmp_path / f"{kind}.urdf"
    urdf.write_text(robot.urdf_path.read_text().replace("</robot>", base))
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / f"{kind}.yaml")]) == 0
    free = load_robot(tmp_path / f"{kind}.yaml")
    assert free.joint_names == robot.joint_names and free.hands == robot.hands


def test_a_visual_of_no_size_is_left_out_and_loads_without_warnings(
    robot: RobotModel, tmp_path: Path
) -> None:
    """ARMAR-4's URDF gives links placeholder spheres of radius 0: trimesh divided by that radius to
    draw them, a RuntimeWarning on every load. Such a visual is left out; a collision shape stays."""
    import warnings

    placeholder = '<geometry><sphere radius="0.00"/></geometry>'
    text = robot.urdf_path.read_text()
    assert text.count('<link name="head">') == 1
    shapes = f'<visual>{placeholder}<material name="white"/></visual><collision>{placeholder}</collision>'
    urdf = tmp_path / "placeholder.urdf"
    urdf.write_text(text.replace('<link name="head">', f'<link name="head">{shapes}'))
    config = tmp_path / "robot.yaml"
    config.write_text(robot.config_path.read_text().replace("urdf: default.urdf", f"urdf: {urdf}"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        placed = load_robot(config)
    head = placed.urdf.link_map["head"]
    assert len(head.visuals) == len(robot.urdf.link_map["head"].visuals)
    assert len(head.collisions) == len(robot.urdf.link_map["head"].collisions) + 1


def test_a_torso_whose_arms_hang_from_fixed_mounts_is_approximated_as_a_torso(tmp_path: Path) -> None:
    """Movo's arms and head hang from its column by fixed mounting plates. Without its mesh the column
    had become a rod to its head, and the arms swept through it wherever they moved; it is a torso,
    the box of its inertia, as a column with moving joints on it is."""
    mesh = '<collision><geometry><mesh filename="package://not_installed/m.stl"/></geometry></collision>'
    inertial = '<inertial><origin xyz="0 0 0.3"/><mass value="10"/>'
    inertial += '<inertia ixx="0.3" iyy="0.3" izz="0.2" ixy="0" ixz="0" iyz="0"/></inertial>'
    parts = [f'<robot name="column"><link name="column">{mesh}{inertial}</link>']
    for name, y in (("left", 0.15), ("right", -0.15), ("head", 0.0)):
        parts.append(
            f'<joint name="{name}_mount" type="fixed"><parent link="column"/><child link="{name}_plate"/>'
            f'<origin xyz="0 {y} {0.6 if name == "head" else 0.5}"/></joint><link name="{name}_plate"/>'
            f'<joint name="{name}_turn" type="revolute"><parent link="{name}_plate"/>'
            f'<child link="{name}_link"/><axis xyz="0 1 0"/>'
            '<limit lower="-1" upper="1" velocity="1" effort="1"/></joint>'
            f'<link name="{name}_link"/>'
        )
    text = "".join(parts) + "</robot>"
    prepared = prepared_urdf(text, tmp_path, moved=["left_turn", "right_turn", "head_turn"], held={})
    assert prepared.approximated_links == ("column",)
    column = next(link for link in ET.fromstring(prepared.text).iter("link") if link.get("name") == "column")
    assert [shape.tag for shape in column.findall("collision/geometry/*")] == ["box"]


def test_parts_that_only_slide_along_each_other_are_not_checked(robot: RobotModel, tmp_path: Path) -> None:
    """Stretch's telescoping arm: its segments and the lift carrying them overlap by design wherever
    they slide, and the segments retracted had been flagged touching the lift, which held every
    keyframe of its arm. A mast of two sliding segments on the default robot's torso: the top one,
    retracted into the torso, is not checked against it, and still is against the arms."""
    segment = (
        '<joint name="{0}" type="prismatic"><parent link="{1}"/><child link="{0}_link"/>'
        '<origin xyz="{2} 0 {3}"/><axis xyz="0 0 1"/><limit lower="0" upper="0.2" velocity="0.5" '
        'effort="10"/></joint><link name="{0}_link"><collision><origin xyz="0 0 0.1"/><geometry>'
        '<box size="0.04 0.04 0.2"/></geometry></collision></link>'
    )
    mast = segment.format("mast_lower", "torso", -0.09, 0.1) + segment.format(
        "mast_upper", "mast_lower_link", 0, 0
    )
    urdf = tmp_path / "mast.urdf"
    urdf.write_text(robot.urdf_path.read_text().replace("</robot>", mast + "\n</robot>"))
    config = tmp_path / "mast.yaml"
    joints = "joints:\n  mast_lower: {max_acceleration: 1.0, max_jerk: 10.0}\n"
    joints += "  mast_upper: {max_acceleration: 1.0, max_jerk: 10.0}\n"
    text = robot.config_path.read_text().replace("urdf: default.urdf", f"urdf: {urdf}")
    config.write_text(text.replace("joints:\n", joints))
    masted = load_robot(config)
    geometry = masted._pinocchio[3]
    objects = geometry.geometryObjects
    checked = {
        frozenset((masted._link_of(objects[p.first].name), masted._link_of(objects[p.second].name)))
        for p in geometry.collisionPairs
    }
    assert frozenset(("torso", "mast_upper_link")) not in checked
    assert frozenset(("left_hand", "mast_upper_link")) in checked
    assert masted.collisions(masted.rest_pose) == []


def test_a_chain_of_thousands_of_fixed_links_is_approximated_without_recursing(
    robot: RobotModel, tmp_path: Path
) -> None:
    """Whether a link carries moving joints is found by walking up from each, not by recursion: a
    sensor tree exported as 3000 fixed links, one below the other, is read like any other."""
    links, above = [], "face_screen"
    for k in range(3000):
        links.append(
            f'<joint name="fixed_{k}" type="fixed"><parent link="{above}"/><child link="part_{k}"/>'
            f'<origin xyz="0 0 0.0001"/></joint><link name="part_{k}"/>'
        )
        above = f"part_{k}"
    mesh = '<collision><geometry><mesh filename="package://not_installed/m.stl"/></geometry></collision>'
    text = robot.urdf_path.read_text().replace("</robot>", "".join(links) + "</robot>")
    text = text.replace('<link name="part_0"/>', f'<link name="part_0">{mesh}</link>')
    prepared = prepared_urdf(text, tmp_path, moved=robot.joint_names, held={})
    assert prepared.approximated_links == ("part_0",)


def test_hands_never_rest_through_the_floor_when_every_rest_tried_touches(
    robot: RobotModel, tmp_path: Path
) -> None:
    """Movo's arms point forward at the zero pose and reach below its base when they hang, and its
    head met its column once turned in every rest tried: the first try, hands 29 cm through the
    floor, had won the tie. The default robot with such arms (1.2 m to the hand, forward at zero)
    and a post its turning torso meets: its hands rest above the floor."""
    text = robot.urdf_path.read_text().replace(
        '<origin xyz="0 0 -0.24" rpy="0 0 0"/>', '<origin xyz="0 0 -1.2"/>'
    )
    for y in ("0.21", "-0.21"):
        shoulder = f'<origin xyz="0 {y} 0.4" rpy="0 0 0"/>\n    <axis xyz="0 -1 0"/>\n    <limit lower="-1.0" upper="3.0"'
        assert shoulder in text
        forward = f'<origin xyz="0 {y} 0.4" rpy="0 -1.5708 0"/>\n    <axis xyz="0 -1 0"/>\n    <limit lower="-2.6" upper="1.4"'
        text = text.replace(shoulder, forward)
    post = (
        '<joint name="post_joint" type="fixed"><parent link="base_link"/><child link="post"/>'
        '<origin xyz="0.16 0 1.0"/></joint><link name="post"><collision><geometry>'
        '<box size="0.02 0.02 0.2"/></geometry></collision></link>'
    )
    urdf = tmp_path / "reaching.urdf"
    urdf.write_text(text.replace("</robot>", post + "\n</robot>"))
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "reaching.yaml")]) == 0
    reaching = load_robot(tmp_path / "reaching.yaml")
    zero = np.clip(np.zeros(len(reaching.joints)), reaching.lower, reaching.upper)
    assert reaching.lowest_point(reaching.rest_pose) >= reaching.lowest_point(zero) - 0.01
    assert reaching.config.base_height == 0.0
