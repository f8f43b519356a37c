"""The perception engine's thresholds and weights, in one file-loadable model with documented defaults."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, FiniteFloat

from masquerade.perception.formats.camera import CameraPose


class CuriosityWeights(BaseModel):
    """The weights of equation (5) and the habituation time constant."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    bias: float = Field(1.0, description="w_0: curiosity of a person standing still at the robot's base.")
    distance: float = Field(-0.2, description="w_d per metre of nose distance (negative: nearer is more).")
    raised_hand: float = Field(0.5, description="w_h per raised hand.")
    hand_speed: float = Field(0.5, description="w_v per m/s of a raised hand's speed.")
    gaze: float = Field(0.5, description="w_g times g(p) ∈ [-1, 1].")
    approach: float = Field(0.5, description="w_a per m/s of approach velocity (negative when leaving).")
    habituation_seconds: float = Field(1.0, gt=0, description="τ of Θ(t) = 1 − exp(−t_seen / τ) (s).")


class CameraConfig(BaseModel):
    """Where the body-tracking camera sits on the robot, and its field of view when the source lacks it."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    position: tuple[FiniteFloat, FiniteFloat, FiniteFloat] = Field(
        (0.0, 0.0, 1.2),
        description="The camera link's position in the robot's body frame (m: x the body's front, z up, "
        "from the URDF base); gaze is measured from it.",
    )
    rpy: tuple[FiniteFloat, FiniteFloat, FiniteFloat] = Field(
        (0.0, 0.0, 0.0), description="Its roll, pitch, yaw (rad, URDF convention); positive pitch looks down."
    )
    horizontal_fov: float | None = Field(
        None,
        gt=0,
        lt=180,
        description="Horizontal field of view (degrees) of a camera that does not report its intrinsics "
        "(a webcam); unset: 60°, said once at start.",
    )

    def pose(self) -> CameraPose:
        return CameraPose(self.position, self.rpy)


class PerceptionConfig(BaseModel):
    """Thresholds and weights of the perception engine (defaults documented per field)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    camera_position: tuple[float, float, float] = Field(
        (0.0, 0.0, 1.2),
        description="Camera position in the robot's body frame (m); gaze is measured from it.",
    )
    close_distance: float = Field(
        1.5, gt=0, description="t_d (m): horizontal distance of the nose from the robot below which 'close'."
    )
    distance_band: float = Field(0.2, ge=0, description="Hysteresis band around t_d (m).")
    distance_cutoff: float = Field(
        0.5, gt=0, description="One-euro filter of the torso distance: cutoff at rest (Hz)."
    )
    distance_beta: float = Field(
        1.0, ge=0, description="...and how much the cutoff rises per m/s of motion (Hz per m/s)."
    )
    gaze_threshold: float = Field(
        0.5, ge=-1, le=1, description="t_g: g(p) above this is 'gaze' (0.5: the face within about 60°)."
    )
    gaze_band: float = Field(0.1, ge=0, description="Hysteresis band around t_g.")
    raise_margin: float = Field(
        0.0,
        description=(
            "A hand is raised when the wrist is above nose level minus this (m): 0 is the paper's rule "
            "(above the nose), which the vocabulary's description of raised_hands states; positive "
            "values also count hands held lower (at the chin, the chest), negative ones ask for more."
        ),
    )
    raise_above_elbow: float = Field(
        0.03,
        description="...and the wrist is at least this much above the elbow (m), when the elbow is seen.",
    )
    raise_band: float = Field(0.05, ge=0, description="Hysteresis band of the raise test (m).")
    wave_speed: float = Field(
        0.25, gt=0, description="t_v (m/s): speed of a raised wrist relative to the torso that is 'waving'."
    )
    wave_straightness: float = Field(
        0.5,
        gt=0,
        le=1,
        description=(
            "A wave starts only while the hand's mean velocity is below this fraction of its mean speed: "
            "to and fro, not the one stroke of raising or lowering a hand (which scores near 1)."
        ),
    )
    wave_band: float = Field(0.1, ge=0, description="Hysteresis band around t_v (m/s).")
    hand_smoothing: float = Field(0.08, gt=0, description="Time constant of the wrist position filter (s).")
    speed_smoothing: float = Field(0.3, gt=0, description="Time constant of the wrist speed filter (s).")
    approach_window: float = Field(
        1.0, gt=0, description="L_v (s): the nose track over which approach is measured."
    )
    approach_speed: float = Field(
        0.2,
        gt=0,
        description="t_a (m/s): radial speed toward (away from) the robot that is approach (leave).",
    )
    approach_band: float = Field(0.1, ge=0, description="Hysteresis band around ±t_a (m/s).")
    hold_seconds: float = Field(
        1.0, ge=0, description="How long a factor that cannot be computed keeps its last value (s)."
    )
    remove_after: float = Field(0.5, gt=0, description="A person unseen this long leaves the guest base (s).")
    confirm_seconds: float = Field(
        0.2,
        ge=0,
        description="A detection without the source's track id becomes a person once seen this long (s).",
    )
    head_height: tuple[float, float] = Field(
        (0.6, 2.4),
        description="A body whose nose is outside this height above the floor (m) is no person: from a "
        "small child's or a seated person's to a tall adult's, with room for an uncertain camera pose.",
    )
    match_distance: float = Field(
        1.0, gt=0, description="Farthest a person moves between two frames and keeps their id (m)."
    )
    reentry_seconds: float = Field(
        5.0,
        ge=0,
        description="A person who reappears within this time near where they left gets their id back (s).",
    )
    reentry_distance: float = Field(
        1.5, ge=0, description="...and within this distance of where they were last seen (m)."
    )
    reentry_height: float = Field(
        0.15, ge=0, description="...and whose body height differs by no more than this (m)."
    )
    curiosity: CuriosityWeights = Field(default_factory=CuriosityWeights)
