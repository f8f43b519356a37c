"""`sim:SCENARIO`: scripted visitors on a timeline, rendered as skeletons in the robot base frame.

A scenario (YAML, a pydantic model with a JSON Schema: `masquerade schema scenario`) lists visitors
who enter from a side, walk to a spot, look at the robot or turn away, raise or wave a hand, and
leave; several at once. Keypoint noise and dropouts are drawn per frame from a generator seeded by
the scenario (or an injected one), so a frame is the same however the runtime steps through time;
`gaps` are stretches without frames, for testing the runtime's watchdog.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from masquerade.io import InputError, load_model
from masquerade.perception.skeleton import Frame, Skeleton

# Bounds that keep a typo from running forever or putting someone out of sight: no scenario lasts
# beyond a day, and no camera sees a person 20 m away.
MAX_SECONDS = 86_400.0
MAX_DISTANCE = 20.0
_STRICT = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)

Hand = Literal["left", "right", "both"]
Side = Literal["left", "right"]


class _Action(BaseModel):
    model_config = _STRICT
    at: float = Field(
        ge=0, le=MAX_SECONDS, description="When the action starts (s from the scenario's start)."
    )


class Enter(_Action):
    """Walk in from a side of the robot's view to a spot `distance` m away at `heading` rad."""

    do: Literal["enter"] = "enter"
    side: Side = "left"
    distance: float = Field(2.0, gt=0, le=MAX_DISTANCE)
    heading: float = Field(
        0.0, ge=-math.pi / 2, le=math.pi / 2, description="Radians, REP-103: 0 ahead, positive left."
    )
    duration: float = Field(3.0, gt=0, le=MAX_SECONDS)


class WalkTo(_Action):
    """Walk to another spot, facing the way they walk."""

    do: Literal["walk_to"] = "walk_to"
    distance: float = Field(gt=0, le=MAX_DISTANCE)
    heading: float = Field(0.0, ge=-math.pi / 2, le=math.pi / 2, description="Radians, as for enter.")
    duration: float = Field(2.0, gt=0, le=MAX_SECONDS)


class Look(_Action):
    """Face the robot."""

    do: Literal["look"] = "look"


class TurnAway(_Action):
    """Turn `angle` rad away from the robot (positive: to their left)."""

    do: Literal["turn_away"] = "turn_away"
    angle: float = Field(math.pi / 2, ge=-math.pi, le=math.pi)


class RaiseHand(_Action):
    """Hold a hand (or both) up, still."""

    do: Literal["raise_hand"] = "raise_hand"
    hand: Hand = "right"
    duration: float = Field(2.0, gt=0, le=MAX_SECONDS)


class Wave(_Action):
    """Wave a raised hand (or both)."""

    do: Literal["wave"] = "wave"
    hand: Hand = "right"
    duration: float = Field(2.0, gt=0, le=MAX_SECONDS)


class Leave(_Action):
    """Walk out of view to a side and disappear."""

    do: Literal["leave"] = "leave"
    side: Side = "right"
    duration: float = Field(3.0, gt=0, le=MAX_SECONDS)


Action = Annotated[Enter | WalkTo | Look | TurnAway | RaiseHand | Wave | Leave, Field(discriminator="do")]


class Visitor(BaseModel):
    """One scripted person: a timeline that starts with `enter` and may end with `leave`."""

    model_config = _STRICT
    id: str | None = Field(None, description="Track id the source reports (default: v1, v2, ... by order).")
    height: float = Field(1.70, ge=0.5, le=2.5, description="Body height (m); the skeleton scales with it.")
    timeline: tuple[Action, ...] = Field(min_length=1)

    @model_validator(mode="after")
    def _ordered(self) -> Visitor:
        if self.timeline[0].do != "enter":
            raise ValueError("a visitor's timeline starts with 'enter'")
        times = [a.at for a in self.timeline]
        if times != sorted(times):
            raise ValueError("timeline actions must be in order of 'at'")
        for action in self.timeline[1:]:
            if action.do == "enter":
                raise ValueError("a visitor enters once (use a second visitor to come back)")
        leaves = [i for i, a in enumerate(self.timeline) if a.do == "leave"]
        if leaves and leaves[0] != len(self.timeline) - 1:
            raise ValueError("nothing can follow 'leave'")
        walking_until = -math.inf
        for action in self.timeline:
            if isinstance(action, Enter | WalkTo | Leave):
                if action.at < walking_until - 1e-9:
                    raise ValueError(f"'{action.do}' at {action.at} s starts before the walk before it ends")
                walking_until = action.at + action.duration
        return self


