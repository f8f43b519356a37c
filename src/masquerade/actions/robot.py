"""The robot model: a URDF for the body and a small config for what URDF lacks.

The URDF gives joints, position and velocity limits, and the collision geometry; the config
(`masquerade.robot/1`, YAML) adds acceleration and jerk limits, the waist yaw joint, the rest pose,
the face screen and which joints push a limb away from the body. yourdfpy reads the URDF;
pinocchio (with coal) does forward kinematics and self-collision on the same file.
"""

from __future__ import annotations

import math
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat

from masquerade.actions.commands import JointSpec
from masquerade.errors import require_extra
from masquerade.io import InputError, load_model

DEFAULT_ROBOT = "default"


class JointLimits(BaseModel):
    """Limits of one joint that URDF does not carry (per second); max_velocity overrides the URDF's."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)  # an infinite limit is none
    max_acceleration: PositiveFloat
    max_jerk: PositiveFloat
    max_velocity: PositiveFloat | None = None


class RobotConfig(BaseModel):
    """The robot config file beside a URDF."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    format: Literal["masquerade.robot/1"] = "masquerade.robot/1"
    name: str = Field(pattern=r"^[A-Za-z0-9_\-]+$")
    urdf: str = Field(description="URDF file, relative to this config.")
    waist_yaw: str = Field(description="The joint that turns the upper body toward a person.")
    head: str = Field(description="The head link.")
    face_screen: str = Field(description="The link of the screen that shows the face.")
    hands: dict[str, str] = Field(default_factory=dict, description="Hand links by side: left, right.")
    camera_position: tuple[float, float, float] = Field(
        (0.0, 0.0, 1.2),
        description="Where the body-tracking camera sits in the base frame (m); gaze is measured from it.",
    )
    joints: dict[str, JointLimits] = Field(description="Every actuated joint of the URDF.")
    rest_pose: dict[str, float] = Field(default_factory=dict, description="Joints not named rest at 0.")
    repair_joints: list[str] = Field(
        default_factory=list, description="Raising one moves the links below it away from the body."
    )
    motions: str | None = Field(
        None, description="Folder of this robot's clips, relative to this config (default: the shipped ones)."
    )
    collision_margin: float = Field(0.005, ge=0.0, description="Closer than this (m) counts as collision.")
    allowed_collisions: list[tuple[str, str]] = Field(
        default_factory=list, description="Link pairs never checked against each other."
    )


def robot_config_path(name_or_path: str | Path) -> Path:
    """A shipped robot by name (`default`) or any config file by path."""
    text = str(name_or_path)
    if "/" in text or text.endswith((".yaml", ".yml", ".json")):
        return Path(text)
    resource = resources.files("masquerade") / "data" / "robots" / f"{text}.yaml"
    with resources.as_file(resource) as path:
        if not path.is_file():
            raise InputError(f"unknown robot {text!r}: give a shipped name or a path to a robot config")
        return path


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
        try:
            self.urdf = yourdfpy.URDF.load(str(self.urdf_path))
        except Exception as error:  # yourdfpy raises many kinds on a bad file
            raise InputError(f"{self.urdf_path}: not a valid URDF: {error}") from None
        self.joints = self._joint_specs(where)
        self.joint_names = tuple(joint.name for joint in self.joints)
        self.lower = np.array([j.lower for j in self.joints])
        self.upper = np.array([j.upper for j in self.joints])
        self.max_velocity = np.array([j.max_velocity for j in self.joints])
        self.max_acceleration = np.array([j.max_acceleration for j in self.joints])
        self.max_jerk = np.array([j.max_jerk for j in self.joints])
        self.waist_yaw = self._known_joint(config.waist_yaw, f"{where}: waist_yaw")
        self.waist_yaw_index = self.joint_names.index(self.waist_yaw)
        self.repair_joints = tuple(
            self._known_joint(j, f"{where}: repair_joints") for j in config.repair_joints
        )
        links = set(self.urdf.link_map)
        for field, link in [("head", config.head), ("face_screen", config.face_screen)] + [
            (f"hands.{side}", link) for side, link in config.hands.items()
        ]:
            if link not in links:
                raise InputError(f"{where}: {field}: {link!r} is not a link of {self.urdf_path.name}")
        self.head = config.head
        self.face_screen = config.face_screen
        self.hands = dict(config.hands)
        rest = np.zeros(len(self.joints))
        for name, value in config.rest_pose.items():
            index = self.joint_names.index(self._known_joint(name, f"{where}: rest_pose"))
            if not self.lower[index] <= value <= self.upper[index]:
                raise InputError(f"{where}: rest_pose.{name}: {value} is outside the joint limits")
            rest[index] = value
        rest = np.clip(rest, self.lower, self.upper)
        rest.flags.writeable = False
        self.rest_pose = rest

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
        model = pinocchio.buildModelFromUrdf(str(self.urdf_path))
        geometry = pinocchio.buildGeomFromUrdf(model, str(self.urdf_path), pinocchio.COLLISION)
        allowed = {frozenset(pair) for pair in self.config.allowed_collisions}
        parents = model.parents
        objects = geometry.geometryObjects
        for i in range(len(objects)):
            for k in range(i + 1, len(objects)):
                a, b = objects[i].parentJoint, objects[k].parentJoint
                adjacent = a == b or parents[a] == b or parents[b] == a
                links = frozenset((self._link_of(objects[i].name), self._link_of(objects[k].name)))
                if not adjacent and links not in allowed:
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
        frame = model.getFrameId(link)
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
        pinocchio.computeDistances(model, data, geometry, geometry_data, configuration)
        found = []
        for pair, result in zip(geometry.collisionPairs, geometry_data.distanceResults, strict=True):
            if result.min_distance < self.config.collision_margin:
                a = self._link_of(geometry.geometryObjects[pair.first].name)
                b = self._link_of(geometry.geometryObjects[pair.second].name)
                found.append((a, b, float(result.min_distance)))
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
            "waist_yaw": self.waist_yaw,
            "head": self.head,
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
