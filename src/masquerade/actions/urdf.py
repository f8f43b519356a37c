"""The URDF the action library works on, derived from the robot's own file.

A robot's URDF names meshes by `package://NAME/...` paths that only a ROS workspace resolves, moves
joints the library never touches (wheels, fingers, legs) and may lack what the library needs (a
joint turning the mobile base, a screen for the face). `prepared_urdf` rewrites it once, as text
that pinocchio, yourdfpy and the viewer all read the same way:

- mesh paths made absolute: `package://NAME/rest` is looked up in the given package folders, in
  `ROS_PACKAGE_PATH` and `AMENT_PREFIX_PATH` (as ROS does) and in the URDF's own ancestors named NAME
  (a URDF inside its package, the common case); relative paths against the URDF's folder;
- (`follow_up_axis`) a COLLADA mesh whose `<up_axis>` is Y_UP or X_UP turned to z up in its
  `<origin>`, as the COLLADA specification says (RViz and MoveIt ignore the tag, and so do the mesh
  loaders here, coal's and trimesh's, unless told);
- a URDF with no collision shape checked by its visual shapes;
- a mesh that resolves nowhere replaced by a cylinder along the link (towards its child joints), its
  inertia's box (a torso) or a box at its origin, and reported, so a URDF without its meshes still
  loads and is collision-checked;
- a visual of no size left out (trimesh divides by its size), an unnamed material named (urdfdom
  refuses the visual) and a `<capsule>` made a cylinder and two spheres (urdfdom knows no capsule);
- joints the robot config does not move frozen as fixed joints at their held position (a floating
  or planar base joint at its origin);
- a virtual revolute `base_yaw` joint under the root link when the heading turns the mobile base;
- (`with_screen`) a `face_screen` link, a thin box in front of the head, for a robot without a screen.
"""

from __future__ import annotations

import copy
import math
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

APPROXIMATE_RADIUS = (0.02, 0.05)  # m: a missing mesh becomes a cylinder this thick, by link length
CONTINUOUS_TURN = math.pi  # rad either way from zero: how far a moved continuous joint may turn
MOVING_TYPES = ("revolute", "prismatic", "continuous")
# joint types frozen unless moved: a floating or planar joint (a base left free for a simulator) too,
# where its origin puts it; pinocchio would otherwise add its 7 or 4 numbers to every pose
FROZEN_TYPES = (*MOVING_TYPES, "floating", "planar")
AT_ONE_PLACE = 0.005  # m: a link whose child joints are this near its own joint is only between them
# kg: no part of a robot weighs this little; a link given such a mass (qibullet's NAO and Romeo
# fingers, 2 mg each; TIAGo's antennas, 1 mg) is a frame or a placeholder, left unmodelled
PLACEHOLDER_MASS = 1e-5
# the shapes' size attributes (a mesh's scale may be negative: a mirrored mesh)
SIZES = {"box": ("size",), "cylinder": ("radius", "length"), "sphere": ("radius",)}
VIRTUAL_SCREEN = (0.01, 0.16, 0.12)  # m: depth, width, height of the face screen drawn at the head
VIRTUAL_SCREEN_LINK = "face_screen"
# COLLADA's axis conventions turned to Z_UP (right +x, up +z, in -y), as columns: file axes → z-up axes
UP_AXIS_TO_Z = {
    "Y_UP": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]),
    "X_UP": np.array([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0], [1.0, 0.0, 0.0]]),
}
UP_AXIS = re.compile(rb"<up_axis>\s*([XYZ]_UP)\s*</up_axis>")


@dataclass(frozen=True)
class PreparedUrdf:
    """The rewritten URDF text and what was changed to make it."""

    text: str
    approximated_links: tuple[str, ...]  # links whose meshes did not resolve
    turned_up_axis: int  # COLLADA meshes not z up (turned when asked to follow their <up_axis>)
    changed: bool  # False: the original file says the same
    checked_as_drawn: bool  # the URDF has no collision shapes: its visual ones are checked