class Noise(BaseModel):
    model_config = _STRICT
    sigma: float = Field(0.0, ge=0, le=0.5, description="Standard deviation of keypoint noise (m).")
    dropout: float = Field(0.0, ge=0, le=1, description="Probability that a keypoint is missing in a frame.")


class Gap(BaseModel):
    """A stretch with no frames at all (a camera hiccup)."""

    model_config = _STRICT
    start: float = Field(ge=0, le=MAX_SECONDS)
    end: float = Field(gt=0, le=MAX_SECONDS)

    @model_validator(mode="after")
    def _positive(self) -> Gap:
        if self.end <= self.start:
            raise ValueError("a gap ends after it starts")
        return self


class Scenario(BaseModel):
    """Scripted visitors in front of the robot, for `sim:FILE.yaml` or `sim:NAME` (shipped scenarios)."""

    model_config = _STRICT
    name: str = Field(min_length=1)
    description: str = ""
    frame_rate: float = Field(30.0, gt=0, le=240)
    duration: float | None = Field(
        None, gt=0, le=MAX_SECONDS, description="Seconds (default: a second after the last action)."
    )
    report_ids: bool = Field(
        True, description="Give track ids like a ZED camera; false tests id-less tracking."
    )
    seed: int = 0
    noise: Noise = Field(default_factory=Noise)
    gaps: tuple[Gap, ...] = ()
    visitors: tuple[Visitor, ...] = ()

    @model_validator(mode="after")
    def _distinct_ids(self) -> Scenario:
        ids = self.track_ids()
        repeated = sorted({i for i in ids if ids.count(i) > 1})
        if repeated:
            raise ValueError(f"two visitors share the id {repeated[0]!r}; give each their own")
        return self

    def track_ids(self) -> list[str]:
        """Each visitor's track id: their own, or v1, v2, ... by order."""
        return [v.id or f"v{i + 1}" for i, v in enumerate(self.visitors)]

    def end_time(self) -> float:
        if self.duration is not None:
            return self.duration
        ends = [a.at + getattr(a, "duration", 0.0) for v in self.visitors for a in v.timeline]
        return max(ends, default=0.0) + 1.0


# The side points where visitors come from and go to: at the edge of a camera's view.
_SIDE_DISTANCE = 4.5
_SIDE_HEADING = math.radians(70.0)
_WALK_HZ = 0.9  # steps per second of each arm's swing
_WAVE_HZ = 2.0
_RAISE_SECONDS = 0.8
_HAND_LENGTH = 0.18  # wrist to fingertips (m)  # to raise or lower a hand


@dataclass(frozen=True, slots=True)
class _Walk:
    start: float
    end: float
    origin: tuple[float, float]
    target: tuple[float, float]


@dataclass(frozen=True, slots=True)
class _Arms:
    start: float
    end: float
    hand: str
    waving: bool


