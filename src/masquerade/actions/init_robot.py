"""`masquerade actions init-robot URDF`: a working robot config guessed from a URDF alone.

The guesses follow the URDF's tree and its geometry at the zero pose, with link names only as hints:

- the head: the deepest link named like a head (else the highest link);
- the torso: the first link above the head from which limbs of three or more moving joints branch;
  those limbs are the arms, each ending at the link after its last joint in series, continuous
  rolls included (where fingers branch off or the chain ends), or a fixed link below it named like
  a hand;
- the moved joints: the arms' joints (a continuous roll within half a turn either way), the head's
  and the torso's revolute joints with limits (prismatic lifts, wheels, fingers and legs are held);
- the heading: a torso joint turning about the vertical (waist), else the mobile base when the URDF
  has wheels (joints turning without limits about a horizontal axis, near the floor as a leg's
  end), else a head joint turning about the vertical, else the base;
- acceleration and jerk limits from the velocity limits (the URDF has none), the rest pose solved by
  IK with the hands hanging beside the body, link pairs that touch whatever the joints do (as
  MoveIt's setup assistant finds them: in 95 % of random poses), within one arm at the zero pose
  (shapes drawn flush at a joint) or already at rest allowed, the arm joint that turns each arm
  sideways as its collision repair, the camera at the head.
"""

from __future__ import annotations

import itertools
import math
import os
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from masquerade.actions.robot import VERTICAL, RobotModel
from masquerade.actions.robot_config import Heading, JointLimits, RobotConfig
from masquerade.actions.urdf import CONTINUOUS_TURN, check_urdf, origin_pose
from masquerade.actions.urdf_tree import UrdfJoint, UrdfTree, misplaced_collision_meshes, zero_pose_geometry
from masquerade.io import InputError
from masquerade.perception.config import CameraConfig

ACCELERATION_PER_VELOCITY = 4.0  # 1/s: full speed in a quarter second
JERK_PER_VELOCITY = 40.0  # 1/s²
BASE_LIMITS = JointLimits(max_velocity=1.0, max_acceleration=2.0, max_jerk=10.0)  # rad/s…: a slow turn
DEFAULT_VELOCITY = 1.0  # rad/s when the URDF gives none
PLAUSIBLE_VELOCITY = 50.0  # rad/s: faster than any arm motor: a placeholder (iCub's URDF says 100)
MIN_LIMB_JOINTS = 3
LEG_SHARE = 0.1  # of the height from the lowest link to the head: a limb ending below it stands on the floor
HEAD = re.compile(r"head", re.IGNORECASE)
HAND = re.compile(r"hand|palm|gripper|grasp", re.IGNORECASE)
SENSOR = re.compile(r"camera|optical|imu|lidar|laser|depth|aruco|marker", re.IGNORECASE)
"""A frame named like a sensor is neither hand nor head, even where a gripper or a head carries it
(Stretch 4's `gripper_camera_link`)."""
NECK = re.compile(r"neck", re.IGNORECASE)
IN_THE_HEAD = re.compile(rf"eye|jaw|mouth|brow|{SENSOR.pattern}", re.IGNORECASE)
ARM = re.compile(r"arm|shoulder|elbow|wrist", re.IGNORECASE)
PLAUSIBLE_HEIGHT = (0.1, 3.0)  # m from the lowest link to the head: a robot's, in metres
ARM_SHARE = 0.15  # of the height from the lowest link to the head: the shortest arm (longer than a finger)
LEFT_OF_FRONT = {round(math.pi, 6): "at -y", math.pi / 2: "at -x", -math.pi / 2: "at +x"}  # by `front`
LEFT = re.compile(r"(^|[^a-z])(l|left)([^a-z]|$)|left", re.IGNORECASE)
RIGHT = re.compile(r"(^|[^a-z])(r|right)([^a-z]|$)|right", re.IGNORECASE)
FOREARM_SHARE = 0.25  # of the arm: an end link whose mass centre lies this far past its origin is a forearm
FLOOR_TOLERANCE = 0.01  # m a hanging hand may reach below the lowest point of the zero pose
# hands hanging at rest (forward, across, up; see actions.gestures), tried until they clear the body
HANGING = (
    (0.1, 1.2, -0.85),
    (0.15, 1.5, -0.8),
    (0.3, 1.3, -0.75),
    (0.3, 1.8, -0.7),
    (0.4, 1.3, -0.55),
    (0.5, 1.3, -0.4),
)
SCREEN = re.compile(r"screen|display", re.IGNORECASE)
# MoveIt's setup assistant rule (its min_collision_fraction): a pair touching in this share of random
# poses touches by construction (a wrist's shapes inside the forearm's) and is never checked
ALWAYS_TOUCHING_SHARE = 0.95
ALWAYS_TOUCHING_SAMPLES = 200