def package_roots(extra: Iterable[Path] = ()) -> list[Path]:
    """Folders that may hold ROS packages: the given ones, then ROS_PACKAGE_PATH and AMENT_PREFIX_PATH."""
    roots = [Path(p) for p in extra]
    roots += [Path(p) for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    roots += [Path(p) / "share" for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    return roots


def resolve_mesh(filename: str, urdf_dir: Path, roots: Iterable[Path]) -> Path | None:
    """The file a URDF mesh reference names, or None when it is nowhere to be found."""
    if filename.startswith("file://"):
        filename = filename[len("file://") :]
    if not filename.startswith("package://"):
        path = urdf_dir / filename
        return path.resolve() if path.is_file() else None
    package, _, rest = filename[len("package://") :].lstrip("/").partition("/")
    candidates = [root / package / rest for root in roots] + [
        root / rest for root in roots if root.name == package
    ]
    candidates += [parent / rest for parent in urdf_dir.resolve().parents if parent.name == package]
    return next((path.resolve() for path in candidates if path.is_file()), None)


def collada_up_axis(path: Path) -> str:
    """A COLLADA file's `<up_axis>` (Y_UP when it has none, as the specification says); Z_UP for any
    other mesh format. The tag is in the asset header, at the top of the file."""
    if path.suffix.lower() != ".dae":
        return "Z_UP"
    with path.open("rb") as file:
        found = UP_AXIS.search(file.read(8192))
    return found.group(1).decode() if found else "Y_UP"


def vector(text: str | None, default: float = 0.0) -> np.ndarray:
    if not text:
        return np.full(3, default)
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        values = []
    if len(values) != 3:  # urdfdom refuses them too ("1.57, 0 0": ARMAR-6's)
        raise ValueError(f'"{text}" is not three numbers separated by spaces')
    return np.array(values)


def _rotation(rpy: np.ndarray) -> np.ndarray:
    """URDF's fixed-axis roll, pitch, yaw as a rotation matrix."""
    (cr, cp, cy), (sr, sp, sy) = np.cos(rpy), np.sin(rpy)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _rpy(rotation: np.ndarray) -> np.ndarray:
    pitch = math.asin(max(-1.0, min(1.0, -rotation[2, 0])))
    return np.array(
        [math.atan2(rotation[2, 1], rotation[2, 2]), pitch, math.atan2(rotation[1, 0], rotation[0, 0])]
    )


def origin_pose(element: ET.Element) -> np.ndarray:
    """The 4×4 pose of an element's <origin> (identity when it has none)."""
    origin = element.find("origin")
    pose = np.eye(4)
    if origin is not None:
        pose[:3, :3] = _rotation(vector(origin.get("rpy")))
        pose[:3, 3] = vector(origin.get("xyz"))
    return pose


def _set_origin(element: ET.Element, pose: np.ndarray) -> None:
    origin = element.find("origin")
    if origin is None:
        origin = ET.SubElement(element, "origin")
    origin.set("xyz", " ".join(f"{v:.9g}" for v in pose[:3, 3]))
    origin.set("rpy", " ".join(f"{v:.9g}" for v in _rpy(pose[:3, :3])))


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _bound_turn(joint: ET.Element) -> None:
    """A continuous joint the robot moves, as a revolute one turning `CONTINUOUS_TURN` either way from
    zero: the trajectories, the limit checks and pinocchio's one-number joint need bounds (an
    unbounded joint is two numbers in pinocchio, its angle's cosine and sine)."""
    joint.set("type", "revolute")
    limit = joint.find("limit")
    if limit is None:
        limit = ET.SubElement(joint, "limit", effort="0", velocity="0")
    limit.set("lower", f"{-CONTINUOUS_TURN:.9g}")
    limit.set("upper", f"{CONTINUOUS_TURN:.9g}")


def _sizeless(element: ET.Element) -> bool:
    """Whether a shape has no size: a radius of 0 (ARMAR-4's placeholder spheres) or a box of none. As
    a visual it shows nothing, and trimesh divides by its size to draw it; as a collision shape it
    stays, so that the link still counts as shaped where adjacency is decided."""
    geometry = element.find("geometry")
    for shape in geometry if geometry is not None else []:
        if shape.tag == "box":
            return not vector(shape.get("size"), 0.0).any()
        if shape.tag in ("sphere", "cylinder", "capsule"):
            return not float(shape.get("radius", 0) or 0)
    return False


def _capsule_in_parts(link: ET.Element, element: ET.Element, capsule: ET.Element) -> None:
    """A `<capsule>` (RB-Y1's collision shapes, as Drake and MuJoCo read them; urdfdom refuses the
    tag) as the same shape in URDF's own: its cylinder, and a sphere at each end along its z."""
    radius, length = capsule.get("radius", "0"), float(capsule.get("length", "0"))
    geometry = element.find("geometry")
    assert geometry is not None
    pose = origin_pose(element)
    for end in (-0.5, 0.5):
        cap = copy.deepcopy(element)
        shape = cap.find("geometry")
        assert shape is not None
        shape.clear()
        ET.SubElement(shape, "sphere", radius=radius)
        shift = np.eye(4)
        shift[2, 3] = end * length
        _set_origin(cap, pose @ shift)
        link.append(cap)
    geometry.remove(capsule)
    ET.SubElement(geometry, "cylinder", radius=radius, length=f"{length:.9g}")


def _freeze(joint: ET.Element, position: float) -> None:
    """Turn a moving joint into a fixed one at `position`."""
    pose = origin_pose(joint)
    axis_element = joint.find("axis")
    axis = vector(axis_element.get("xyz") if axis_element is not None else None, 0.0)
    if not axis.any():
        axis = np.array([1.0, 0.0, 0.0])  # URDF's default axis
    motion = np.eye(4)
    if joint.get("type") == "prismatic":
        motion[:3, 3] = axis / np.linalg.norm(axis) * position
    else:
        motion[:3, :3] = _axis_angle(axis, position)
    _set_origin(joint, pose @ motion)
    joint.set("type", "fixed")
    for tag in ("axis", "limit", "mimic", "dynamics", "safety_controller", "calibration"):
        for child in joint.findall(tag):
            joint.remove(child)


def _approximate(link: ET.Element, element: ET.Element, children: list[tuple[np.ndarray, bool]]) -> None:
    """Replace a missing mesh by a shape along the link, or by none.

    A link between two joints at one place (an elbow's yaw and roll) gets no shape: links on either
    side are then adjacent, as MoveIt connects them, and not flagged touching wherever the arm bends.
    Nor does a link of a placeholder's mass: NAO's fingers, 1.4 cm long, became 4 cm boxes that held
    its hands off its face and chest (its hand's own box covers them).
    A link that branches (a torso carrying a head and arms) gets the box of its inertia, as MuJoCo
    draws it, when that is physical and at most twice the link's reach: a cylinder to one child
    would leave the rest of the chest empty. Any other becomes a cylinder towards its farthest child
    joint, or a small box at its origin.
    """
    far = max((offset for offset, _ in children), key=np.linalg.norm, default=np.zeros(3))
    length = float(np.linalg.norm(far))
    radius = min(max(0.12 * length, APPROXIMATE_RADIUS[0]), APPROXIMATE_RADIUS[1])
    moving = sum(moves for _, moves in children)
    if (moving and length <= AT_ONE_PLACE) or 0 < _mass(link) <= PLACEHOLDER_MASS:
        link.remove(element)
        return
    geometry = element.find("geometry")
    assert geometry is not None
    for child in list(geometry):
        geometry.remove(child)
    box = _inertia_box(link) if moving >= 2 else None
    pose = np.eye(4)
    if box is not None and max(box[0]) <= 2 * length:
        size, pose = box
        ET.SubElement(geometry, "box", size=" ".join(f"{v:.4g}" for v in size))
    elif length > 2 * radius:
        # a cylinder's axis is its local z: turn z onto the segment, centred on it
        z = far / length
        helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        pose[:3, :3] = np.column_stack([x, np.cross(z, x), z])
        pose[:3, 3] = far / 2
        # shortened by a radius at each end so that it does not reach into the next link
        ET.SubElement(geometry, "cylinder", radius=f"{radius:.4g}", length=f"{length - 2 * radius:.4g}")
    else:
        ET.SubElement(geometry, "box", size=" ".join([f"{2 * radius:.4g}"] * 3))
    _set_origin(element, pose)


def _joint_ends(joints: list[ET.Element]) -> list[tuple[ET.Element, str, str]]:
    """Each joint with its parent and child links, of the joints that name both."""
    ends = []
    for joint in joints:
        parent, child = joint.find("parent"), joint.find("child")
        if parent is not None and child is not None:
            ends.append((joint, parent.get("link", ""), child.get("link", "")))
    return ends


def _child_joints(joints: list[ET.Element]) -> dict[str, list[tuple[np.ndarray, bool]]]:
    """Each link's child joints: their places, and whether the robot moves beyond them (the joint
    turns, or one further down does: Movo's arms hang from its column by fixed mounting plates, and
    the column carrying them is a torso, not a rod to its head)."""
    ends = _joint_ends(joints)
    parent_of = {below: above for _, above, below in ends}
    beyond: set[str] = set()  # the links a moving joint hangs below, walked up from each
    for joint, above, _ in ends:
        link = above if joint.get("type") in MOVING_TYPES else None
        while link is not None and link not in beyond:
            beyond.add(link)
            link = parent_of.get(link)
    found: dict[str, list[tuple[np.ndarray, bool]]] = {}
    for joint, above, below in ends:
        moves = joint.get("type") in MOVING_TYPES or below in beyond
        found.setdefault(above, []).append((origin_pose(joint)[:3, 3], moves))
    return found


def _mass(link: ET.Element) -> float:
    """The link's mass in kg, 0 when the URDF gives none (or none that reads)."""
    mass = link.find("inertial/mass")
    try:
        return float(mass.get("value", 0)) if mass is not None else 0.0
    except ValueError:
        return 0.0


def _inertia_box(link: ET.Element) -> tuple[np.ndarray, np.ndarray] | None:
    """The uniform box with the link's mass and inertia (size, pose in the link), or None when the
    inertial is missing or not physical (principal moments breaking the triangle inequality)."""
    inertial = link.find("inertial")
    if inertial is None:
        return None
    inertia, m = inertial.find("inertia"), _mass(link)
    if inertia is None:
        return None
    try:
        i = {key: float(inertia.get(key, 0)) for key in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    except ValueError:
        return None
    tensor = np.array(
        [[i["ixx"], i["ixy"], i["ixz"]], [i["ixy"], i["iyy"], i["iyz"]], [i["ixz"], i["iyz"], i["izz"]]]
    )
    moments, axes = np.linalg.eigh(tensor)
    squares = 6 * (moments.sum() - 2 * moments) / m if m > 0 else np.zeros(3)  # Ixx = m(b² + c²)/12
    if not (squares > 0).all():
        return None
    if np.linalg.det(axes) < 0:
        axes[:, 2] *= -1
    turn = np.eye(4)
    turn[:3, :3] = axes
    return np.sqrt(squares), origin_pose(inertial) @ turn


def check_urdf(root: ET.Element) -> None:
    """What urdfdom would refuse without saying why: a xacro file not yet expanded (its includes and
    macros read as missing links), a place, turn or axis that is not three numbers (the first
    such, named by its link or joint), and links that are no tree (pinocchio crashed on a link with
    two parents and never returned from a loop)."""
    for element in root.iter():
        namespace, _, tag = element.tag.rpartition("}")
        if "xacro" in namespace or any("${" in value or "$(" in value for value in element.attrib.values()):
            what = f"<xacro:{tag}>" if "xacro" in namespace else f"<{tag}> with ${{…}} or $(…)"
            raise ValueError(
                f"a xacro file, not yet expanded ({what}): expand it with xacro "
                "(`xacro FILE [name:=value …] > robot.urdf`) and give the URDF it writes"
            )
    for element in (*root.findall("link"), *root.findall("joint")):
        for inner in element.iter():
            for attribute in ("xyz", "rpy"):
                try:
                    vector(inner.get(attribute))
                except ValueError as error:
                    raise ValueError(
                        f'{element.tag} "{element.get("name")}", <{inner.tag} {attribute}>: {error}'
                    ) from None
            for attribute in SIZES.get(inner.tag, ()):
                if not _is_size(value := inner.get(attribute, "")):
                    raise ValueError(
                        f'{element.tag} "{element.get("name")}", <{inner.tag} {attribute}>: "{value}" is '
                        "no size (metres, finite, none negative)"
                    )
    for joint in root.findall("joint"):
        axis = joint.find("axis")
        if joint.get("type") in MOVING_TYPES and axis is not None and not vector(axis.get("xyz"), 1.0).any():
            raise ValueError(
                f'joint "{joint.get("name")}", <axis xyz>: "{axis.get("xyz")}" has no direction to '
                f"{'slide' if joint.get('type') == 'prismatic' else 'turn'} along"
            )
    _check_tree(root)


def _is_size(text: str) -> bool:
    """Whether an attribute is one or more finite lengths, none negative (urdfdom takes "nan")."""
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        return False
    return bool(values) and all(math.isfinite(v) and v >= 0 for v in values)


def _check_tree(root: ET.Element) -> None:
    """A ValueError naming the joint where the links stop forming a tree: a second parent, or a loop."""
    parent_of: dict[str, tuple[str, str]] = {}  # link: (its parent link, the joint between)
    for joint, parent, link in _joint_ends(root.findall("joint")):  # urdfdom names a missing end
        name = joint.get("name")
        if link in parent_of:
            raise ValueError(
                f'link "{link}" is the child of two joints, "{parent_of[link][1]}" and "{name}": '
                "the links of a URDF form a tree"
            )
        parent_of[link] = (parent, str(name))
    rooted: set[str] = set()  # links whose parents lead to a root
    for start in parent_of:
        link, seen = start, {start}
        while link in parent_of and link not in rooted:
            link, joint_name = parent_of[link]
            if link in seen:
                raise ValueError(
                    f'joint "{joint_name}" closes a loop through link "{link}": the links of a URDF form a tree'
                )
            seen.add(link)
        rooted |= seen


def prepared_urdf(
    text: str,
    urdf_dir: Path,
    moved: Iterable[str],
    held: Mapping[str, float],
    package_dirs: Iterable[Path] = (),
    base_yaw: str | None = None,
    follow_up_axis: bool = False,
) -> PreparedUrdf:
    """The URDF for the library (see the module docstring).

    `moved`: joints kept moving; every other revolute, prismatic or continuous joint is frozen at
    `held.get(name, 0)` (clipped to its limits). `base_yaw`: name of a virtual joint to add that
    turns the whole robot about z.
    """
    root = ET.fromstring(text)
    check_urdf(root)
    roots = package_roots(package_dirs)
    moved = set(moved)
    joints = root.findall("joint")
    child_joints = _child_joints(joints)
    approximated = []
    changed = False
    turned = 0
    # a URDF with no collision shapes at all (LuxAI's QTrobot) would pass every check: its visual
    # shapes are checked instead
    checked_as_drawn = False
    for link in root.findall("link") if root.find("link/collision") is None else []:
        for visual in link.findall("visual"):
            collision = copy.deepcopy(visual)
            collision.tag = "collision"
            for colour in collision.findall("material"):
                collision.remove(colour)
            link.append(collision)
            checked_as_drawn = changed = True
    for link in root.findall("link"):
        name = link.get("name", "")
        missing = False
        for k, element in enumerate(link.findall("visual") + link.findall("collision")):
            if element.tag == "visual" and _sizeless(element):
                link.remove(element)
                changed = True
                continue
            material = element.find("material")
            if material is not None and not material.get("name"):
                # urdfdom refuses the visual (and says so on stderr) of an unnamed material, as
                # exporters write them (Unitree's H1-2): it is named here
                material.set("name", f"{name}_{k}")
                changed = True
            capsule = element.find("geometry/capsule")
            if capsule is not None:
                _capsule_in_parts(link, element, capsule)
                changed = True
            mesh = element.find("geometry/mesh")
            if mesh is None:
                continue
            path = resolve_mesh(mesh.get("filename", ""), urdf_dir, roots)
            if path is None:
                missing = True
                _approximate(link, element, child_joints.get(name, []))
                continue
            if mesh.get("filename") != str(path):
                mesh.set("filename", str(path))
                changed = True
            up = UP_AXIS_TO_Z.get(collada_up_axis(path))
            if up is not None:
                turned += 1
                if follow_up_axis:
                    pose = origin_pose(element)
                    pose[:3, :3] = pose[:3, :3] @ up
                    _set_origin(element, pose)
                    changed = True
        if missing:
            approximated.append(name)
    for joint in joints:
        name = joint.get("name", "")
        if joint.get("type") == "continuous" and name in moved:
            _bound_turn(joint)
            changed = True
        elif joint.get("type") in FROZEN_TYPES and name not in moved:
            limit = joint.find("limit")
            value = held.get(name, 0.0)
            if limit is not None and joint.get("type") != "continuous":
                value = min(max(value, float(limit.get("lower", 0))), float(limit.get("upper", 0)))
            _freeze(joint, value)
            changed = True
    if base_yaw is not None and base_yaw not in {j.get("name") for j in joints}:
        children = {j.find("child").get("link") for j in joints if j.find("child") is not None}  # type: ignore[union-attr]
        base = next(link.get("name", "") for link in root.findall("link") if link.get("name") not in children)
        ET.SubElement(root, "link", name="masquerade_ground")
        joint = ET.SubElement(root, "joint", name=base_yaw, type="revolute")
        ET.SubElement(joint, "parent", link="masquerade_ground")
        ET.SubElement(joint, "child", link=base)
        ET.SubElement(joint, "axis", xyz="0 0 1")
        ET.SubElement(
            joint, "limit", lower=f"{-math.pi:.9g}", upper=f"{math.pi:.9g}", velocity="0", effort="0"
        )
        changed = True
    changed = changed or bool(approximated)
    text = ET.tostring(root, encoding="unicode")
    return PreparedUrdf(text, tuple(approximated), turned, changed, checked_as_drawn)


def parsed_model(pinocchio: Any, text: str) -> Any:
    """pinocchio's model of a URDF, or a ValueError with urdfdom's reason for refusing it. urdfdom (C++,
    under pinocchio) prints its reasons on the process's stderr ("joint [waist_yaw]: limit has no
    velocity") and pinocchio raises only "does not contain a valid URDF model": the first is kept for
    the one message, and what it prints on a file it reads is passed on."""
    sys.stderr.flush()
    saved = os.dup(2)
    failure: ValueError | None = None
    with tempfile.TemporaryFile() as said:
        os.dup2(said.fileno(), 2)
        try:
            model = pinocchio.buildModelFromXML(text)
        except ValueError as error:
            failure = error
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        said.seek(0)
        printed = said.read().decode(errors="replace")
    if failure is None:
        sys.stderr.write(printed)
        return model
    reasons = [line.split("Error:", 1)[1].strip() for line in printed.splitlines() if "Error:" in line]
    raise ValueError(reasons[0] if reasons else str(failure))


def with_points(text: str, points: Mapping[str, tuple[str, Sequence[float]]]) -> str:
    """The URDF with a shapeless link fixed at each point: name → (parent link, xyz in its frame); a
    parent that is no link is left for the caller's check to name."""
    root = ET.fromstring(text)
    links = {link.get("name") for link in root.findall("link")}
    for name, (parent, xyz) in points.items():
        if parent in links:
            pose = np.eye(4)
            pose[:3, 3] = xyz
            _fix_link(root, name, parent, pose)
    return ET.tostring(root, encoding="unicode")


def with_screen(text: str, head: str, pose: np.ndarray) -> str:
    """The URDF with a visual-only `face_screen` box fixed to the head at `pose` (4×4, head frame)."""
    root = ET.fromstring(text)
    link = _fix_link(root, VIRTUAL_SCREEN_LINK, head, pose)
    geometry = ET.SubElement(ET.SubElement(link, "visual"), "geometry")
    ET.SubElement(geometry, "box", size=" ".join(f"{v:g}" for v in VIRTUAL_SCREEN))
    return ET.tostring(root, encoding="unicode")


def _fix_link(root: ET.Element, name: str, parent: str, pose: np.ndarray) -> ET.Element:
    """A new link `name` fixed to `parent` at `pose` (4×4, parent frame), by a joint `name`_joint."""
    link = ET.SubElement(root, "link", name=name)
    joint = ET.SubElement(root, "joint", name=f"{name}_joint", type="fixed")
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=name)
    _set_origin(joint, pose)
    return link