class _Body:
    """A visitor's timeline compiled to functions of time."""

    def __init__(self, visitor: Visitor, person_id: str) -> None:
        self.id = person_id
        self.scale = visitor.height / 1.70
        self.walks: list[_Walk] = []
        self.arms: list[_Arms] = []
        self.turns: list[tuple[float, float]] = []  # (time, offset from facing the robot, rad)
        self.enter = visitor.timeline[0].at
        self.exit = math.inf
        position = (0.0, 0.0)
        for action in visitor.timeline:
            if isinstance(action, Enter):
                side = _side_point(action.side)
                position = _floor_point(action.distance, action.heading)
                self.walks.append(_Walk(action.at, action.at + action.duration, side, position))
            elif isinstance(action, WalkTo):
                target = _floor_point(action.distance, action.heading)
                self.walks.append(_Walk(action.at, action.at + action.duration, position, target))
                position = target
            elif isinstance(action, Leave):
                self.walks.append(
                    _Walk(action.at, action.at + action.duration, position, _side_point(action.side))
                )
                self.exit = action.at + action.duration
            elif isinstance(action, Look):
                self.turns.append((action.at, 0.0))
            elif isinstance(action, TurnAway):
                self.turns.append((action.at, action.angle))
            else:
                self.arms.append(
                    _Arms(action.at, action.at + action.duration, action.hand, isinstance(action, Wave))
                )
        self.turn_times = [time for time, _ in self.turns]

    def present(self, t: float) -> bool:
        return self.enter <= t < self.exit

    def keypoints(self, t: float) -> dict[str, tuple[float, float, float]]:
        s = self.scale
        walk = next((w for w in self.walks if w.start <= t < w.end), None)
        if walk is not None:
            u = (t - walk.start) / (walk.end - walk.start)
            x = walk.origin[0] + u * (walk.target[0] - walk.origin[0])
            y = walk.origin[1] + u * (walk.target[1] - walk.origin[1])
            yaw = math.atan2(walk.target[1] - walk.origin[1], walk.target[0] - walk.origin[0])
        else:
            last = max((w for w in self.walks if w.end <= t), key=lambda w: w.end)
            x, y = last.target
            # Standing: face the robot, turned by the latest look/turn_away since their last walk began.
            i = bisect_right(self.turn_times, t) - 1
            offset = self.turns[i][1] if i >= 0 and self.turns[i][0] >= last.start else 0.0
            yaw = math.atan2(-y, -x) + offset
        # Body in the visitor's own frame: x forward, y left, z up (metres for a 1.70 m adult).
        local = {
            "pelvis": (0.0, 0.0, 0.95),
            "left_hip": (0.0, 0.09, 0.93),
            "right_hip": (0.0, -0.09, 0.93),
            "neck": (0.0, 0.0, 1.45),
            "left_shoulder": (0.0, 0.19, 1.42),
            "right_shoulder": (0.0, -0.19, 1.42),
            "nose": (0.10, 0.0, 1.58),
            "left_eye": (0.08, 0.032, 1.62),
            "right_eye": (0.08, -0.032, 1.62),
            "left_ear": (0.0, 0.075, 1.60),
            "right_ear": (0.0, -0.075, 1.60),
        }
        for side, sign in (("left", 1.0), ("right", -1.0)):
            shoulder = local[f"{side}_shoulder"]
            swing = (
                0.35 * math.sin(2 * math.pi * _WALK_HZ * t + (0 if sign > 0 else math.pi)) if walk else 0.0
            )
            elbow = (shoulder[0] + 0.28 * math.sin(swing), shoulder[1] + sign * 0.03, shoulder[2] - 0.28)
            wrist = (elbow[0] + 0.26 * math.sin(1.3 * swing) + 0.02, elbow[1], elbow[2] - 0.26)
            pose = next((a for a in self.arms if a.start <= t < a.end and a.hand in (side, "both")), None)
            if pose is not None:
                # Arms move, they do not jump: blend in and out of the raised pose.
                blend = min(1.0, (t - pose.start) / _RAISE_SECONDS, (pose.end - t) / _RAISE_SECONDS)
                up_elbow = (shoulder[0] + 0.05, shoulder[1] + sign * 0.22, shoulder[2] + 0.02)
                angle = 0.5 * math.sin(2 * math.pi * _WAVE_HZ * (t - pose.start)) if pose.waving else 0.0
                up_wrist = (
                    up_elbow[0],
                    up_elbow[1] + sign * 0.26 * math.sin(angle),
                    up_elbow[2] + 0.26 * math.cos(angle),
                )
                elbow = _lerp(elbow, up_elbow, blend)
                wrist = _lerp(wrist, up_wrist, blend)
            local[f"{side}_elbow"] = elbow
            local[f"{side}_wrist"] = wrist
            forearm = math.dist(elbow, wrist)
            local[f"{side}_hand"] = _lerp(wrist, elbow, -_HAND_LENGTH / forearm)  # on along the forearm
        cos, sin = math.cos(yaw), math.sin(yaw)
        return {
            name: (x + s * (cos * px - sin * py), y + s * (sin * px + cos * py), s * pz)
            for name, (px, py, pz) in local.items()
        }