@dataclass
class Guess:
    """A config and what the user should check."""

    config: RobotConfig
    notes: list[str] = field(default_factory=list)


def guess_config(urdf: Path, output: Path) -> Guess:
    """The robot config for a URDF, to be written at `output` (its `urdf` is relative to it)."""
    try:
        root = ET.parse(urdf).getroot()
    except (ET.ParseError, OSError) as error:
        raise InputError(f"{urdf}: not a URDF: {error}") from None
    try:
        check_urdf(root)  # before the tree reads the joints' axes
        tree = UrdfTree(root)
        if root.tag != "robot" or not tree.links:
            raise InputError(f"{urdf}: not a URDF robot with links (a <robot> with <link> elements)")
        positions, axes = zero_pose_geometry(urdf.read_text(), tree)
    except ValueError as error:  # a vector that is none, or pinocchio's "does not contain a valid URDF model"
        raise InputError(f"{urdf}: not a valid URDF: {error}") from None
    notes: list[str] = []
    misplaced = misplaced_collision_meshes(root)
    if misplaced:
        links = ", ".join(f"{link} by {apart:.3g}" for link, apart in list(misplaced.items())[:6])
        notes.append(
            f"collision meshes: {len(misplaced)} links check a mesh they draw somewhere else ({links}; m, or "
            "rad where only the turn differs): a slip in the URDF puts contacts where the parts are not; "
            "fix their <collision><origin>"
        )

    # a head, else the end of a neck (JVRC-1's links are NECK_Y_S, NECK_R_S, NECK_P_S); not a part
    # the head carries (InMoov's i01.head.eyeRight_link turns on joints of its own below the skull)
    heads = [link for link in tree.links if HEAD.search(link) and not IN_THE_HEAD.search(link)] or [
        link for link in tree.links if NECK.search(link)
    ]
    if heads:
        head = max(heads, key=lambda link: (tree.moving_depth(link), -len(tree.path_up(link))))
        if not HEAD.search(head):  # a neck: the head is where its joints end
            while len(below := [joint for joint in tree.first_moving(head) if joint.moving]) == 1:
                head = below[0].child
            notes.append(f"head: no link is named like a head; took the end of the neck, {head}")
    else:
        head = max(positions, key=lambda link: positions[link][2])
        notes.append(f"head: no link is named like a head; took the highest, {head}")
    above_head = tree.path_up(head)
    # a limb ending on the floor (its end or a link fixed to it, such as a foot, in the lowest tenth of
    # the height up to the head, at the zero pose) is a leg: a quadruped has no arms to gesture with.
    # Not when it ends at a hand or is named as an arm: an upper body on a stand hangs its arms lowest
    # (NEXTAGE's LARM_JOINT0 to 5)
    floor = min(float(position[2]) for position in positions.values())
    height = float(positions[head][2]) - floor
    ground = floor + LEG_SHARE * height
    if not PLAUSIBLE_HEIGHT[0] <= height <= PLAUSIBLE_HEIGHT[1]:
        notes.append(
            f"size: the head is {height:.3g} m above the lowest link; URDF lengths are metres: check the "
            "file's scale (InMoov's export stands 15.6 m tall)"
        )

    def leg(chain: list[UrdfJoint]) -> bool:
        ends = [chain[-1].child, *tree.fixed_below(chain[-1].child)]
        named_arm = any(ARM.search(name) for joint in chain for name in (joint.name, joint.child))
        return (
            min(float(positions[end][2]) for end in ends) <= ground
            and not any(map(HAND.search, ends))
            and not named_arm
        )

    def long(chain: list[UrdfJoint]) -> bool:
        """Long enough for an arm, not a hand's finger."""
        reach = np.linalg.norm(positions[chain[-1].child] - positions[chain[0].child])
        return bool(reach >= ARM_SHARE * height)

    torso, limbs = None, []
    candidates = [joint.parent for joint in above_head]
    fixed = len(list(itertools.takewhile(lambda joint: joint.kind == "fixed", above_head)))
    if not heads:
        # a robot with no head (none named, the highest link taken) hangs both arms from that link,
        # one fixed to it, or one below the few joints it is on (Movo's pan and tilt, its highest link
        # a camera); the highest link of a lone arm or of a hand's fingers is on a limb, a limb's
        # joints or more up from where the others branch
        passed = np.cumsum([joint.moving for joint in above_head])  # moving joints up to each candidate
        candidates = [
            head,
            *(link for link, n in zip(candidates, passed, strict=True) if n < MIN_LIMB_JOINTS),
        ]
    for depth, link in enumerate(candidates):
        starts = [j for j in tree.first_moving(link) if j.moving and j not in above_head]
        limbs = [c for c in map(tree.serial_chain, starts) if len(c) >= MIN_LIMB_JOINTS and not leg(c)]
        if not heads and depth > fixed:
            limbs = [c for c in limbs if long(c)]
        if len(limbs) >= (1 if heads else 2):
            torso = link
            break
    if torso is None:
        raise InputError(
            f"{urdf}: no arms found (limbs of {MIN_LIMB_JOINTS}+ joints in series near the head, "
            "not ending on the floor)"
        )
    hands: dict[str, str] = {}
    reaches: dict[str, float] = {}  # shoulder to hand link, at the zero pose
    arm_joints: list[str] = []
    arm_roots: list[str] = []  # each arm's first joint
    rolls: list[str] = []  # continuous arm joints: moved within CONTINUOUS_TURN either way
    front = _front(limbs, positions, head)
    if front:
        notes.append(
            f"front: the arms named left lie {LEFT_OF_FRONT[front]} of the base frame, not at +y (REP-103): "
            f"the body's front is taken {math.degrees(front):+.0f}° from x (front: {front:g})"
        )
        c, s = math.cos(front), math.sin(front)
        positions = {
            link: np.array([c * p[0] + s * p[1], c * p[1] - s * p[0], p[2]]) for link, p in positions.items()
        }
    midline = float(positions[head][1])

    def centre(chain: list[UrdfJoint]) -> np.ndarray:
        return _centre(chain, positions)

    def lateral(chain: list[UrdfJoint]) -> float:
        """How far the arm lies to the left of the midline: its links' mean, since a shoulder girdle's
        first joint can sit on the midline (both of ARMAR-4's arms start at the spine)."""
        return float(centre(chain)[1]) - midline

    def outward(chain: list[UrdfJoint]) -> tuple[float, float]:
        """The two arms are the outermost limbs where they start, or, starting on the midline, where they lie."""
        return -abs(float(positions[chain[0].child][1]) - midline), -abs(lateral(chain))

    arms = sorted(limbs, key=outward)[:2]
    if len(arms) == 2:  # REP-103 has z up: two arms lie side by side in y, not one above the other
        apart = np.subtract(*map(centre, arms))
        if abs(apart[2]) > abs(apart[1]):
            raise InputError(
                f"{urdf}: the arms ({arms[0][0].name}, {arms[1][0].name}) lie one above the other at the "
                "zero pose: the model is not z up (REP-103), as a y-up biomechanics model is; turn it z up"
            )
    for chain in arms:
        end = chain[-1].child
        hand = next(
            (link for link in tree.fixed_below(end) if HAND.search(link) and not SENSOR.search(link)), end
        )
        side = "left" if lateral(chain) > 0 else "right"
        if side in hands:  # two arms on one side of the head: the farther out keeps the side
            continue
        hands[side] = hand
        reaches[side] = float(np.linalg.norm(positions[hand] - positions[chain[0].child]))
        arm_joints += [j.name for j in chain]
        arm_roots.append(chain[0].name)
        rolls += [j.name for j in chain if j.kind == "continuous"]
    elements = {link.get("name"): link for link in root.findall("link")}
    hand_points = {
        side: point
        for side, hand in hands.items()
        if not HAND.search(hand) and not tree.children.get(hand)
        if (point := _forearm_hand(elements[hand], reaches[side])) is not None
    }
    if hand_points:
        forearms = ", ".join(hands[side] for side in hand_points)
        notes.append(
            f"hand_points: the arms end in a forearm link ({forearms}), its mass centre far past its origin "
            "at the elbow: the hand is taken at twice the mass centre, the far end of a uniform rod; check it"
        )
    below_torso = {j.name for j in tree.path_up(torso)}
    head_joints = [j.name for j in reversed(tree.path_up(head)) if j.moving and j.name not in below_torso]
    torso_joints = [j for j in reversed(tree.path_up(torso)) if j.moving]  # root first
    held_lifts = [j.name for j in torso_joints if j.kind == "prismatic"]
    torso_names = [j.name for j in torso_joints if j.kind == "revolute"]
    if held_lifts:
        notes.append(f"joints held (prismatic lifts are slow and change the height): {', '.join(held_lifts)}")
    if rolls:
        notes.append(
            f"joints: continuous arm joints turn at most {math.degrees(CONTINUOUS_TURN):.0f}° either way from "
            f"zero, as the URDF gives them no limits: check the robot's cables allow it ({', '.join(rolls)})"
        )

    def vertical(names: list[str]) -> str | None:
        return next((n for n in names if abs(float(axes[n][2])) > VERTICAL), None)

    waist = vertical(torso_names)
    # wheels turn about a horizontal axis on the floor (where a leg ends): not an arm's wrist roll
    wheels = [
        j.name
        for j in tree.joints.values()
        if j.unlimited
        and abs(float(axes[j.name][2])) < 1 - VERTICAL
        and float(positions[j.child][2]) < ground
    ]
    head_yaw = vertical(head_joints)
    if waist is not None:
        heading = Heading(by="waist", joint=waist)
    elif wheels or head_yaw is None:
        heading = Heading(by="base", joint="base_yaw")
        why = f"it has wheels ({', '.join(wheels[:2])})" if wheels else "it has no waist or head yaw joint"
        notes.append(
            f"heading: the mobile base turns ({why}), as the virtual joint base_yaw; the ros2 driver sends it "
            "as a geometry_msgs/Twist on ros2.cmd_vel_topic: check the topic and the base's limits"
        )
    else:
        heading = Heading(by="head", joint=head_yaw)
        notes.append(f"heading: no waist yaw and no wheels: the head turns alone ({head_yaw})")
    notes.append(
        "ros2: the driver sends the moved joints as one JointTrajectory on ros2.trajectory_topic (one "
        "joint_trajectory_controller of exactly those joints): name each controller's in ros2.trajectory_topics; "
        "it starts from the sensor_msgs/JointState on ros2.joint_states_topic"
    )

    moved = [*torso_names, *head_joints, *arm_joints]
    limits: dict[str, JointLimits] = {}
    guessed_velocity = []
    for name in moved:
        velocity = tree.joints[name].velocity
        if not 0 < velocity <= PLAUSIBLE_VELOCITY:  # none, or a placeholder (iCub's 100 rad/s)
            guessed_velocity.append(name)
            velocity = DEFAULT_VELOCITY
        limits[name] = JointLimits(
            max_acceleration=round(ACCELERATION_PER_VELOCITY * velocity, 3),
            max_jerk=round(JERK_PER_VELOCITY * velocity, 3),
            max_velocity=DEFAULT_VELOCITY if name in guessed_velocity else None,
        )
    if heading.by == "base":
        limits[heading.joint] = BASE_LIMITS
    notes.append(
        f"joints: acceleration and jerk limits derived from the URDF's velocity limits "
        f"({ACCELERATION_PER_VELOCITY:g}× and {JERK_PER_VELOCITY:g}× per second): replace them by the robot's own"
    )
    if guessed_velocity:
        notes.append(
            f"joints: no velocity limit in the URDF (or above {PLAUSIBLE_VELOCITY:.3g} rad/s), "
            f"{DEFAULT_VELOCITY} rad/s assumed: {', '.join(guessed_velocity)}"
        )
    screen = next((link for link in tree.links if SCREEN.search(link)), None)
    if screen is None:
        notes.append("face_screen: none found; the viewer draws a virtual screen in front of the head")
    name = re.sub(r"[^A-Za-z0-9_\-]", "_", root.get("name") or urdf.stem) or "robot"
    relative = os.path.relpath(urdf.resolve(), output.resolve().parent)
    if relative.startswith(".."):  # not beside the config: where it is
        relative = str(urdf.resolve())
    config = RobotConfig(
        name=name,
        urdf=relative,
        heading=heading,
        head=head,
        torso=torso,
        face_screen=screen,
        hands=hands,
        hand_points=hand_points,
        front=front,
        joints=limits,
    )
    robot = RobotModel(config, output)
    counts = _touching_counts(robot)
    if robot.prepared.turned_up_axis:
        followed = RobotModel(config.model_copy(update={"follow_up_axis": True}), output)
        followed_counts = _touching_counts(followed)
        as_is, turned = _per_pose(counts), _per_pose(followed_counts)
        if turned < as_is:
            config, robot, counts = followed.config, followed, followed_counts
        notes.append(
            f"follow_up_axis: {robot.prepared.turned_up_axis} COLLADA meshes are not z up; their "
            f"<up_axis> {'followed' if config.follow_up_axis else 'ignored (as RViz does)'}, as then "
            f"{min(as_is, turned):.1f} link pairs touch in a random pose, not {max(as_is, turned):.1f} "
            "(meshes turned the wrong way stick out of the links)"
        )
    # pairs touching in nearly every random pose touch by construction
    inherent = sorted(p for p, n in counts.items() if n >= ALWAYS_TOUCHING_SHARE * ALWAYS_TOUCHING_SAMPLES)
    drawn = _touching_as_drawn(robot, arm_roots)
    robot = RobotModel(config.model_copy(update={"allowed_collisions": sorted({*inherent, *drawn})}), output)
    if robot.prepared.approximated_links:
        notes.append(
            f"meshes of {len(robot.prepared.approximated_links)} links do not resolve: collision shapes are "
            "approximated (cylinders along the links, a torso's box from its inertia); add package_dirs to use "
            "the real ones"
        )
    if robot.prepared.checked_as_drawn:
        notes.append(
            "collision: the URDF has no collision shapes: its visual shapes are checked instead; give the "
            "links <collision> shapes that cover the real robot"
        )
    rest, touching = _rest_pose(robot)
    repair = _repair_joints(robot, rest, arm_joints)
    rest = _clear_when_turned(robot, rest, repair)
    # the floor under the lowest shape at rest: the body frame's origin, as perception reads heights
    base_height = max(-robot.lowest_point(rest), 0.0)
    allowed = sorted({*inherent, *drawn, *touching})
    config = config.model_copy(update={"allowed_collisions": allowed, "base_height": round(base_height, 3)})
    robot = RobotModel(config, output)
    # in the body frame, as perception reads it: at the front of the head, where eyes or a camera are
    camera = robot.to_body(robot.head_centre()) + np.array([robot.head_radius(), 0.0, 0.0])
    config = config.model_copy(
        update={
            "rest_pose": {
                n: float(np.clip(round(float(v), 3), lo, hi))  # rounded, but inside the limits
                for n, v, lo, hi in zip(robot.joint_names, rest, robot.lower, robot.upper, strict=True)
                if abs(v) > 1e-3
            },
            "repair_joints": repair,
            "camera": CameraConfig(position=tuple(round(float(v), 3) for v in camera)),
        }
    )
    if round(base_height, 3) > 0:
        notes.append(
            f"base_height: the base is {base_height:.3f} m above the floor under the robot's lowest part "
            "at rest; check it"
        )
    notes.append(
        f"camera.position: guessed at the front of the head ({head}), in the body frame (x the body's "
        "front); put the body-tracking camera's real place"
    )
    notes.append("rest_pose: solved with the hands hanging beside the body; check it looks natural")
    if allowed:
        pairs = ", ".join(f"{a}-{b}" for a, b in allowed[:6])
        notes.append(
            f"allowed_collisions: {len(allowed)} link pairs are never checked ({len(inherent)} touch in "
            f"{ALWAYS_TOUCHING_SHARE:.0%} of random poses, {len(set(drawn) - set(inherent))} within an arm at the "
            f"zero pose, {len(set(touching) - set(inherent) - set(drawn))} at rest): {pairs}"
        )
    return Guess(config, notes)


