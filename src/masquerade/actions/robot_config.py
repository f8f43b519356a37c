"""The robot config (`masquerade.robot/1`, YAML; `masquerade actions init-robot` writes one): what
a URDF lacks, as pydantic models that give both the schema (`masquerade schema robot`) and the
validation. `actions.robot` loads it with its URDF."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, model_validator

from masquerade.perception.config import CameraConfig


class JointLimits(BaseModel):
    """Limits of one joint that URDF does not carry (per second); max_velocity overrides the URDF's."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)  # an infinite limit is none
    max_acceleration: PositiveFloat
    max_jerk: PositiveFloat
    max_velocity: PositiveFloat | None = None


class Heading(BaseModel):
    """How the robot turns toward a person: the joint whose offset makes the 7 heading variants."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    by: Literal["waist", "base", "head"] = Field(
        description="waist: a waist or torso yaw joint; base: the mobile base turns (a base-yaw joint, "
        "added to the model when the URDF has none; drivers send it as a base rotation); head: the head alone."
    )
    joint: str = Field("base_yaw", description="The yaw joint (for `base`, a URDF joint or the virtual one).")


ROS_NAME = r"^/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$"


class Ros2Topics(BaseModel):
    """Where the ros2 driver sends this robot's commands: ROS topic names, absolute or relative to
    the driver's namespace (`--driver ros2:/NAMESPACE`, default `/`), as ROS 2 resolves them."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    trajectory_topic: str = Field(
        "joint_trajectory_controller/joint_trajectory",
        pattern=ROS_NAME,
        description="trajectory_msgs/JointTrajectory of the joints (a ros2_control joint_trajectory_controller).",
    )
    cmd_vel_topic: str = Field(
        "cmd_vel", pattern=ROS_NAME, description="geometry_msgs/Twist of the base turn (heading by the base)."
    )
    cmd_vel_stamped: bool = Field(
        False,
        description="Send geometry_msgs/TwistStamped (stamp 0: the receiver stamps it on arrival), as "
        "ros2_control's diff_drive_controller takes from Jazzy on.",
    )
    face_topic: str = Field(
        "masquerade/face", pattern=ROS_NAME, description="std_msgs/String: the face's name."
    )
    joint_states_topic: str = Field(
        "joint_states",
        pattern=ROS_NAME,
        description="sensor_msgs/JointState read at start: where the robot stands (ros2_control's "
        "joint_state_broadcaster).",
    )
    trajectory_topics: dict[Annotated[str, Field(pattern=ROS_NAME)], list[str]] = Field(
        default_factory=dict,
        description="Further JointTrajectory topics, each with the joints its controller drives (TIAGo: "
        "arm_controller/joint_trajectory, head_controller/joint_trajectory); the others go on trajectory_topic.",
    )


class MotionOverride(BaseModel):
    """One motion played from a file of its own instead of the robot's clips or its IK gesture."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    clip: str | None = Field(
        None, description="A clip file (`masquerade.clip/1`), relative to the robot config."
    )
    bvh: str | None = Field(
        None,
        description="Motion capture retargeted onto the robot as the library loads (`actions retarget`), "
        "relative to the robot config.",
    )

    @model_validator(mode="after")
    def _one_source(self) -> MotionOverride:
        if (self.clip is None) == (self.bvh is None):
            raise ValueError("give either clip or bvh")
        return self


class RobotConfig(BaseModel):
    """The robot config file beside a URDF."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    format: Literal["masquerade.robot/1"] = "masquerade.robot/1"
    name: str = Field(pattern=r"^[A-Za-z0-9_\-]+$")
    urdf: str = Field(description="URDF file, relative to this config.")
    heading: Heading
    head: str = Field(description="The head link.")
    torso: str | None = Field(None, description="The chest link the arms hang from (motions lean it).")
    face_screen: str | None = Field(
        None, description="The link of the screen that shows the face; none: a virtual screen at the head."
    )
    hands: dict[Literal["left", "right"], str] = Field(
        default_factory=dict, description="Hand links by side: left, right."
    )
    hand_points: dict[Literal["left", "right"], tuple[float, float, float]] = Field(
        default_factory=dict,
        description="Where a hand is in its hand link's frame (m), when that link's origin is not at the "
        "hand: an arm that ends in its forearm (Unitree H1's elbow link) has its origin at the elbow.",
    )
    front: float = Field(
        0.0,
        description="Yaw of the body's front in the URDF's base frame (rad): 0 when the base frame follows "
        "REP-103. People, headings and the camera are given in the body frame, x the body's front.",
    )
    base_height: float = Field(
        0.0,
        ge=0.0,
        description="Height of the URDF's base frame above the floor (m): 0 for a base on the floor, the "
        "pelvis height for a humanoid whose base is its pelvis. The body frame's origin is on the floor.",
    )
    camera: CameraConfig = Field(
        default_factory=CameraConfig, description="The body-tracking camera: its pose, and its field of view."
    )
    joints: dict[str, JointLimits] = Field(
        description="The joints the library moves; the URDF's other joints are held at 0 (within limits)."
    )
    rest_pose: dict[str, float] = Field(default_factory=dict, description="Joints not named rest at 0.")
    repair_joints: dict[str, Literal[-1, 1]] = Field(
        default_factory=dict,
        description="Turning one in this direction (+1 or -1) moves the links below it away from the body.",
    )
    package_dirs: list[str] = Field(
        default_factory=list, description="Folders holding the ROS packages the URDF's meshes name."
    )
    follow_up_axis: bool = Field(
        False,
        description="Turn COLLADA meshes whose <up_axis> is Y_UP or X_UP to z up, as the COLLADA "
        "specification says; RViz and MoveIt ignore the tag (the default), and most ROS robots' meshes "
        "are made for that.",
    )
    motions: str | None = Field(
        None, description="Folder of this robot's clips, relative to this config (default: the shipped ones)."
    )
    motion_overrides: dict[str, MotionOverride] = Field(
        default_factory=dict,
        description="Motions by name played from their own clip or BVH file; they win over `motions` "
        "and the motions solved by IK.",
    )
    collision_margin: float = Field(0.005, ge=0.0, description="Closer than this (m) counts as collision.")
    allowed_collisions: list[tuple[str, str]] = Field(
        default_factory=list, description="Link pairs never checked against each other."
    )
    ros2: Ros2Topics = Field(default_factory=Ros2Topics, description="The ros2 driver's topics.")
