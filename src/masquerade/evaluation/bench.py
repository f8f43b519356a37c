"""`masquerade bench`: how fast each stage runs on this machine, as medians over repeated runs.

Figures: behaviour engine step per guest (1, 10, 100 guests), perception per person (1, 10, 100
people), one full-robot transition solve and the same transition planned as the player plans it
(the solve and its self-collision check), simulation speed (× real time) with 1 and 10 visitors,
persona infusion calls and seconds against a local OpenAI-compatible server (both modes), and
MediaPipe pose milliseconds per frame when mediapipe and its pose model are installed (the model is
never downloaded here; otherwise the figure is reported unavailable, with the reason).

Each figure is timed with `time.perf_counter` over a batch of calls, `repeats` times; the median
batch gives the figure. The machine is shared, so the header gives its load average too.
"""

from __future__ import annotations

import itertools
import math
import os
import platform
import random
import statistics
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np


@dataclass(frozen=True, slots=True)
class BenchConfig:
    """`quick` trims repeats and personas, for a smoke run; the full run stays under 3 minutes."""

    repeats: int = 5
    sim_seconds: float = 30.0
    infusion_personas: int = 10
    paper_personas: int = 4

    @classmethod
    def quick(cls) -> BenchConfig:
        return cls(repeats=3, sim_seconds=10.0, infusion_personas=2, paper_personas=1)


def median_seconds(call: Callable[[], object], batch: int, repeats: int) -> float:
    """Median over `repeats` batches of the seconds per call (one warm-up call first)."""
    call()
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        for _ in range(batch):
            call()
        times.append((time.perf_counter() - started) / batch)
    return statistics.median(times)


def machine() -> dict[str, Any]:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "load_average": [round(x, 2) for x in os.getloadavg()] if hasattr(os, "getloadavg") else None,
        "python": platform.python_version(),
        "numpy": np.__version__,
        "system": f"{platform.system()} {platform.release()}",
    }


# ---------------------------------------------------------------- stages


def bench_engine(config: BenchConfig) -> dict[str, float]:
    """µs per guest of one engine step (turn-taking + FSM); each guest's observation changes now and then."""
    from masquerade.behavior.engine import BehaviorEngine
    from masquerade.persona.presets import load_persona
    from masquerade.vocabulary import Guest, default_vocabulary

    vocabulary = default_vocabulary()
    database = load_persona("minion", vocabulary)
    observations = vocabulary.observations
    result = {}
    for guests in (1, 10, 100):
        rng = random.Random(guests)
        current = [rng.choice(observations) for _ in range(guests)]
        frames = []
        for _ in range(200):
            current = [o if rng.random() < 0.95 else rng.choice(observations) for o in current]
            frames.append(
                [Guest(str(i), o, rng.uniform(0.1, 2.0), rng.uniform(-1, 1)) for i, o in enumerate(current)]
            )
        engine = BehaviorEngine(database, rng=random.Random(0))
        clock = itertools.count()

        def step(
            engine: BehaviorEngine = engine, frames: list[list[Guest]] = frames, clock: Iterator[int] = clock
        ) -> None:
            i = next(clock)
            engine.step(i / 30.0, frames[i % len(frames)])

        result[str(guests)] = median_seconds(step, 200, config.repeats) / guests * 1e6
    return result