def _forearm_hand(link: ET.Element, reach: float) -> tuple[float, float, float] | None:
    """Where the hand is on an arm's end link that is a forearm (its mass centre more than
    `FOREARM_SHARE` of the arm past its origin: Unitree H1's elbow link); None for a hand link."""
    inertial = link.find("inertial")
    if inertial is None:
        return None
    centre = origin_pose(inertial)[:3, 3]
    if np.linalg.norm(centre) <= FOREARM_SHARE * reach:
        return None
    x, y, z = (round(float(v), 4) for v in 2 * centre)
    return x, y, z


def _centre(chain: list[UrdfJoint], positions: dict[str, np.ndarray]) -> np.ndarray:
    """Where a limb lies: the mean of its links' places."""
    return np.mean([positions[joint.child] for joint in chain], axis=0)


def _front(limbs: list[list[UrdfJoint]], positions: dict[str, np.ndarray], head: str) -> float:
    """The yaw of the body's front in the base frame: 0 (REP-103, the left arm at +y) unless the limbs
    named left and right lie across another axis (iCub's left arm is at -y: its base frame faces
    backwards, front π; pib's is at +x, front -π/2), to the nearest quarter turn, as URDF frames are.
    A lone named arm tells only whether the frame faces backwards."""
    named: dict[str, list[np.ndarray]] = {}
    for chain in limbs:
        side = _side_in_name(chain[0].name)
        if side is not None:
            named.setdefault(side, []).append(_centre(chain, positions))
    if set(named) != {"left", "right"}:  # backwards when every named arm lies on the other side in y
        wrong = [
            (side == "left") != (centre[1] > positions[head][1]) for side in named for centre in named[side]
        ]
        return round(math.pi, 6) if wrong and all(wrong) else 0.0
    across = np.mean(named["left"], axis=0) - np.mean(named["right"], axis=0)
    quarters = round(math.atan2(float(across[1]), float(across[0])) / (math.pi / 2)) % 4  # the left arm's way
    return (-math.pi / 2, 0.0, math.pi / 2, round(math.pi, 6))[quarters]


