"""The robot model: a URDF for the body and a small config for what URDF lacks.

The URDF gives joints, position and velocity limits, and the collision geometry; the config
(`masquerade.robot/1`, YAML, `actions.robot_config`; `masquerade actions init-robot` writes one) names the joints the
library moves with their acceleration and jerk limits, how the robot turns toward a person (a waist
joint, the mobile base or the head), the head, hands and torso links, the rest pose, the face screen
and which joints push a limb away from the body. The URDF is first prepared (`actions.urdf`: meshes
resolved or approximated, other joints frozen, a base-yaw joint added); yourdfpy reads the result,
pinocchio (with coal) does forward kinematics and self-collision on the same text.
"""

from __future__ import annotations

import hashlib
import io
import itertools
import math
import os
import warnings
from dataclasses import replace
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from masquerade.actions.commands import JointSpec
from masquerade.actions.robot_config import RobotConfig
from masquerade.actions.urdf import parsed_model, prepared_urdf, with_points, with_screen
from masquerade.errors import require_extra
from masquerade.io import InputError, atomic_write_text, load_model

DEFAULT_ROBOT = "default"
VERTICAL = 0.9  # |cos| of a yaw joint's axis with the vertical
# pinocchio's prismatic joint models (a planar joint, frozen before, also starts with P)
PRISMATIC_JOINTS = frozenset({"JointModelPX", "JointModelPY", "JointModelPZ", "JointModelPrismaticUnaligned"})


def robot_config_path(name_or_path: str | Path) -> Path:
    """A robot by name (the project's `default`, or an example-robot-data robot such as `tiago`,
    configured by init-robot on first use: `actions.robot_names`) or any config file by path."""
    text = str(name_or_path)
    if "/" in text or text.endswith((".yaml", ".yml", ".json")):
        return Path(text)
    from masquerade.actions.robot_names import named_robot_config

    return named_robot_config(text)


def hand_point(side: str) -> str:
    """The link a config's `hand_points` adds for a hand."""
    return f"masquerade_{side}_hand"


def load_robot(name_or_path: str | Path = DEFAULT_ROBOT) -> RobotModel:
    """Load a robot config and its URDF."""
    path = robot_config_path(name_or_path)
    return RobotModel(load_model(RobotConfig, path), path)