def _lerp(
    a: tuple[float, float, float], b: tuple[float, float, float], u: float
) -> tuple[float, float, float]:
    return (a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]))


def _floor_point(distance: float, heading: float) -> tuple[float, float]:
    return (distance * math.cos(heading), distance * math.sin(heading))


def _side_point(side: str) -> tuple[float, float]:
    return _floor_point(_SIDE_DISTANCE, _SIDE_HEADING if side == "left" else -_SIDE_HEADING)


class SimSource:
    """Frames of a scenario at its frame rate; `read(t)` gives the newest frame at or before t."""

    blocking = False

    def __init__(self, scenario: Scenario, rng: np.random.Generator | None = None) -> None:
        self.scenario = scenario
        self.frame_rate = scenario.frame_rate
        self.duration: float | None = scenario.end_time()
        self._seed = int(rng.integers(2**63)) if rng is not None else scenario.seed
        self._bodies = [
            _Body(v, person_id) for v, person_id in zip(scenario.visitors, scenario.track_ids(), strict=True)
        ]
        self._last = -1

    def frame(self, index: int) -> Frame:
        """Frame number `index` (t = index / frame_rate), the same every time it is asked for."""
        t = index / self.frame_rate
        noise = self.scenario.noise
        rng = np.random.default_rng([self._seed, index])
        skeletons = []
        for body in self._bodies:
            if not body.present(t):
                continue
            points = body.keypoints(t)
            names = list(points)
            xyz = np.array([points[n] for n in names])
            if noise.sigma > 0:
                xyz = xyz + rng.normal(0.0, noise.sigma, xyz.shape)
            keep = rng.random(len(names)) >= noise.dropout if noise.dropout > 0 else np.ones(len(names), bool)
            # rows as lists of floats: numpy's scalars would cost from_points a conversion each
            kept = [(n, p) for n, p, k in zip(names, xyz.tolist(), keep, strict=True) if k]
            skeletons.append(Skeleton.from_points(body.id if self.scenario.report_ids else None, kept))
        return Frame(t, tuple(skeletons))

    def read(self, t: float) -> Frame | None:
        index = math.floor(t * self.frame_rate + 1e-6)  # a clock a hair early still gets its frame
        if index <= self._last or (self.duration is not None and t >= self.duration):
            return None
        self._last = index
        frame_t = index / self.frame_rate
        if any(gap.start <= frame_t < gap.end for gap in self.scenario.gaps):
            return None
        return self.frame(index)

    def close(self) -> None:
        self._bodies = []


def shipped_scenarios() -> list[str]:
    """Names of the scenarios in masquerade/data/scenarios."""
    folder = resources.files("masquerade") / "data" / "scenarios"
    return sorted(p.name.removesuffix(".yaml") for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_scenario(argument: str) -> Scenario:
    """A scenario file, or the name of a shipped one (`greeting`, `cafe`, ...)."""
    path = Path(argument)
    if path.suffix in (".yaml", ".yml", ".json") or path.exists():
        return load_model(Scenario, path)
    if argument not in shipped_scenarios():
        raise InputError(
            f"no scenario {argument!r}: give a YAML file or one of {', '.join(shipped_scenarios())}"
        )
    with resources.as_file(resources.files("masquerade") / "data" / "scenarios" / f"{argument}.yaml") as file:
        return load_model(Scenario, file)


def open_scenario(argument: str, *, rng: np.random.Generator | None = None, **_: object) -> SimSource:
    if not argument:
        raise InputError(
            f"sim needs a scenario: sim:FILE.yaml or sim:NAME ({', '.join(shipped_scenarios())})"
        )
    return SimSource(load_scenario(argument), rng)