def _side_in_name(name: str) -> str | None:
    for side, pattern in (("left", LEFT), ("right", RIGHT)):
        if pattern.search(name):
            return side
    return None


def _touching_counts(robot: RobotModel) -> dict[tuple[str, str], int]:
    """How many of ALWAYS_TOUCHING_SAMPLES random poses inside the joint limits (seeded) each link
    pair touches in."""
    rng = np.random.default_rng(0)
    counts: dict[tuple[str, str], int] = {}
    for _ in range(ALWAYS_TOUCHING_SAMPLES):
        q = rng.uniform(robot.lower, robot.upper)
        for pair in {(min(a, b), max(a, b)) for a, b, _ in robot.collisions(q)}:
            counts[pair] = counts.get(pair, 0) + 1
    return counts


def _per_pose(counts: dict[tuple[str, str], int]) -> float:
    """How many link pairs touch in a random pose, on average."""
    return sum(counts.values()) / ALWAYS_TOUCHING_SAMPLES


def _touching_as_drawn(robot: RobotModel, arm_roots: list[str]) -> list[tuple[str, str]]:
    """Link pairs of one arm touching at the zero pose, the arm as its URDF draws it: shapes that
    meet at a joint by construction. Baxter's upper arm and forearm cylinders lie flush at its
    elbow: checked, they had kept its elbows bent, so no arm stretched up or folded. Pairs of two
    limbs (a hand on a thigh at the zero pose) stay checked."""
    q = np.clip(np.zeros(len(robot.joints)), robot.lower, robot.upper)
    arms = [robot.links_below(root) for root in arm_roots]
    return sorted(
        {(min(a, b), max(a, b)) for a, b, _ in robot.collisions(q) if any({a, b} <= arm for arm in arms)}
    )


