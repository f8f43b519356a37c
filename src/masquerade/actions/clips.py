"""Motion clips: joint-space keyframes turned into smooth trajectories inside the robot's limits.

A clip file (`masquerade.clip/1`, YAML) lists keyframes `{t: seconds, joint: radians, ...}`; a
keyframe names the joints that change, the others keep their previous value (the first keyframe
starts from the rest pose). Between keyframes each joint follows a quintic Hermite segment: the
velocity at a keyframe is the central difference of its neighbours (zero beside a hold) and the
acceleration the slope of those velocities, so the motion is C² and holds stay still. A clip that
would break a velocity, acceleration or jerk limit is slowed down (time-scaled) where it would.

The shipped clips are hand-keyed. Retargeted clips (`masquerade actions retarget`) are made on the
user's machine from their own motion capture, because the test mocap is CC BY-NC and never ships,
nor does anything retargeted from it.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, model_validator
from scipy.interpolate import BPoly, PchipInterpolator, PPoly

from masquerade.io import InputError, atomic_write_text, load_model

if TYPE_CHECKING:
    from masquerade.actions.robot import RobotModel

SAMPLES_PER_SECOND = 250  # limit checks sample this densely (a 4 ms grid)
TIME_SCALE_MARGIN = 1.01  # keep sampled peaks 1 % inside the limits
MAX_SLOWING_PASSES = 12  # then whatever is left is slowed as a whole


class ClipFile(BaseModel):
    """One motion as keyframes for one robot."""

    model_config = ConfigDict(frozen=True, extra="forbid")
    format: Literal["masquerade.clip/1"] = "masquerade.clip/1"
    name: str = Field(pattern=r"^[A-Za-z0-9_\-]+$")
    robot: str = Field(description="The robot whose joints the keyframes name.")
    loop: bool = Field(False, description="Played again and again (looking around, breathing).")
    duration: PositiveFloat | None = Field(
        None, description="Loops only: when the clip is back at its first keyframe."
    )
    source: str = Field("keyframes", description="Where the motion comes from.")
    keyframes: list[dict[str, float]] = Field(min_length=2, description="{t: s, joint: rad, ...}")

    @model_validator(mode="after")
    def _check(self) -> ClipFile:
        if any("t" not in frame for frame in self.keyframes):
            raise ValueError("every keyframe needs t")
        times = [frame["t"] for frame in self.keyframes]
        if not np.isfinite(times).all():
            raise ValueError("keyframe times must be finite numbers of seconds")
        if times[0] != 0.0:
            raise ValueError("the first keyframe is at t: 0")
        if any(b <= a for a, b in itertools.pairwise(times)):
            raise ValueError("keyframe times must increase")
        if self.loop and (self.duration is None or self.duration <= times[-1]):
            raise ValueError("a loop needs a duration after its last keyframe")
        if not self.loop and self.duration is not None:
            raise ValueError("duration is for loops; a clip that does not loop ends at its last keyframe")
        return self


def even_grid(duration: float, rate: float = SAMPLES_PER_SECOND) -> np.ndarray:
    """Times from 0 to `duration`, ends included, at least `rate` per second."""
    return np.linspace(0.0, duration, max(2, int(np.ceil(duration * rate)) + 1))


def _velocities(times: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """Shape-preserving velocities at the keyframes (scipy's PCHIP, Fritsch and Carlson): zero at a
    hold and where the motion turns back, and never so fast that the curve overshoots the next
    keyframe: past a keyframe near a limit lies the limit."""
    return np.asarray(PchipInterpolator(times, positions, axis=0).derivative()(times))


def _hermite(times: np.ndarray, positions: np.ndarray, loop: bool) -> PPoly:
    """A C² piecewise quintic through the keyframes (for a loop the last keyframe equals the first)."""
    if loop:
        period = times[-1] - times[0]
        pad_t = np.concatenate([times[-3:-1] - period, times, times[1:3] + period])
        pad_p = np.concatenate([positions[-3:-1], positions, positions[1:3]])
        velocities = _velocities(pad_t, pad_p)
        accelerations = np.gradient(velocities, pad_t, axis=0)[2:-2]
        velocities = velocities[2:-2]
    else:
        velocities = _velocities(times, positions)
        velocities[[0, -1]] = 0.0
        accelerations = np.gradient(velocities, times, axis=0)
        accelerations[[0, -1]] = 0.0
    # where a joint stops at a keyframe (a hold, a turn) it stops: without this, a hold between two
    # equal keyframes bulges out by the acceleration it arrives with
    accelerations[velocities == 0.0] = 0.0
    curve = BPoly.from_derivatives(times, np.stack([positions, velocities, accelerations], axis=1))
    return PPoly.from_bernstein_basis(curve)  # the same polynomials, ten times faster to evaluate


@dataclass(frozen=True)
class Clip:
    """A motion as a smooth joint trajectory, sampled with `state(t)`; times in seconds from its start.

    `keyframes` (K, N) are played at `times`, the `authored` times with the stretches that would
    break a limit slowed down.
    """

    name: str
    joint_names: tuple[str, ...]
    times: np.ndarray
    keyframes: np.ndarray
    loop: bool
    authored: np.ndarray  # the keyframe times as written, before any slowing down
    source: str = "keyframes"
    curve: PPoly = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "curve", _hermite(self.times, self.keyframes, self.loop))

    @classmethod
    def fit(
        cls,
        name: str,
        times: np.ndarray,
        keyframes: np.ndarray,
        robot: RobotModel,
        loop: bool = False,
        source: str = "keyframes",
    ) -> Clip:
        """Build a clip, slowing down the stretches between keyframes that would break a limit; a
        curve that leaves the position limits between keyframes is a ValueError."""
        authored = np.asarray(times, dtype=float)
        keyframes = np.asarray(keyframes, dtype=float)
        spans = np.diff(authored)
        for _ in range(MAX_SLOWING_PASSES):
            clip = cls(
                name, robot.joint_names, np.r_[0.0, np.cumsum(spans)], keyframes, loop, authored, source
            )
            ratios = clip._span_ratios(robot) * TIME_SCALE_MARGIN  # room for peaks between samples
            if ratios.max() <= 1.0:
                break
            # each offending stretch slows by what it needs; neighbours change a little, so repeat
            spans = spans * np.maximum(ratios, 1.0)
        else:
            ratio = float(ratios.max())
            clip = cls(name, robot.joint_names, clip.times * ratio, keyframes, loop, authored, source)
        position = clip.sample(clip.sample_times())[0]
        outside = (position.min(axis=0) < robot.lower) | (position.max(axis=0) > robot.upper)
        if outside.any():
            joints = ", ".join(n for n, o in zip(robot.joint_names, outside, strict=True) if o)
            raise ValueError(f"the trajectory between keyframes leaves the limits of {joints}")
        return clip

    def _span_ratios(self, robot: RobotModel) -> np.ndarray:
        """For each stretch between keyframes: by how much it must slow to keep v, a and jerk inside."""
        # each stretch sampled up to just before its end keyframe: jerk jumps at keyframes
        counts = np.maximum(8, np.ceil(np.diff(self.times) * SAMPLES_PER_SECOND).astype(int) + 1)
        span = np.repeat(np.arange(len(counts)), counts)
        fraction = np.concatenate([np.linspace(0.0, 1.0 - 1e-9, n) for n in counts])
        times = self.times[span] + fraction * np.diff(self.times)[span]
        _, velocity, acceleration, jerk = self.sample(times)
        need = np.max(
            np.stack(
                [
                    np.abs(velocity) / robot.max_velocity,
                    np.sqrt(np.abs(acceleration) / robot.max_acceleration),
                    np.cbrt(np.abs(jerk) / robot.max_jerk),
                ]
            ),
            axis=(0, 2),
        )
        ratios = np.zeros(len(counts))
        np.maximum.at(ratios, span, need)
        return ratios

    def shifted(self, offsets: np.ndarray) -> Clip:
        """The same motion with constant joint offsets (a yaw variant): timing and derivatives unchanged."""
        keyframes = self.keyframes + offsets
        return Clip(self.name, self.joint_names, self.times, keyframes, self.loop, self.authored, self.source)

    def refit(self, keyframes: np.ndarray, robot: RobotModel) -> Clip:
        """The authored timing with other keyframe positions (a yaw variant, a repair), slowed again."""
        return Clip.fit(self.name, self.authored, keyframes, robot, self.loop, self.source)

    @property
    def time_scale(self) -> float:
        """How much longer the clip plays than authored (1 = as written)."""
        return self.duration / float(self.authored[-1])

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def sample_times(self, rate: float = SAMPLES_PER_SECOND) -> np.ndarray:
        """An even grid over the clip, ends included."""
        return even_grid(self.duration, rate)

    def local_time(self, t: float) -> float:
        """Clip time for t seconds after the start: loops wrap, other clips hold their last pose."""
        if self.loop:
            return float(t % self.duration)
        return float(min(max(t, 0.0), self.duration))

    def state(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position, velocity and acceleration t seconds after the clip started."""
        if not self.loop and t >= self.duration:
            return self.keyframes[-1].copy(), np.zeros(len(self.joint_names)), np.zeros(len(self.joint_names))
        local = self.local_time(t)
        return self.curve(local), self.curve(local, 1), self.curve(local, 2)

    def sample(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(T, N) positions, velocities, accelerations and jerks at clip times inside [0, duration]."""
        times = np.asarray(times, dtype=float)
        return self.curve(times), self.curve(times, 1), self.curve(times, 2), self.curve(times, 3)


def motions_folder() -> Path:
    """The shipped clips."""
    with resources.as_file(resources.files("masquerade") / "data" / "motions") as path:
        return path


def load_clip(path: Path, robot: RobotModel) -> Clip:
    """Read a clip file for this robot: unknown joints and positions outside the limits are errors."""
    spec = load_model(ClipFile, path)
    names = robot.joint_names
    current = robot.rest_pose.copy()
    rows = []
    for index, frame in enumerate(spec.keyframes):
        for joint, value in frame.items():
            if joint == "t":
                continue
            if joint not in names:
                raise InputError(f"{path}: keyframes.{index}: {joint!r} is not a joint of robot {robot.name}")
            k = names.index(joint)
            if not robot.lower[k] <= value <= robot.upper[k]:
                raise InputError(
                    f"{path}: keyframes.{index}.{joint}: {value} outside [{robot.lower[k]}, {robot.upper[k]}]"
                )
            current[k] = value
        rows.append(current.copy())
    times = [frame["t"] for frame in spec.keyframes]
    if spec.loop:
        assert spec.duration is not None  # the model checked it
        times.append(spec.duration)
        rows.append(rows[0])
    try:
        return Clip.fit(spec.name, np.array(times), np.array(rows), robot, spec.loop, spec.source)
    except ValueError as error:
        raise InputError(f"{path}: {error}") from None


def load_clips(robot: RobotModel, folder: Path | None = None) -> dict[str, Clip]:
    """Every clip file (*.yaml) in a folder (default: the robot config's, else the shipped ones for
    the robot's name; none when there are none: the library solves its motions by IK)."""
    given = folder or robot.motions_path
    folder = given or motions_folder() / robot.name
    if not folder.is_dir():
        if given is None:
            return {}
        raise InputError(f"no motion clips for robot {robot.name!r}: {folder} is not a folder")
    clips = {}
    for path in sorted(folder.glob("*.yaml")):
        clip = load_clip(path, robot)
        clips[clip.name] = clip
    return clips


def override_clips(robot: RobotModel) -> dict[str, Clip]:
    """The motions the robot config's `motion_overrides` name, each from its clip file or retargeted
    from its BVH; a missing or bad file is one line naming the config field."""
    from masquerade.actions.retarget import retarget_bvh

    clips = {}
    for motion, override in robot.config.motion_overrides.items():
        kind, file = ("clip", override.clip) if override.clip is not None else ("bvh", override.bvh)
        assert file is not None  # the model takes exactly one
        field = f"{robot.config_path}: motion_overrides.{motion}.{kind}"
        path = robot.config_path.parent / file
        if not path.is_file():
            raise InputError(f"{field}: no such file {path}")
        try:
            clip = load_clip(path, robot) if kind == "clip" else retarget_bvh(path, robot, motion)[0]
        except (InputError, ValueError) as error:  # ValueError: a retargeted curve leaving the limits
            raise InputError(f"{field}: {error}") from None
        clips[motion] = dataclasses.replace(clip, name=motion)
    return clips


def clip_to_yaml(clip: Clip, robot_name: str) -> str:
    """A clip file with every joint in every keyframe (the output of retargeting)."""
    times, rows = clip.authored, clip.keyframes
    if clip.loop:
        times, rows = times[:-1], rows[:-1]
    frames = [
        {
            "t": round(float(t), 4),
            **{n: round(float(v), 4) for n, v in zip(clip.joint_names, row, strict=True)},
        }
        for t, row in zip(times, rows, strict=True)
    ]
    spec = ClipFile(name=clip.name, robot=robot_name, loop=clip.loop, source=clip.source, keyframes=frames)
    if clip.loop:
        spec = spec.model_copy(update={"duration": round(float(clip.authored[-1]), 4)})
    data = spec.model_dump(exclude_none=True)
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=200)


def save_clip(clip: Clip, robot_name: str, path: Path) -> None:
    atomic_write_text(path, clip_to_yaml(clip, robot_name))
