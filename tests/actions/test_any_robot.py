"""Robots the project has never seen, from example-robot-data's URDFs: `init-robot` alone configures
them, their 13 motions (solved by IK) pass the checks in all 7 heading variants, and forward
kinematics shows each motion reads as its name. No robot is special-cased: one list of URDFs, one
set of checks, the same thresholds for all."""

from __future__ import annotations

import json
import math
import re
import xml.etree.ElementTree as ET
from importlib import metadata
from pathlib import Path

import numpy as np
import pytest
import yourdfpy

from masquerade.actions import stage
from masquerade.actions.check import limit_problems, transition_problems
from masquerade.actions.gesture_ik import GestureSolver
from masquerade.actions.gestures import arm_chain, gesture, measure_body
from masquerade.actions.library import ActionLibrary, load_library, sampled_collisions
from masquerade.actions.player import ActionPlayer
from masquerade.actions.robot import load_robot
from masquerade.actions.stage import Actions, Outcome
from masquerade.actions.transitions import (
    Playing,
    RoutePlanner,
    Stretch,
    TransitionPlanner,
    route_collisions,
    steps,
)

from .conftest import run_cli

pytestmark = pytest.mark.slow


def robots_folder() -> Path:
    """example-robot-data installs its URDFs and meshes as share/example-robot-data (a ROS package)."""
    try:
        files = metadata.files("example-robot-data") or []
    except metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed (a test dependency)")
    package = next(f for f in files if f.name == "package.xml" and "example-robot-data" in str(f))
    return Path(str(package.locate())).parent / "robots"


URDFS = {
    "tiago": "tiago_description/robots/tiago.urdf",
    "talos": "talos_data/robots/talos_full_v2.urdf",
    "icub": "icub_description/robots/icub.urdf",
    "g1": "g1_description/urdf/g1_29dof_rev_1_0.urdf",
}
STRIPPED = "tiago_without_meshes"
ROBOTS = [*URDFS, STRIPPED]
HANDS_AT_BODY = frozenset({"cry", "hide_away", "teasing", "cross_arms"})
HAND_NAME = re.compile(r"hand|palm|gripper", re.IGNORECASE)


@pytest.fixture(scope="session")
def configs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Every robot configured by `masquerade actions init-robot` alone."""
    folder = tmp_path_factory.mktemp("robots")
    urdfs = {name: robots_folder() / path for name, path in URDFS.items()}
    # the same robot with mesh references no ROS workspace resolves: shapes are approximated
    stripped = folder / "stripped" / "tiago.urdf"
    stripped.parent.mkdir()
    stripped.write_text(urdfs["tiago"].read_text().replace("package://", "package://not_installed_"))
    urdfs[STRIPPED] = stripped
    found = {}
    for name, urdf in urdfs.items():
        config = folder / f"{name}.yaml"
        assert run_cli(["actions", "init-robot", str(urdf), "-o", str(config)]) == 0
        found[name] = config
    return found


_libraries: dict[str, ActionLibrary] = {}


@pytest.fixture
def library(request: pytest.FixtureRequest, configs: dict[str, Path]) -> ActionLibrary:
    """The robot's library, solved once per test session."""
    name = request.param
    if name not in _libraries:
        _libraries[name] = load_library(configs[name])
    return _libraries[name]