def _rest_pose(robot: RobotModel) -> tuple[np.ndarray, list[tuple[str, str]]]:
    """Hands hanging beside the body, by IK, spread out further until they clear the body (hips,
    a mobile base); the link pairs that still touch there. Where every try touches, the one with
    the fewest contacts above the floor: hands through the floor are no rest at all (Movo's, whose
    head touched its column in each try once turned, had hung 29 cm through it)."""
    from masquerade.actions.gesture_ik import LIMIT_MARGINS, GestureSolver
    from masquerade.actions.gestures import Hand

    solver = GestureSolver(robot, restarts=0)  # the arms hang from straight down, not any way that reaches
    # off the limits: a motion leaving the rest pose would overshoot a limit it starts at
    margin, share = LIMIT_MARGINS[0]
    room = np.minimum(margin, (robot.upper - robot.lower) * share)
    floor = robot.lowest_point(np.clip(np.zeros(len(robot.joints)), robot.lower, robot.upper))
    found: list[tuple[bool, float, np.ndarray, list[tuple[str, str]]]] = []
    for forward, across, up in HANGING:
        hanging = Hand(forward, across, up)
        upright = {"main": hanging, "other": hanging, "gaze": (0.0, 0.0), "lean": 0.0}
        notes: list[tuple[str, str]] = []
        rest = solver.full(solver.solve_clear(upright, solver.rest_q, elbows=("out",), notes=notes)[0])
        rest = np.clip(np.round(rest, 3), robot.lower + room, robot.upper - room)
        if any(kind == "keyframe_held" for kind, _ in notes):
            # not hanging: the arms kept the zero pose (NAO's point forward), clear but no rest
            found.append((True, math.inf, rest, []))
            continue
        touching = sorted({(min(a, b), max(a, b)) for a, b, _ in robot.collisions(rest)})
        if not touching and robot.lowest_point(rest) < floor - FLOOR_TOLERANCE:
            touching = [("floor", "")]  # a long arm mounted low: the hands would hang through the floor
        turned = [] if touching else _turned_collisions(robot, rest)
        if turned:  # clear at rest but not once turned toward a person: spread further
            touching = [("turned", "")] * len(turned)
        found.append((("floor", "") in touching, len(touching), rest, touching))
        if not touching:
            break
    *_, rest, touching = min(found, key=lambda f: f[:2])
    return rest, sorted({(min(a, b), max(a, b)) for a, b, _ in robot.collisions(rest)})