class RobotModel:
    """Joints with their limits, the rest pose, forward kinematics and self-collision of one robot.

    Joint vectors (positions q) follow `joints` order, the URDF's order of actuated joints.
    """

    def __init__(self, config: RobotConfig, config_path: Path) -> None:
        yourdfpy = require_extra("yourdfpy", "robot", "the action library")
        self.config = config
        self.config_path = Path(config_path)
        self.name = config.name
        self.urdf_path = (self.config_path.parent / config.urdf).resolve()
        self.motions_path = (self.config_path.parent / config.motions).resolve() if config.motions else None
        where = str(self.config_path)
        if not self.urdf_path.is_file():
            raise InputError(f"{where}: urdf: no such file {self.urdf_path}")
        package_dirs = [self.config_path.parent / d for d in config.package_dirs]
        for k, folder in enumerate(package_dirs):
            if not folder.is_dir():  # its meshes would be approximated, as if none had been given
                raise InputError(f"{where}: package_dirs[{k}]: no such folder {folder}")
        base_yaw = config.heading.joint if config.heading.by == "base" else None
        try:
            self.prepared = prepared_urdf(
                self.urdf_path.read_text(),
                self.urdf_path.parent,
                moved=set(config.joints),
                held={},
                package_dirs=package_dirs,
                base_yaw=base_yaw,
                follow_up_axis=config.follow_up_axis,
            )
            points = {
                hand_point(side): (config.hands.get(side, ""), xyz)
                for side, xyz in config.hand_points.items()
            }
            if points:
                self.prepared = replace(
                    self.prepared, text=with_points(self.prepared.text, points), changed=True
                )
            self.urdf = yourdfpy.URDF.load(
                io.StringIO(self.prepared.text), build_scene_graph=True, load_meshes=False
            )
        except Exception as error:  # ElementTree and yourdfpy raise many kinds on a bad file
            raise InputError(f"{self.urdf_path}: not a valid URDF: {error}") from None
        if self.prepared.approximated_links:
            warnings.warn(
                f"{self.urdf_path.name}: meshes of {len(self.prepared.approximated_links)} links do not "
                f"resolve ({', '.join(self.prepared.approximated_links[:4])}...): their collision geometry "
                "is approximated (cylinders along the links, a torso's box from its inertia); give package_dirs "
                "for the real shapes",
                stacklevel=2,
            )
        if self.prepared.checked_as_drawn:
            warnings.warn(
                f"{self.urdf_path.name}: no link has a collision shape: the visual shapes are checked instead",
                stacklevel=2,
            )
        self.joints = self._joint_specs(where)
        self.joint_names = tuple(joint.name for joint in self.joints)
        self.lower = np.array([j.lower for j in self.joints])
        self.upper = np.array([j.upper for j in self.joints])
        self.max_velocity = np.array([j.max_velocity for j in self.joints])
        self.max_acceleration = np.array([j.max_acceleration for j in self.joints])
        self.max_jerk = np.array([j.max_jerk for j in self.joints])
        self.heading_by = config.heading.by
        self.heading_joint = self._known_joint(config.heading.joint, f"{where}: heading.joint")
        self.heading_axis = self._heading_axis(where)
        self.heading_index = self.joint_names.index(self.heading_joint)
        self.repair_joints = {
            self._known_joint(j, f"{where}: repair_joints"): float(sign)
            for j, sign in config.repair_joints.items()
        }
        links = set(self.urdf.link_map)
        named = [("head", config.head), ("face_screen", config.face_screen), ("torso", config.torso)]
        named += [(f"hands.{side}", link) for side, link in config.hands.items()]
        named += [
            (f"allowed_collisions[{k}]", link)
            for k, pair in enumerate(config.allowed_collisions)
            for link in pair
        ]
        for field, link in named:
            if link is not None and link not in links:
                raise InputError(f"{where}: {field}: {link!r} is not a link of {self.urdf_path.name}")
        hands = list(config.hands.values())
        if len(set(hands)) < len(hands) or config.head in hands:  # IK would pull one link two ways
            raise InputError(
                f"{where}: hands: {dict(config.hands)}, head: {config.head!r}: each arm ends in a hand of its "
                "own, not in the other's or the head"
            )
        self.head = config.head
        self.torso = config.torso
        self.face_screen = config.face_screen
        for side in config.hand_points:
            if side not in config.hands:
                raise InputError(f"{where}: hand_points.{side}: no hand on that side")
        # a hand given as a point of its link is the shapeless link fixed there
        self.hands = {
            side: hand_point(side) if side in config.hand_points else link
            for side, link in config.hands.items()
        }
        rest = np.zeros(len(self.joints))
        for name, value in config.rest_pose.items():
            index = self.joint_names.index(self._known_joint(name, f"{where}: rest_pose"))
            if not self.lower[index] <= value <= self.upper[index]:
                raise InputError(f"{where}: rest_pose.{name}: {value} is outside the joint limits")
            rest[index] = value
        rest = np.clip(rest, self.lower, self.upper)
        rest.flags.writeable = False
        self.rest_pose = rest

    @cached_property
    def display_urdf_path(self) -> Path:
        """A URDF file the viewer can show: the robot's own, or the prepared one (with a screen at the
        head if the robot has none) written once into the user's cache."""
        if not self.prepared.changed and self.face_screen is not None:
            return self.urdf_path
        text = self.prepared.text
        if self.face_screen is None:
            text = with_screen(text, self.head, self.screen_pose())
        digest = hashlib.sha256(text.encode()).hexdigest()[:16]
        cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "masquerade" / "robots"
        path = cache / f"{self.name}-{digest}.urdf"
        if not path.is_file():
            cache.mkdir(parents=True, exist_ok=True)
            atomic_write_text(path, text)
        return path

    def _front_rotation(self) -> np.ndarray:
        """The body's front frame in the base frame: x forward (the config's `front` yaw), z up."""
        c, s = math.cos(self.config.front), math.sin(self.config.front)
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])

    def to_body(self, points: np.ndarray) -> np.ndarray:
        """(…, 3) points in the URDF base frame → the body frame, where perception, the people, their
        headings, the camera config and the viewer's world live: x the body's front, z up, the origin
        on the floor below the base (`base_height`). Only the robot model and the action library work
        in the base frame."""
        return np.asarray(points, dtype=float) @ self._front_rotation() + np.array(
            [0.0, 0.0, self.config.base_height]
        )

    @cached_property
    def heading_turn(self) -> float:
        """Which way the body turns per radian of heading-joint offset, about the body's z: +1 to the
        left (the joint's axis points up), -1 to the right (it points down, as iCub's torso yaw)."""
        return 1.0 if self.heading_axis[2] >= 0 else -1.0

    def screen_pose(self) -> np.ndarray:
        """Where a virtual face screen goes in the head's frame: in front of the head at rest, upright
        and facing the body's front whatever the head link's own axes are."""
        head = self.link_pose(self.rest_pose, self.head)
        target = np.eye(4)
        target[:3, :3] = self._front_rotation()
        target[:3, 3] = self.head_centre() + target[:3, 0] * (self.head_radius() + 0.01)
        return np.linalg.inv(head) @ target

    def shape_corners(self, q: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """(link, 8×3 corners of the bounding box in the base frame) of every collision shape."""
        pinocchio, model, data, geometry, geometry_data, _ = self._pinocchio
        pinocchio.updateGeometryPlacements(model, data, geometry, geometry_data, self._configuration(q))
        found = []
        for index, shape in enumerate(geometry.geometryObjects):
            shape.geometry.computeLocalAABB()
            box = shape.geometry.aabb_local
            placement = geometry_data.oMg[index]
            corners = np.array(list(itertools.product(*zip(box.min_, box.max_, strict=True))), dtype=float)
            world = corners @ np.asarray(placement.rotation).T + np.asarray(placement.translation)
            found.append((self._link_of(shape.name), world))
        return found

    def rigid_links(self, link: str) -> frozenset[str]:
        """The link and the links fixed below it (cameras, a face plate, covers)."""
        found, stack = set(), [link]
        while stack:
            found.add(link := stack.pop())
            stack += [j.child for j in self.urdf.robot.joints if j.parent == link and j.type == "fixed"]
        return frozenset(found)

    @cached_property
    def _head_corners(self) -> np.ndarray:
        """(K, 3) bounding-box corners at rest (base frame) of the collision shapes of the head link and
        the links fixed below it (cameras, a face plate)."""
        head = self.rigid_links(self.head)
        boxes = [world for link, world in self.shape_corners(self.rest_pose) if link in head]
        return np.concatenate(boxes) if boxes else np.empty((0, 3))

    def head_centre(self) -> np.ndarray:
        """Where the head is at rest (base frame): the middle of its collision shapes, else its link's
        origin. A URDF exported from CAD may put the head link's origin at the neck or lower (G1's is
        at its waist), and hands go to the face, a screen in front of it."""
        corners = self._head_corners
        if not len(corners):
            return self.link_pose(self.rest_pose, self.head)[:3, 3]
        return (corners.min(axis=0) + corners.max(axis=0)) / 2

    def head_radius(self) -> float:
        """How far the head's collision shapes reach ahead of its centre at rest (m)."""
        ahead = (self._head_corners - self.head_centre()) @ self._front_rotation()[:, 0]
        return float(np.clip(ahead.max(initial=0.05), 0.05, 0.3))

    def lowest_point(self, q: np.ndarray) -> float:
        """The lowest z of the robot's collision shapes (bounding boxes; its links' origins when it has
        none) in the base frame (m): where the floor is, for a robot standing at q."""
        corners = [world for _, world in self.shape_corners(q)]
        if not corners:
            corners = [self.link_positions(q, link.name) for link in self.urdf.robot.links]
        return min(float(points[:, 2].min()) for points in corners)

    def _heading_axis(self, where: str) -> np.ndarray:
        """The heading joint's axis in the base frame at the zero pose, which must be about vertical:
        a pitch or an elbow named there would nod or swing an arm at each person instead of facing them."""
        joint = self.urdf.joint_map[self.heading_joint]
        axis = self.urdf.get_transform(joint.child)[:3, :3] @ np.asarray(joint.axis, float)
        if joint.type == "prismatic" or abs(axis[2]) < VERTICAL * np.linalg.norm(axis):
            how = "slides" if joint.type == "prismatic" else f"turns about {np.round(axis, 2).tolist()}"
            raise InputError(
                f"{where}: heading.joint: {self.heading_joint!r} {how}, not about the vertical: the heading "
                "turns the robot to face a person (a waist or torso yaw, a head pan, or by: base)"
            )
        return axis

    def _known_joint(self, name: str, field: str) -> str:
        if name not in self.urdf.actuated_joint_names:
            raise InputError(f"{field}: {name!r} is not an actuated joint of {self.urdf_path.name}")
        return name

    def _joint_specs(self, where: str) -> tuple[JointSpec, ...]:
        specs = []
        for name in self.urdf.actuated_joint_names:
            joint = self.urdf.joint_map[name]
            if joint.type not in ("revolute", "prismatic") or joint.limit is None:
                raise InputError(
                    f"{self.urdf_path}: joint {name}: needs type revolute or prismatic with limits"
                )
            if name not in self.config.joints:
                raise InputError(f"{where}: joints: {name} has no acceleration and jerk limits")
            limits = self.config.joints[name]
            velocity = limits.max_velocity or joint.limit.velocity
            if not velocity or not 0 < velocity < math.inf:
                raise InputError(f"{where}: joints.{name}: the URDF has no velocity limit; give max_velocity")
            lower, upper = float(joint.limit.lower or 0.0), float(joint.limit.upper or 0.0)
            if not (math.isfinite(lower) and math.isfinite(upper) and lower <= upper):
                raise InputError(
                    f"{self.urdf_path}: joint {name}: limit lower {lower:g} must be finite "
                    f"and not above upper {upper:g}"
                )
            specs.append(
                JointSpec(
                    name=name,
                    lower=lower,
                    upper=upper,
                    max_velocity=float(velocity),
                    max_acceleration=limits.max_acceleration,
                    max_jerk=limits.max_jerk,
                )
            )
        unknown = set(self.config.joints) - {spec.name for spec in specs}
        if unknown:
            raise InputError(f"{where}: joints: {', '.join(sorted(unknown))} not actuated joints of the URDF")
        return tuple(specs)

    # kinematics and collision (pinocchio + coal), built on first use

    @cached_property
    def _pinocchio(self) -> tuple[Any, Any, Any, Any, Any, np.ndarray]:
        pinocchio = require_extra("pinocchio", "robot", "the action library")
        try:
            model = parsed_model(pinocchio, self.prepared.text)
        except ValueError as error:
            raise InputError(f"{self.urdf_path}: not a valid URDF: {error}") from None
        # meshes are checked as their triangles (coal's bounding-volume trees), as MoveIt checks them:
        # a convex hull fills a concave torso's shoulder pockets and flags every arm raised in front
        try:
            geometry = pinocchio.buildGeomFromUrdfString(model, self.prepared.text, pinocchio.COLLISION)
        except ValueError as error:  # coal's loader says where in its sources, then what, then a hint
            said = str(error).partition("message:")[2] or str(error)
            what = "; ".join(
                line.strip() for line in said.splitlines() if line.strip() and "Hint" not in line
            )
            raise InputError(f"{self.urdf_path}: a collision mesh does not load: {what}") from None
        allowed = {frozenset(pair) for pair in self.config.allowed_collisions}
        objects = geometry.geometryObjects
        # adjacent links are never checked: they touch at their joint. As in MoveIt, a link without
        # shapes between two links (a wrist's or an elbow's intermediate link) makes them adjacent
        shaped = {shape.parentJoint for shape in objects}
        parent = {}
        for joint in shaped:
            above = model.parents[joint]
            while above and above not in shaped:
                above = model.parents[above]
            parent[joint] = above

        # nor are links that only slide along each other (every joint between them prismatic): a
        # telescope's segments and the lift carrying them overlap by design wherever they slide, and
        # Stretch's, flagged touching once retracted, had held every keyframe of its arm
        def ancestors(joint: int) -> list[int]:
            found = [joint]
            while found[-1]:
                found.append(model.parents[found[-1]])
            return found

        def slides(a: int, b: int) -> bool:
            up_a, up_b = ancestors(a), ancestors(b)
            between = [j for j in up_a if j not in up_b] + [j for j in up_b if j not in up_a]
            return all(model.joints[j].shortname() in PRISMATIC_JOINTS for j in between)

        for i in range(len(objects)):
            for k in range(i + 1, len(objects)):
                a, b = objects[i].parentJoint, objects[k].parentJoint
                adjacent = a == b or parent[a] == b or parent[b] == a
                links = frozenset((self._link_of(objects[i].name), self._link_of(objects[k].name)))
                if not adjacent and links not in allowed and not slides(a, b):
                    geometry.addCollisionPair(pinocchio.CollisionPair(i, k))
        index_q = np.array([model.joints[model.getJointId(name)].idx_q for name in self.joint_names])
        geometry_data = pinocchio.GeometryData(geometry)
        for request in geometry_data.collisionRequests:
            request.security_margin = self.config.collision_margin  # closer than this counts as touching
        return pinocchio, model, model.createData(), geometry, geometry_data, index_q

    @cached_property
    def _neutral(self) -> np.ndarray:
        pinocchio, model = self._pinocchio[:2]
        return np.asarray(pinocchio.neutral(model))

    @staticmethod
    def _link_of(geometry_name: str) -> str:
        """pinocchio names a link's collision shapes LINK_0, LINK_1, ..."""
        return geometry_name.rpartition("_")[0]

    def _configuration(self, q: np.ndarray) -> np.ndarray:
        index_q = self._pinocchio[5]
        full = self._neutral.copy()
        full[index_q] = q
        return full

    def link_pose(self, q: np.ndarray, link: str) -> np.ndarray:
        """The 4×4 pose of a link in the base frame for joint positions q."""
        pinocchio, model, data, _, _, _ = self._pinocchio
        frame = model.getFrameId(link, pinocchio.BODY)  # a link, where a joint may share its name
        if frame >= model.nframes:
            raise InputError(f"{self.name}: no link {link!r}")
        pinocchio.framesForwardKinematics(model, data, self._configuration(np.asarray(q, dtype=float)))
        return np.array(data.oMf[frame].homogeneous)

    def link_positions(self, trajectory: np.ndarray, link: str) -> np.ndarray:
        """(F, 3) positions of a link along (F, N) joint positions."""
        return np.array([self.link_pose(q, link)[:3, 3] for q in np.atleast_2d(trajectory)])

    def collisions(self, q: np.ndarray) -> list[tuple[str, str, float]]:
        """Link pairs closer than the collision margin, with their distance (m; negative = overlap)."""
        pinocchio, model, data, geometry, geometry_data, _ = self._pinocchio
        configuration = self._configuration(np.asarray(q))
        if not pinocchio.computeCollisions(model, data, geometry, geometry_data, configuration, False):
            return []  # the common case, answered without measuring every distance
        found = []
        for index, result in enumerate(geometry_data.collisionResults):
            if result.isCollision():
                pinocchio.computeDistance(geometry, geometry_data, index)
                pair = geometry.collisionPairs[index]
                a = self._link_of(geometry.geometryObjects[pair.first].name)
                b = self._link_of(geometry.geometryObjects[pair.second].name)
                found.append((a, b, float(geometry_data.distanceResults[index].min_distance)))
        return found

    def links_below(self, joint: str) -> frozenset[str]:
        """Every link moved by a joint."""
        children: dict[str, list[str]] = {}
        for j in self.urdf.robot.joints:
            children.setdefault(j.parent, []).append(j.child)
        start = self.urdf.joint_map[joint].child
        found, stack = set(), [start]
        while stack:
            link = stack.pop()
            found.add(link)
            stack.extend(children.get(link, []))
        return frozenset(found)

    def to_dict(self) -> dict[str, Any]:
        """The `masquerade actions robot --json` shape."""
        return {
            "name": self.name,
            "urdf": str(self.urdf_path),
            "heading": {"by": self.heading_by, "joint": self.heading_joint},
            "head": self.head,
            "torso": self.torso,
            "face_screen": self.face_screen,
            "hands": self.hands,
            "rest_pose": dict(zip(self.joint_names, (float(v) for v in self.rest_pose), strict=True)),
            "joints": [
                {
                    "name": j.name,
                    "lower": j.lower,
                    "upper": j.upper,
                    "max_velocity": j.max_velocity,
                    "max_acceleration": j.max_acceleration,
                    "max_jerk": j.max_jerk,
                }
                for j in self.joints
            ],
        }