def standing_person(i: int, t: float) -> Any:
    """A full skeleton standing on a grid, swaying a little, with a waving right hand (the scene of
    the perception benchmark, here and in tests/perception)."""
    from masquerade.perception.skeleton import Skeleton

    x, y = 1.0 + 0.8 * (i % 10), -4.0 + 0.8 * (i // 10) + 0.05 * math.sin(t)
    wave = 0.1 * math.sin(12 * t + i)
    points = {
        "nose": (x - 0.1, y, 1.58),
        "left_eye": (x - 0.08, y + 0.03, 1.62),
        "right_eye": (x - 0.08, y - 0.03, 1.62),
        "left_ear": (x, y + 0.07, 1.6),
        "right_ear": (x, y - 0.07, 1.6),
        "left_shoulder": (x, y + 0.19, 1.42),
        "right_shoulder": (x, y - 0.19, 1.42),
        "left_elbow": (x, y + 0.22, 1.14),
        "right_elbow": (x, y - 0.4, 1.44),
        "left_wrist": (x, y + 0.22, 0.88),
        "right_wrist": (x, y - 0.4 + wave, 1.7),
        "left_hand": (x + 0.02, y + 0.22, 0.72),
        "right_hand": (x, y - 0.4 + 2 * wave, 1.88),
        "left_hip": (x, y + 0.09, 0.93),
        "right_hip": (x, y - 0.09, 0.93),
        "neck": (x, y, 1.45),
        "pelvis": (x, y, 0.95),
    }
    return Skeleton.from_points(None, points.items())


def bench_perception(config: BenchConfig) -> dict[str, float]:
    """µs per person of one perception update (tracking, features, curiosity), skeletons built beforehand."""
    from masquerade.perception.engine import Perception
    from masquerade.perception.skeleton import Frame

    result = {}
    for people in (1, 10, 100):
        skeletons = [tuple(standing_person(i, k / 30) for i in range(people)) for k in range(30)]
        perception = Perception()
        for k in range(30):
            perception.update(Frame(k / 30, skeletons[k]))
        clock = itertools.count(30)

        def step(
            perception: Perception = perception,
            skeletons: list[Any] = skeletons,
            clock: Iterator[int] = clock,
        ) -> None:
            k = next(clock)
            perception.update(Frame(k / 30, skeletons[k % 30]))

        batch = max(5, 300 // people)
        result[str(people)] = median_seconds(step, batch, config.repeats) / people * 1e6
    return result


def bench_transition(config: BenchConfig, library: Any) -> dict[str, float]:
    """ms of one full-robot jerk-limited solve from mid-motion to the start of another clip, and of the
    same transition as the player plans it (the solve and its check against the collision geometry)."""
    from masquerade.actions.transitions import RoutePlanner

    planner = RoutePlanner(library.robot)
    start = library.clip("wave_hand_big", 2).state(3.0)
    target = library.clip("cross_arms", 4).state(0.0)
    return {
        "solve": median_seconds(lambda: planner.transitions.plan(start, target), 20, config.repeats) * 1e3,
        "checked": median_seconds(lambda: planner.plan(start, target), 5, config.repeats) * 1e3,
    }


def bench_simulation(config: BenchConfig, library: Any) -> dict[str, float]:
    """× real time of the whole runtime (100 Hz control, 30 fps source) with 1 and 10 visitors."""
    from masquerade.perception.sources.scenario import Enter, Look, Scenario, SimSource, Visitor, Wave
    from masquerade.session import open_runtime

    seconds = config.sim_seconds
    speeds = {}
    rng = np.random.default_rng(1)
    visitors = [
        Visitor(
            id=f"v{i}",
            timeline=(
                Enter(
                    do="enter",
                    at=0.1 * i,
                    distance=float(rng.uniform(1, 3.5)),
                    heading=math.radians(-45 + 10 * i),
                ),
                Look(do="look", at=4.0),
                Wave(do="wave", at=5.0 + i, duration=seconds / 3),
            ),
        )
        for i in range(10)
    ]
    for count in (1, 10):
        scenario = Scenario(
            name=f"bench-{count}",
            duration=seconds,
            noise={"sigma": 0.005, "dropout": 0.01},
            visitors=visitors[:count],
        )
        runs = []
        for repeat in range(config.repeats):
            source = SimSource(scenario, np.random.default_rng(repeat))
            runtime = open_runtime(
                "minion", source, seed=repeat, library=library, source_name=f"sim:{scenario.name}"
            )
            started = time.perf_counter()
            end = runtime.run()
            runs.append(end / (time.perf_counter() - started))
        speeds[str(count)] = statistics.median(runs)
    return speeds


async def _infuse_once(
    name: str, mode: str, url: str, vocabulary: Any, concurrency: int = 4
) -> dict[str, Any]:
    """One build from scratch (no cache), timed; the client is closed in the loop that opened it."""
    from masquerade.persona.cache import AnswerCache
    from masquerade.persona.infuser import InfuseOptions, infuse_async, resolve_persona
    from masquerade.persona.llm import OpenAIChat

    llm = OpenAIChat(model="bench", base_url=url)
    started = time.perf_counter()
    try:
        options = InfuseOptions(mode=mode, concurrency=concurrency)  # type: ignore[arg-type]
        database, summary = await infuse_async(
            resolve_persona(name), vocabulary, llm, options, AnswerCache(None)
        )
    finally:
        await llm.aclose()
    seconds = time.perf_counter() - started
    return {"persona": name, "calls": summary.calls, "seconds": seconds, "states": len(database.states)}


def bench_infusion(config: BenchConfig) -> dict[str, Any]:
    """Calls and seconds per persona build against the local server, in batched and paper modes:
    at once (the infuser's own cost, default concurrency 4), then with 200 ms per answer at
    concurrency 1 and 8 (what a hosted model costs; paper mode only at 8, as one persona one call at
    a time would take over a minute)."""
    import asyncio

    from masquerade.evaluation.loopback_llm import LoopbackChatServer
    from masquerade.persona.presets import PRESETS
    from masquerade.vocabulary import default_vocabulary

    vocabulary = default_vocabulary()
    result: dict[str, Any] = {}

    def summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
        return {
            "personas": rows,
            "median_calls": statistics.median(r["calls"] for r in rows),
            "median_seconds": statistics.median(r["seconds"] for r in rows),
        }

    with LoopbackChatServer() as server:
        for mode, count in (("batched", config.infusion_personas), ("paper", config.paper_personas)):
            rows = [asyncio.run(_infuse_once(p.name, mode, server.url, vocabulary)) for p in PRESETS[:count]]
            result[mode] = summary(rows)
    slow: dict[str, Any] = {}
    with LoopbackChatServer(latency=0.2) as server:
        for mode, count, levels in (
            ("batched", config.infusion_personas, (1, 8)),
            ("paper", min(1, config.paper_personas), (8,)),
        ):
            slow[mode] = {
                str(level): summary(
                    [
                        asyncio.run(_infuse_once(p.name, mode, server.url, vocabulary, level))
                        for p in PRESETS[:count]
                    ]
                )
                for level in levels
            }
    result["latency_200ms"] = slow
    return result


POSE_FRAMES = 150  # of a --pose-image video: 5 s at 30 fps, tracked from frame to frame as a camera's are


def bench_mediapipe(config: BenchConfig, pose_model: Path | None, pose_image: Path | None) -> dict[str, Any]:
    """Pose milliseconds per frame, in VIDEO mode as a live camera runs it, over the frames of
    `pose_image` (a photo: its one frame again and again; a video: its first frames in turn): one
    person with `max_people` 1 and with the sources' default, four people (each frame tiled 2×2 at
    its size) with `max_people` 4; or why it cannot be measured here."""
    import importlib.util

    if importlib.util.find_spec("mediapipe") is None or importlib.util.find_spec("cv2") is None:
        return {"available": False, "reason": "mediapipe is not installed (install masquerade[camera])"}
    if pose_image is None:
        return {"available": False, "reason": "give --pose-image PHOTO (one person; tiled 2×2 for four)"}
    import cv2

    from masquerade.io import InputError
    from masquerade.perception.sources import DEFAULT_MAX_PEOPLE
    from masquerade.perception.sources.camera import PoseLandmarker

    capture = cv2.VideoCapture(str(pose_image))
    ones: list[np.ndarray] = []
    while len(ones) < POSE_FRAMES:
        ok, bgr = capture.read()
        if not ok:
            break
        ones.append(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB))
    capture.release()
    if not ones:
        raise InputError(f"{pose_image}: not an image or a video")
    fours = [np.vstack([np.hstack([one, one])] * 2) for one in ones]
    result: dict[str, Any] = {
        "available": True,
        "image": f"{ones[0].shape[1]}×{ones[0].shape[0]}",
        "frames": len(ones),
        "default_max_people": DEFAULT_MAX_PEOPLE,
    }
    for name, frames, max_people in (
        ("1", ones, 1),
        ("1_default", ones, DEFAULT_MAX_PEOPLE),
        ("4", fours, 4),
    ):
        found, seconds = _pose_timing(PoseLandmarker(pose_model, max_people), frames, config)
        result[f"ms_per_frame_{name}"] = seconds * 1000.0
        result[f"found_{name}"] = found
    return result


def _pose_timing(landmarker: Any, frames: list[np.ndarray], config: BenchConfig) -> tuple[int, float]:
    """People found in the first frame, and the median seconds per frame of showing the frames in
    turn (at 30 fps time stamps), a batch of at least one pass over them."""
    clock = itertools.count()

    def show() -> int:
        k = next(clock)
        return len(landmarker.detect(frames[k % len(frames)], k / 30))

    try:
        found = show()
        return found, median_seconds(show, max(10, len(frames)), config.repeats)
    finally:
        landmarker.close()


def run_bench(
    config: BenchConfig | None = None, pose_model: Path | None = None, pose_image: Path | None = None
) -> dict[str, Any]:
    """Every figure, with the machine it was measured on."""
    from masquerade.actions.library import load_library

    config = config or BenchConfig()
    started = time.perf_counter()
    library = load_library("default")
    figures: dict[str, Any] = {
        "machine": machine(),
        "repeats": config.repeats,
        "engine_step_us_per_guest": bench_engine(config),
        "perception_us_per_person": bench_perception(config),
        "transition_ms": bench_transition(config, library),
        "simulation_speed_x_real_time": bench_simulation(config, library),
        "infusion": bench_infusion(config),
        "mediapipe": bench_mediapipe(config, pose_model, pose_image),
    }
    figures["bench_seconds"] = time.perf_counter() - started
    return figures