def _clear_when_turned(robot: RobotModel, rest: np.ndarray, repair: dict[str, int]) -> np.ndarray:
    """The rest pose with each arm turned out (by its repair joint) until it clears the body in every
    heading variant: an arm that would swing into the hips once the waist turns is held a bit out."""
    from masquerade.actions.library import REPAIR_LIFTS

    for joint, sign in repair.items():
        links = robot.links_below(joint)
        column = robot.joint_names.index(joint)
        for lift in (0.0, *REPAIR_LIFTS):
            q = rest.copy()
            q[column] = np.clip(rest[column] + sign * lift, robot.lower[column], robot.upper[column])
            if not any(a in links or b in links for a, b, _ in _turned_collisions(robot, q)):
                rest = q
                break
    return rest


def _turned_collisions(robot: RobotModel, rest: np.ndarray) -> list[tuple[str, str, float]]:
    """Collisions of the rest pose turned by the heading joint to each heading variant."""
    from masquerade.actions.library import YAW_OFFSETS

    found = []
    column = robot.heading_index
    for offset in YAW_OFFSETS:
        q = rest.copy()
        q[column] = np.clip(q[column] + offset, robot.lower[column], robot.upper[column])
        found += robot.collisions(q)
    return found


def _repair_joints(robot: RobotModel, rest: np.ndarray, arm_joints: list[str]) -> dict[str, int]:
    """For each hand, the shoulder joint that moves it farthest sideways, and the sign that moves it
    out. A shoulder's: an elbow can swing a bent forearm's hand out too, but not the upper arm above
    it (Centauro's right elbow had been chosen, and its upper arm stayed in its hips)."""
    from masquerade.actions.gestures import measure_body, shoulder_to_elbow

    body = measure_body(robot)
    repair: dict[str, int] = {}
    for side, hand in robot.hands.items():
        outward = 1.0 if side == "left" else -1.0
        start = robot.to_body(robot.link_pose(rest, hand)[:3, 3])  # the body's left is +y
        best: tuple[float, str, int] | None = None
        for name in shoulder_to_elbow(robot, hand)[:-1]:
            if name not in arm_joints:
                continue
            column = robot.joint_names.index(name)
            for sign in (1, -1):
                q = rest.copy()
                q[column] = np.clip(q[column] + sign * 0.2, robot.lower[column], robot.upper[column])
                gain = outward * float(robot.to_body(robot.link_pose(q, hand)[:3, 3])[1] - start[1])
                if best is None or gain > best[0]:
                    best = (gain, name, sign)
        if best is not None and best[0] > 0.01 * body.arm_length:
            repair[best[1]] = best[2]
    return repair


def config_yaml(guess: Guess) -> str:
    """The config file, with what was guessed as comments on top."""
    lines = ["# Written by `masquerade actions init-robot`; what to check:"]
    lines += [f"# - {note}" for note in guess.notes]
    data: dict[str, Any] = guess.config.model_dump(mode="json", exclude_none=True)
    data["joints"] = {
        name: {k: v for k, v in limits.items() if v is not None} for name, limits in data["joints"].items()
    }
    return "\n".join(lines) + "\n" + yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=110)
