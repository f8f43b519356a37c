"""The library's full check: every variant and every transition the paper defines, against the limits.

Variants are checked from their analytic derivatives at the control rate and for self-collision;
transitions start at each whole second of each variant and go to the start of every other motion
in the same yaw variant (as the paper's in-betweening does), planned as the player plans them (the
direct way, or a detour where it touches the body), checked from ruckig's position extrema, its
states at the control rate and the jerk of successive accelerations, and for self-collision. A
person's next reaction can come while the robot is still on its way, and the player plans from
there too: every `MIDWAY_EVERY`th transition is also left half way, for the start of a third motion.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from masquerade.actions.clips import Clip
from masquerade.actions.library import ActionLibrary, sampled_collisions
from masquerade.actions.robot import RobotModel
from masquerade.actions.stage import AT_ONCE
from masquerade.actions.transitions import Playing, Route, RoutePlanner, Transition, route_collisions

TOLERANCE = 1e-6  # relative slack for floating-point rounding at a limit
MIDWAY_EVERY = 4  # of the transitions, those also left half way (checked the same way)


@dataclass(frozen=True)
class CheckReport:
    clips: int
    variants: int
    transitions: int
    violations: int
    collisions: int
    repairs: int
    detours: int = 0  # transitions that do not take the direct way (round the body, or later)
    deferred: int = 0  # transitions searched longer than a motion's way gets at once (start plan_lead later)
    from_ways: int = 0  # transitions planned from half way along one (their problems counted too)
    plan_ms: dict[str, float] = field(default_factory=dict)  # what planning one transition took
    problems: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        return {
            "clips": self.clips,
            "variants": self.variants,
            "transitions": self.transitions,
            "violations": self.violations,
            "collisions": self.collisions,
            "repairs": self.repairs,
            "detours": self.detours,
            "deferred": self.deferred,
            "from_ways": self.from_ways,
            "plan_ms": self.plan_ms,
            "problems": list(self.problems),
        }


def limit_problems(
    robot: RobotModel,
    positions: np.ndarray,
    velocities: np.ndarray,
    accelerations: np.ndarray,
    jerks: np.ndarray,
) -> list[str]:
    """Which limits (T, N) samples break, as 'quantity joint' strings."""
    problems = []
    low, high = robot.lower - TOLERANCE, robot.upper + TOLERANCE
    bad = np.any((positions < low) | (positions > high), axis=0)
    problems += [f"position {n}" for n, b in zip(robot.joint_names, bad, strict=True) if b]
    for quantity, values, limit in (
        ("velocity", velocities, robot.max_velocity),
        ("acceleration", accelerations, robot.max_acceleration),
        ("jerk", jerks, robot.max_jerk),
    ):
        bad = np.any(np.abs(values) > limit * (1 + TOLERANCE) + TOLERANCE, axis=0)
        problems += [f"{quantity} {n}" for n, b in zip(robot.joint_names, bad, strict=True) if b]
    return problems


def transition_problems(robot: RobotModel, transition: Route | Transition, rate: float) -> list[str]:
    """Limits a transition breaks: exact position extrema, then p, v, a at the rate and jerk between."""
    low, high = transition.position_range()
    bad = (low < robot.lower - TOLERANCE) | (high > robot.upper + TOLERANCE)
    problems = [f"position {n}" for n, b in zip(robot.joint_names, bad, strict=True) if b]
    times = np.linspace(0.0, transition.duration, round(transition.duration * rate) + 1)
    states = [transition.state(t) for t in times]
    positions, velocities, accelerations = (np.array([s[k] for s in states]) for k in range(3))
    # a step's mean jerk is at most its peak jerk: a mean above the limit is a break
    jerks = np.diff(accelerations, axis=0) / np.diff(times)[:, None]
    return problems + limit_problems(robot, positions, velocities, accelerations, jerks)


def check_library(library: ActionLibrary, control_rate: float = 100.0) -> CheckReport:
    """Every variant (limits at the control rate, self-collision) and every transition the paper defines."""
    robot = library.robot
    problems: list[str] = []
    violations = collisions = transitions = detours = deferred = 0
    plan_seconds: list[float] = []
    for (motion, index), clip in library.variants.items():
        found = limit_problems(robot, *clip.sample(clip.sample_times(control_rate)))
        touching = sampled_collisions(robot, clip)
        violations += bool(found)
        collisions += bool(touching)
        problems += [f"{motion}[{index}]: {p}" for p in found]
        problems += [f"{motion}[{index}]: {a} touches {b} at {t:.2f} s" for t, a, b in touching[:1]]
    planner = RoutePlanner(robot, control_rate)
    names = library.motion_names
    from_ways = 0

    def checked(name: str, route: Route) -> None:
        nonlocal violations, collisions
        found = transition_problems(robot, route, control_rate)
        touching = route_collisions(robot, route)
        violations += bool(found)
        collisions += bool(touching)
        problems.extend(f"{name}: {p}" for p in found)
        problems.extend(f"{name}: {a} touches {b} at {t:.2f} s" for t, a, b in touching[:1])

    for index in range(len(library.yaw_offsets)):
        for source in names:
            clip = library.clip(source, index)
            for second in range(int(clip.duration) + 1):
                start = clip.state(float(second))
                for target in names:
                    if target == source:
                        continue
                    began = time.perf_counter()  # the stage searches as a motion is chosen: its cost
                    goal = library.clip(target, index)
                    planning = planner.planning(start, goal.state(0.0), (Playing(clip), second))
                    deferred += not planning.found_within(AT_ONCE)
                    transition = planning.finish()
                    plan_seconds.append(time.perf_counter() - began)
                    detours += len(transition.legs) > 1
                    name = f"{source}@{second}s->{target}[{index}]"
                    checked(name, transition)
                    if transitions % MIDWAY_EVERY == 0 and transition.touching is None:
                        after = names[(names.index(target) + 1) % len(names)]
                        at = transition.duration / 2
                        onward = planner.plan(
                            transition.state(at),
                            library.clip(after, index).state(0.0),
                            (Playing(goal, transition), at),
                        )
                        from_ways += 1
                        checked(f"{name}@{at:.2f}s->{after}", onward)
                    transitions += 1
    return CheckReport(
        clips=len(library.clips),
        variants=len(library.variants),
        transitions=transitions,
        violations=violations,
        collisions=collisions,
        repairs=len(library.repairs),
        detours=detours,
        deferred=deferred,
        from_ways=from_ways,
        plan_ms=_milliseconds(plan_seconds),
        problems=tuple(problems),
    )


def _milliseconds(seconds: list[float]) -> dict[str, float]:
    """Median, 95th percentile and most of some durations, in ms (none for none)."""
    if not seconds:
        return {}
    median, p95 = np.percentile(seconds, [50, 95]) * 1e3
    return {"median": float(median), "p95": float(p95), "max": max(seconds) * 1e3}


def export_rows(
    library: ActionLibrary, source: str, target: str, yaw_index: int, start: float, rate: float
) -> tuple[np.ndarray, np.ndarray]:
    """Times and (T, N) positions: `source` from its start to `start` s, the transition, then `target`."""
    first: Clip = library.clip(source, yaw_index)
    second: Clip = library.clip(target, yaw_index)
    transition = RoutePlanner(library.robot, rate).plan(
        first.state(start), second.state(0.0), (Playing(first), start)
    )
    total = start + transition.duration + second.duration
    times = np.arange(round(total * rate) + 1) / rate
    rows = []
    for t in times:
        if t < start:
            rows.append(first.state(t)[0])
        elif t < start + transition.duration:
            rows.append(transition.state(t - start)[0])
        else:
            rows.append(second.state(t - start - transition.duration)[0])
    return times, np.array(rows)