def test_init_robot_says_what_it_guessed(
    configs: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    capsys.readouterr()
    tiago = robots_folder() / URDFS["tiago"]
    assert run_cli(["actions", "init-robot", str(tiago), "-o", str(tmp_path / "tiago.yaml")]) == 0
    out = capsys.readouterr().out
    assert "heading by base (base_yaw)" in out  # TIAGo has wheels and no waist
    assert "check:" in out and "acceleration and jerk limits derived from the URDF's velocity limits" in out
    assert "do not resolve" in configs[STRIPPED].read_text()
    assert run_cli(["actions", "robot", "--robot", str(configs["talos"]), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert (
        Path(summary["urdf"]).is_file() and summary["head"] and summary["hands"].keys() == {"left", "right"}
    )
    assert summary["heading"]["by"] == "waist" and len(summary["joints"]) >= 16


def test_a_urdf_without_its_meshes_loads_with_approximated_shapes(configs: dict[str, Path]) -> None:
    with pytest.warns(UserWarning, match="approximated"):
        robot = load_robot(configs[STRIPPED])
    assert len(robot.prepared.approximated_links) > 10
    assert robot.collisions(robot.rest_pose) == []
    assert robot.display_urdf_path.is_file() and "face_screen" in robot.display_urdf_path.read_text()


@pytest.mark.parametrize("name", list(URDFS))
def test_collision_answers_do_not_depend_on_the_query_before(configs: dict[str, Path], name: str) -> None:
    """The same pose touches or not whatever was asked before it (convex hulls that kept state from
    the previous query flipped 5 of 200 iCub poses)."""
    robot = load_robot(configs[name])
    rng = np.random.default_rng(0)
    poses = [
        np.clip(robot.rest_pose + rng.normal(0, 0.6, len(robot.joints)), robot.lower, robot.upper)
        for _ in range(200)
    ]
    forward = [bool(robot.collisions(q)) for q in poses]
    backward = [bool(robot.collisions(q)) for q in reversed(poses)][::-1]
    assert forward == backward


@pytest.mark.parametrize("library", ROBOTS, indirect=True)
def test_thirteen_motions_in_seven_variants_within_limits_and_collision_free(library: ActionLibrary) -> None:
    assert len(library.clips) == 13 and len(library.variants) == 91
    assert variant_problems(library) == []


def variant_problems(library: ActionLibrary) -> list[str]:
    """Limit violations and self-collisions of every variant, the first of each."""
    problems = []
    for (motion, index), clip in library.variants.items():
        problems += [
            f"{motion}[{index}] {p}"
            for p in limit_problems(library.robot, *clip.sample(clip.sample_times(100)))
        ]
        problems += [
            f"{motion}[{index}] {a}-{b} at {t:.2f}" for t, a, b in sampled_collisions(library.robot, clip)[:1]
        ]
    return problems


def _reversals(signal: np.ndarray, amplitude: float) -> int:
    """Direction changes of a signal, counting only swings of at least `amplitude`."""
    count, direction, extreme = 0, 0.0, signal[0]
    for value in signal[1:]:
        step = value - extreme
        if direction == 0:
            if abs(step) >= amplitude:
                direction, extreme = np.sign(step), value
        elif step * direction > 0:
            extreme = value  # further the same way
        elif abs(step) >= amplitude:  # turned back by at least the amplitude
            count, direction, extreme = count + 1, -direction, value
    return count


class Reading:
    """What forward kinematics shows of one motion (heading straight ahead), in the body's front frame."""

    def __init__(self, library: ActionLibrary, motion: str) -> None:
        robot = library.robot
        self.body = measure_body(robot)
        clip = library.clip(motion, library.nearest_variant(0.0))
        self.q = clip.sample(clip.sample_times(25.0))[0]
        self.rest = robot.rest_pose
        front = self.body.front
        self.hands = {s: robot.link_positions(self.q, link) @ front for s, link in robot.hands.items()}
        head_rest = robot.link_pose(self.rest, robot.head)[:3, :3]
        forward = np.array(
            [robot.link_pose(q, robot.head)[:3, :3] @ head_rest.T @ front[:, 0] for q in self.q]
        )
        forward = forward @ front
        self.head_down = -np.arcsin(np.clip(forward[:, 2], -1, 1))
        self.head_yaw = np.unwrap(np.arctan2(forward[:, 1], forward[:, 0]))
        self.head = robot.link_positions(self.q, robot.head) @ front
        self.main = "right" if "right" in self.hands else "left"
        self.length = self.body.arm_length

    def above_shoulder(self, side: str) -> np.ndarray:
        return self.hands[side][:, 2] - self.body.shoulders[side][2]

    def forward_of_shoulder(self, side: str) -> np.ndarray:
        return self.hands[side][:, 0] - self.body.shoulders[side][0]

    def to_face(self, side: str) -> np.ndarray:
        return np.linalg.norm(self.hands[side] - self.body.head, axis=1)

    def all_hands(self, values: dict[str, np.ndarray]) -> np.ndarray:
        return np.min(np.stack(list(values.values())), axis=0)


def _reads_as(motion: str, r: Reading) -> bool:
    L, sides = r.length, list(r.hands)
    if motion == "small_bow":
        return r.head_down.max() > 0.2 or (r.head[:, 0] - r.head[0, 0]).max() > 0.05
    if motion == "wave_hand_big":
        high = r.above_shoulder(r.main) > 0.3 * L
        return high.any() and _reversals(r.hands[r.main][high, 1], 0.1 * L) >= 3
    if motion == "wave_hand_small":
        return _reversals(r.hands[r.main][:, 1], 0.05 * L) >= 3
    if motion == "push_away":
        return bool((r.all_hands({s: r.forward_of_shoulder(s) for s in sides}) > 0.5 * L).any())
    if motion == "cross_arms":
        half = r.body.shoulder_width / 2
        outward = {s: (1 if s == "left" else -1) * (r.hands[s][:, 1] - r.body.midline) for s in sides}
        return all((outward[s] < 0.3 * half).any() for s in sides)
    if motion in ("hide_away", "cry"):
        return bool((-r.all_hands({s: -r.to_face(s) for s in sides}) < 0.6 * L).any())
    if motion == "look_around":
        return r.head_yaw.max() - r.head_yaw.min() >= math.radians(40)
    if motion == "read_book":
        ahead = r.all_hands({s: r.forward_of_shoulder(s) for s in sides}) > 0.25 * L
        return bool((ahead & (r.head_down > 0.25)).any())
    if motion == "attract_closer":
        return _reversals(r.hands[r.main][:, 0], 0.15 * L) >= 3
    if motion == "teasing":
        near = -r.all_hands({s: -r.to_face(s) for s in sides}) < 0.6 * L
        return near.any() and _reversals(r.hands[r.main][near, 0], 0.04 * L) >= 3
    if motion == "yawn":
        stretched = (r.all_hands({s: r.above_shoulder(s) for s in sides}) > 0.3 * L).any()
        return bool(stretched or (r.to_face(r.main) < 0.4 * L).any())
    if motion == "standstill":
        return float(np.abs(r.q - r.rest).max()) <= 0.05
    raise AssertionError(f"no reading for {motion}")


def unread(library: ActionLibrary) -> list[str]:
    """The motions whose forward kinematics do not read as their name."""
    return [m for m in library.motion_names if not _reads_as(m, Reading(library, m))]


@pytest.mark.parametrize("library", ROBOTS, indirect=True)
def test_each_motion_reads_as_its_name(library: ActionLibrary) -> None:
    motions = [m for m in library.motion_names if m not in HANDS_AT_BODY]
    unread = [motion for motion in motions if not _reads_as(motion, Reading(library, motion))]
    assert unread == []


@pytest.mark.parametrize("library", ROBOTS, indirect=True)
def test_hands_reach_the_face_and_the_midline(library: ActionLibrary) -> None:
    unread = [motion for motion in sorted(HANDS_AT_BODY) if not _reads_as(motion, Reading(library, motion))]
    assert unread == []


@pytest.mark.parametrize("library", ROBOTS, indirect=True)
def test_transitions_between_motions_keep_clear_of_the_body(library: ActionLibrary) -> None:
    """From a seeded sample of instants inside every motion to the start of others, and from rest to
    every motion: the way the player takes touches nothing, stays inside the limits and arrives."""
    robot = library.robot
    planner = RoutePlanner(robot)
    zeros = np.zeros(len(robot.joints))
    rng = np.random.default_rng(13)
    names = library.motion_names
    problems = []
    for source in names:
        yaw = int(rng.integers(7))
        clip = library.clip(source, yaw)
        starts = [(f"{source}@{t:.1f}s", clip.state(t)) for t in rng.uniform(0, clip.duration, 2)]
        for label, start in [*starts, ("rest", (robot.rest_pose, zeros, zeros))]:
            target_name = str(rng.choice([n for n in names if n != source]))
            target = library.clip(target_name, yaw).state(0.0)
            route = planner.plan(start, target)
            found = transition_problems(robot, route, 100.0)
            found += [f"{a} touches {b} at {t:.1f} s" for t, a, b in route_collisions(robot, route)[:1]]
            if not np.allclose(route.state(route.duration)[0], target[0], atol=1e-6):
                found.append("does not arrive")
            problems += [f"{label} -> {target_name}[{yaw}]: {p}" for p in found]
    assert problems == []


@pytest.mark.parametrize("library", ["g1"], indirect=True)
def test_an_arm_goes_round_the_body_where_the_straight_way_sweeps_through_it(library: ActionLibrary) -> None:
    """G1 holds its book with its elbows tucked in front of its chest: straight from rest, an elbow
    passes through the torso; the player's way goes round."""
    robot = library.robot
    zeros = np.zeros(len(robot.joints))
    rest = (robot.rest_pose, zeros, zeros)
    book = library.clip("read_book", 3).state(0.0)
    assert route_collisions(robot, TransitionPlanner(robot).plan(rest, book))
    route = RoutePlanner(robot).plan(rest, book)
    assert len(route.legs) > 1 and route.touching is None and route_collisions(robot, route) == []


@pytest.mark.parametrize("library", ["talos"], indirect=True)
def test_hands_closing_fast_are_left_at_the_next_keyframe(library: ActionLibrary) -> None:
    """Two seconds into Talos's push the grippers close fast on each other: braking anywhere carries
    them into contact, so the player plays the push on to its next keyframe and leaves from there."""
    robot = library.robot
    player = ActionPlayer(library)
    push = library.clip("push_away", 3)
    started = player.play(0.0, "push_away", 3)
    leave = started + 2.0
    cry = library.clip("cry", 3).state(0.0)
    assert RoutePlanner(robot).plan(push.state(2.0), cry).touching is not None
    player.play(leave, "cry", 3)
    commands = [player.step(leave + k / 10).positions for k in range(60)]
    assert all(robot.collisions(np.array(q)) == [] for q in commands)
    played_on = np.array(commands[:3])  # the push's own way, then the transition from its keyframe
    assert np.allclose(played_on, [push.state(2.0 + k / 10)[0] for k in range(3)])


@pytest.mark.parametrize("library", ["talos"], indirect=True)
def test_a_long_search_goes_on_in_spare_time_and_its_motion_starts_later(library: ActionLibrary) -> None:
    """The same leave of Talos's push tries every detour: more than a motion's way gets at once. The
    push plays on while the search is sliced into the loop's spare time; cry starts `plan_lead`
    later, on the way one whole search from there finds."""
    actions = Actions(library)
    push = library.clip("push_away", 3)
    started = actions.play(0.0, "push_away", 0.0).motion
    assert started is not None
    leave = started.t + started.duration + 2.0
    assert actions.play(leave, "cry", 0.0) == Outcome()
    for _ in range(40):
        actions.search(steps(5))
    at = leave + actions.plan_lead
    begun = actions.due(at).motion
    assert begun is not None and begun.t == pytest.approx(at, abs=1e-6) and begun.previous == "push_away"
    whole = RoutePlanner(library.robot).plan(
        push.state(2.0 + actions.plan_lead),
        library.clip("cry", 3).state(0.0),
        (Playing(push), 2.0 + actions.plan_lead),
    )
    assert begun.duration == pytest.approx(whole.duration) and whole.touching is None


@pytest.mark.parametrize("library", ["talos"], indirect=True)
def test_a_search_late_for_its_motion_does_not_hold_the_loop_and_changes_no_command(
    library: ActionLibrary, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Cry chosen to be due as push reaches 2 s, where its way plays push on to the next keyframe;
    the search gets no spare time before it is due, then only enough a tick to end halfway there.
    Nothing starts meanwhile and push plays on; the way is then taken as from when cry was due, so
    every command is the one of the search finished on time."""
    actions = Actions(library)
    push, lead = library.clip("push_away", 3), actions.plan_lead
    started = actions.play(0.0, "push_away", 0.0).motion
    assert started is not None
    monkeypatch.setattr(stage, "AT_ONCE", 0)  # cry's way, found at once, is searched for in spare time
    due = started.t + started.duration + 2.0
    assert actions.play(due - lead, "cry", 0.0) == Outcome()
    searched = [0]
    on_time = RoutePlanner(library.robot).planning(
        push.state(2.0), library.clip("cry", 3).state(0.0), (Playing(push), 2.0)
    )
    on_time.advance(lambda: searched.append(1) is None)
    way = on_time.finish()
    assert isinstance(way.legs[0], Stretch) and way.touching is None
    per_tick = math.ceil(len(searched) / (way.legs[0].duration * 50))
    ticks = 0
    while (begun := actions.due(due + ticks / 100).motion) is None:
        assert np.allclose(actions.player.step(due + ticks / 100).positions, push.state(2.0 + ticks / 100)[0])
        actions.search(steps(per_tick))
        ticks += 1
    assert ticks > 1 and begun.t == pytest.approx(due + ticks / 100) and begun.previous == "push_away"
    assert begun.duration == pytest.approx(way.duration - ticks / 100)
    for k in range(ticks, round(way.duration * 100), 7):
        assert np.allclose(actions.player.step(due + k / 100).positions, way.state(k / 100)[0])


def test_a_quadruped_is_refused_in_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Limbs that end on the floor are legs: a robot dog has no arms to gesture with."""
    capsys.readouterr()
    go1 = robots_folder() / "go1_description/urdf/go1.urdf"
    assert run_cli(["actions", "init-robot", str(go1), "-o", str(tmp_path / "go1.yaml")]) != 0
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "no arms found" in error[0] and "not ending on the floor" in error[0]
    assert not (tmp_path / "go1.yaml").exists()


def test_shapes_of_one_arm_touching_at_the_zero_pose_are_not_checked_against_each_other(
    configs: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Baxter's URDF draws the cylinder over its upper arm flush against its forearm's at the elbow.
    Checked, every straight elbow touched: the arms neither stretched up (yawn) nor folded (cross_arms;
    the keyframes were held). Within one arm at the zero pose, the pair touches by construction and
    init-robot allows it. Talos's hands touch its thighs at the zero pose: two limbs, still checked."""
    capsys.readouterr()
    urdf = robots_folder() / "baxter_description/urdf/baxter.urdf"
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "baxter.yaml")]) == 0
    assert "2 within an arm at the zero pose" in capsys.readouterr().out
    baxter = load_robot(tmp_path / "baxter.yaml")
    assert {"left_upper_elbow_visual", "left_upper_forearm"} in map(set, baxter.config.allowed_collisions)
    solver = GestureSolver(baxter)
    for name in ("cross_arms", "yawn"):
        motion = gesture(name)
        assert motion is not None
        clip = solver.solve(motion)
        assert [r for r in solver.held if r.motion == name] == [] and sampled_collisions(baxter, clip) == []
    talos = load_robot(configs["talos"])
    zero = np.clip(np.zeros(len(talos.joints)), talos.lower, talos.upper)
    assert any(("leg" in a) != ("leg" in b) for a, b, _ in talos.collisions(zero))  # a leg and an arm


def test_pr2_arms_run_through_their_rolls_to_the_grippers_and_its_base_turns_on_its_wheels(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """An arm's continuous forearm and wrist rolls are arm joints, not wheels: the hand is past them,
    where the fingers branch off; the wheels are on the floor, and the base turns on them."""
    capsys.readouterr()
    urdf = robots_folder() / "pr2_description/urdf/pr2.urdf"
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "pr2.yaml")]) == 0
    wheels = re.search(r"it has wheels \(([^)]*)\)", capsys.readouterr().out)
    robot = load_robot(tmp_path / "pr2.yaml")
    assert robot.heading_by == "base" and wheels is not None
    joints = yourdfpy.URDF.load(str(urdf), build_scene_graph=False, load_meshes=False).robot.joints
    parent = {j.child: j for j in joints}
    arm_joints = set()
    for hand in robot.hands.values():
        link, path = hand, []
        while link != robot.torso:
            path.append(parent[link])
            link = parent[link].parent
        arm_joints |= {j.name for j in path if j.type != "fixed"}
        assert any(j.type == "continuous" for j in path), "the hand is past the arm's rolls"
        assert all(j.name in robot.joint_names for j in path if j.type == "revolute")
        # the arm ends at the hand: below it (through fixed joints) the fingers branch off, or nothing
        below, stack = [], [hand]
        while stack:
            top = stack.pop()
            for joint in (j for j in joints if j.parent == top):
                if joint.type == "fixed":
                    stack.append(joint.child)
                else:
                    below.append(joint.name)
        assert len(below) != 1 and HAND_NAME.search(hand)
    floor, head = -robot.config.base_height, robot.link_pose(robot.rest_pose, robot.head)[2, 3]
    for wheel in wheels.group(1).split(", "):
        child = next(j.child for j in joints if j.name == wheel)
        assert wheel not in arm_joints
        assert robot.link_pose(robot.rest_pose, child)[2, 3] - floor < 0.1 * (head - floor)


