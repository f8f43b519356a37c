"""A URDF's kinematic tree as written, and its geometry at the zero pose, for init-robot's guesses.

Read with ElementTree rather than yourdfpy: yourdfpy fills in what the file leaves out (an axis of
1 0 0), and whether a fixed joint kept its axis tells a wheel frozen for simulation.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from masquerade.actions.urdf import origin_pose, parsed_model, prepared_urdf, vector
from masquerade.errors import require_extra


@dataclass(frozen=True)
class UrdfJoint:
    name: str
    kind: str
    parent: str
    child: str
    axis: np.ndarray
    limited: bool
    velocity: float
    mimic: bool
    axis_given: bool

    @property
    def moving(self) -> bool:
        return self.kind in ("revolute", "prismatic") and self.limited and not self.mimic

    @property
    def turning(self) -> bool:
        """Moved by the robot, with limits or without (a continuous roll, held by the library)."""
        return self.moving or (self.kind == "continuous" and not self.mimic)

    @property
    def unlimited(self) -> bool:
        """Turns without limits: continuous, or fixed but keeping its axis (a wheel frozen for simulation)."""
        return self.kind == "continuous" or (self.kind == "fixed" and self.axis_given)


class UrdfTree:
    def __init__(self, root: ET.Element) -> None:
        self.joints: dict[str, UrdfJoint] = {}
        for element in root.findall("joint"):
            limit, axis = element.find("limit"), element.find("axis")
            self.joints[element.get("name", "")] = UrdfJoint(
                name=element.get("name", ""),
                kind=element.get("type", "fixed"),
                parent=element.find("parent").get("link", ""),  # type: ignore[union-attr]
                child=element.find("child").get("link", ""),  # type: ignore[union-attr]
                axis=vector(axis.get("xyz", "1 0 0") if axis is not None else "1 0 0"),
                limited=limit is not None
                and limit.get("lower") is not None
                and limit.get("upper") is not None,
                velocity=float(limit.get("velocity", 0) or 0) if limit is not None else 0.0,
                mimic=element.find("mimic") is not None,
                # NAO's fixed joints carry a zero axis: no axis at all
                axis_given=axis is not None and bool(vector(axis.get("xyz", "1 0 0")).any()),
            )
        self.links = [link.get("name", "") for link in root.findall("link")]
        self.parent = {j.child: j for j in self.joints.values()}
        self.children: dict[str, list[UrdfJoint]] = {}
        for joint in self.joints.values():
            self.children.setdefault(joint.parent, []).append(joint)

    def path_up(self, link: str) -> list[UrdfJoint]:
        """Joints from a link up to the root, nearest first."""
        path = []
        while link in self.parent:
            path.append(self.parent[link])
            link = self.parent[link].parent
        return path

    def moving_depth(self, link: str) -> int:
        return sum(j.moving for j in self.path_up(link))

    def first_moving(self, link: str) -> list[UrdfJoint]:
        """The first non-fixed joints below a link, through fixed ones."""
        found, stack = [], [link]
        while stack:
            for joint in self.children.get(stack.pop(), []):
                if joint.kind == "fixed":
                    stack.append(joint.child)
                else:
                    found.append(joint)
        return found

    def fixed_below(self, link: str) -> list[str]:
        found, stack = [], [link]
        while stack:
            for joint in self.children.get(stack.pop(0), []):
                if joint.kind == "fixed":
                    found.append(joint.child)
                    stack.append(joint.child)
        return found

    def serial_chain(self, joint: UrdfJoint) -> list[UrdfJoint]:
        """Turning joints in series from `joint` down, until the tree branches or ends."""
        chain = [joint]
        while True:
            below = self.first_moving(chain[-1].child)
            if len(below) != 1 or not below[0].turning:
                return chain
            chain.append(below[0])


def zero_pose_geometry(text: str, tree: UrdfTree) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """Every link's position and every joint's axis in the base frame at the zero pose (within limits)."""
    pinocchio = require_extra("pinocchio", "robot", "init-robot")
    moving = [j.name for j in tree.joints.values() if j.moving]
    prepared = prepared_urdf(text, Path("."), moved=moving, held={})
    model = parsed_model(pinocchio, prepared.text)
    data = model.createData()
    q = np.clip(np.zeros(model.nq), model.lowerPositionLimit, model.upperPositionLimit)
    pinocchio.framesForwardKinematics(model, data, q)
    positions, rotations = {}, {}
    for link in tree.links:
        frame = model.getFrameId(link, pinocchio.BODY)  # a link, where a joint may share its name
        if frame < model.nframes:
            positions[link] = np.array(data.oMf[frame].translation)
            rotations[link] = np.array(data.oMf[frame].rotation)
    axes = {  # of frozen joints too: a wheel's
        name: rotations[j.child] @ j.axis / (np.linalg.norm(j.axis) or 1.0)
        for name, j in tree.joints.items()
        if j.child in rotations
    }
    return positions, axes


def misplaced_collision_meshes(root: ET.Element) -> dict[str, float]:
    """Links whose collision mesh is a mesh file they also draw, but put somewhere else: by how far (m,
    or rad where only the turn differs). The same file drawn in one place and checked in another is a
    slip in the URDF (Alex's upper arms: 8.7 cm), and its contacts are then wrong."""

    def mesh_file(element: ET.Element) -> str | None:
        mesh = element.find("geometry/mesh")
        return None if mesh is None else mesh.get("filename")

    found: dict[str, float] = {}
    for link in root.iter("link"):
        drawn = [(mesh_file(v), origin_pose(v)) for v in link.iter("visual")]
        for collision in link.iter("collision"):
            name = mesh_file(collision)
            poses = [pose for file, pose in drawn if name and file == name]
            if not poses:
                continue
            checked = origin_pose(collision)
            shift, turn = min(
                (
                    float(np.linalg.norm(pose[:3, 3] - checked[:3, 3])),
                    float(np.arccos(np.clip((np.trace(pose[:3, :3].T @ checked[:3, :3]) - 1) / 2, -1, 1))),
                )
                for pose in poses
            )
            if max(shift, turn) > 1e-3:
                found[str(link.get("name"))] = shift if shift > 1e-3 else turn
    return found