def test_an_upper_body_whose_arms_hang_lowest_has_arms_not_legs(tmp_path: Path) -> None:
    """A limb ending on the floor is a leg, but not when it ends at a hand: an upper body on a stand
    (Alex) hangs its arms lower than anything else."""
    alex = robots_folder() / "alex_description/urdf/alex_nub_hands.urdf"
    assert run_cli(["actions", "init-robot", str(alex), "-o", str(tmp_path / "alex.yaml")]) == 0
    robot = load_robot(tmp_path / "alex.yaml")
    zero = np.zeros(len(robot.joints))
    heights = {link: robot.link_pose(zero, link)[2, 3] for link in robot.urdf.link_map}
    floor, head = min(heights.values()), heights[robot.head]
    assert robot.hands.keys() == {"left", "right"} and robot.heading_by == "waist"
    assert all(heights[hand] - floor < 0.1 * (head - floor) for hand in robot.hands.values())


def _collisions_where_the_visuals_are(urdf: Path) -> tuple[str, int]:
    """A URDF's text with each collision mesh placed as the link's visual of the same mesh is, and
    mesh paths absolute; and how many were placed elsewhere."""
    root = ET.fromstring(
        urdf.read_text().replace("package://example-robot-data/", f"file://{robots_folder().parent}/")
    )
    moved = 0
    for link in root.iter("link"):
        visuals = {
            mesh.get("filename"): visual.find("origin")
            for visual in link.findall("visual")
            if (mesh := visual.find("geometry/mesh")) is not None
        }
        for collision in link.findall("collision"):
            mesh, origin = collision.find("geometry/mesh"), collision.find("origin")
            seen = visuals.get(mesh.get("filename")) if mesh is not None else None
            if seen is None or origin is None:
                continue
            place = [
                np.array((o.get(k) or "0 0 0").split(), dtype=float)
                for o in (seen, origin)
                for k in ("xyz", "rpy")
            ]
            if not (np.allclose(place[0], place[2]) and np.allclose(place[1], place[3])):
                origin.attrib.update(xyz=seen.get("xyz") or "0 0 0", rpy=seen.get("rpy") or "0 0 0")
                moved += 1
    return ET.tostring(root, encoding="unicode"), moved


def test_a_head_that_cannot_stay_level_goes_with_the_torso(tmp_path: Path) -> None:
    """Alex turns its waist to raise its hand high for the big wave. A head held level against that
    turn (its gaze softened to nothing) presses its back into the torso, and every swing was left at
    the pose before; given up, the gaze lets the head go with the torso, and the hand waves.

    Alex's URDF places four collision meshes apart from their visuals: its upper arms' 0.0867 m low
    (the forearms then sink up to 10 cm into them once the elbows open past -1 rad, and no arm rises:
    the wave, the push and the yawn stay at rest) and its nubs 1.57 m aside (the rotation written as
    the offset). Here they are where the visuals are."""
    text, moved = _collisions_where_the_visuals_are(
        robots_folder() / "alex_description/urdf/alex_nub_hands.urdf"
    )
    assert moved == 4
    (tmp_path / "alex.urdf").write_text(text)
    config = tmp_path / "alex.yaml"
    assert run_cli(["actions", "init-robot", str(tmp_path / "alex.urdf"), "-o", str(config)]) == 0
    library = load_library(config)
    assert "do not resolve" not in config.read_text()
    assert unread(library) == []


def test_init_robot_names_collision_meshes_placed_apart_from_their_visuals(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Alex's URDF checks four meshes elsewhere than it draws them; init-robot says which, by how far;
    with them where the visuals are, it says nothing."""
    shipped = robots_folder() / "alex_description/urdf/alex_nub_hands.urdf"
    capsys.readouterr()
    assert run_cli(["actions", "init-robot", str(shipped), "-o", str(tmp_path / "alex.yaml")]) == 0
    note = next(line for line in capsys.readouterr().out.splitlines() if "collision meshes" in line)
    assert "4 links" in note and "LeftShoulderYawLink by 0.0867" in note and "rightNub by 1.57" in note
    text, _ = _collisions_where_the_visuals_are(shipped)
    (tmp_path / "fixed.urdf").write_text(text)
    assert (
        run_cli(["actions", "init-robot", str(tmp_path / "fixed.urdf"), "-o", str(tmp_path / "f.yaml")]) == 0
    )
    assert "collision meshes" not in capsys.readouterr().out


def test_the_joint_that_turns_an_arm_away_from_the_body_is_a_shoulders(tmp_path: Path) -> None:
    """A rest with an elbow bent (Centauro's, as undamped IK solved it) swings that hand out furthest
    by the elbow; but an elbow cannot move the upper arm above it out of the hips: the repair joints
    are shoulder joints."""
    urdf = robots_folder() / "centauro_description/urdf/centauro.urdf"
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "centauro.yaml")]) == 0
    robot = load_robot(tmp_path / "centauro.yaml")
    shoulders = {joint for hand in robot.hands.values() for joint in arm_chain(robot, hand)[:3]}
    assert len(robot.repair_joints) == 2 and set(robot.repair_joints) <= shoulders


@pytest.mark.parametrize(
    ("path", "message"),
    [
        ("ur_description/urdf/ur3.urdf", "not a URDF robot with links"),  # a <robot> xacro left empty
        ("z1_description/urdf/z1.urdf", "no arms found"),  # a lone arm: its highest link is no torso
        ("allegro_hand_description/urdf/allegro_left_hand.urdf", "no arms found"),  # a fingertip is highest
        ("human_description/robots/human.urdf", "not z up"),  # a y-up biomechanics model (ISB)
    ],
)
def test_what_is_not_a_robot_with_arms_is_refused_in_one_line(
    path: str, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    capsys.readouterr()
    assert (
        run_cli(["actions", "init-robot", str(robots_folder() / path), "-o", str(tmp_path / "r.yaml")]) == 1
    )
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and message in error[0] and not (tmp_path / "r.yaml").exists()


def test_a_robot_without_a_head_hangs_its_arms_from_its_highest_link(tmp_path: Path) -> None:
    """pinocchio's simple humanoid has no head: its arms hang from its torso, the highest link, which
    then stands for the head; its 13 motions read."""
    urdf = robots_folder() / "simple_humanoid_description/urdf/simple_humanoid.urdf"
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "humanoid.yaml")]) == 0
    library = load_library(tmp_path / "humanoid.yaml")
    robot = library.robot
    assert robot.head == "torso" and set(robot.hands.values()) == {"l_wrist", "r_wrist"}
    assert unread(library) == []


def test_meshes_sit_on_their_links_whichever_up_axis_their_files_name(configs: dict[str, Path]) -> None:
    """iCub's COLLADA meshes are made y-up, as their <up_axis> says; TIAGo's also say y-up but are
    made z-up, as RViz reads them. init-robot takes the reading with fewer links touching: iCub's
    thighs then hang down from its hips, left and right alike, and TIAGo's torso stands upright."""
    icub, tiago = load_robot(configs["icub"]), load_robot(configs["tiago"])
    assert icub.config.follow_up_axis and not tiago.config.follow_up_axis
    boxes = {link: corners for link, corners in icub.shape_corners(icub.rest_pose)}
    for side in ("l", "r"):
        hip = icub.link_pose(icub.rest_pose, f"{side}_upper_leg")[:3, 3]
        thigh = boxes[f"{side}_upper_leg"]
        assert thigh[:, 2].max() < hip[2] + 0.02 and thigh[:, 2].min() < hip[2] - 0.15
        assert np.linalg.norm((thigh.min(axis=0) + thigh.max(axis=0))[:2] / 2 - hip[:2]) < 0.05
    torso = next(
        corners for link, corners in tiago.shape_corners(tiago.rest_pose) if link == "torso_lift_link"
    )
    assert np.ptp(torso[:, 2]) > np.ptp(torso[:, 1])


@pytest.mark.parametrize("name", ROBOTS)
def test_the_head_is_where_its_shapes_are(configs: dict[str, Path], name: str) -> None:
    """Hands go to the face and a virtual screen in front of it: the head's centre is above the
    shoulders, though G1's head link sits at its waist."""
    robot = load_robot(configs[name])
    body = measure_body(robot)
    assert all(body.head[2] > shoulder[2] + 0.05 for shoulder in body.shoulders.values())
    screen = robot.link_pose(robot.rest_pose, robot.head) @ robot.screen_pose()
    assert np.linalg.norm(screen[:3, 3] - robot.head_centre()) < 0.35


def test_a_long_arm_mounted_low_hangs_above_the_floor(tmp_path: Path) -> None:
    """TIAGo Pro's arms reach below its base: its rest keeps the hands above the floor, so the floor
    stays under the wheels."""
    urdf = robots_folder() / "tiago_pro_description/robots/tiago_pro.urdf"
    assert run_cli(["actions", "init-robot", str(urdf), "-o", str(tmp_path / "tiago_pro.yaml")]) == 0
    robot = load_robot(tmp_path / "tiago_pro.yaml")
    zero = np.clip(np.zeros(len(robot.joints)), robot.lower, robot.upper)
    assert robot.lowest_point(robot.rest_pose) >= robot.lowest_point(zero) - 0.01
    assert abs(robot.config.base_height + robot.lowest_point(zero)) < 0.01
