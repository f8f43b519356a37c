"""`masquerade bench`: every figure is there; its local server and timer do what they say."""

from __future__ import annotations

import asyncio
import io
import json
import random

import pytest
from rich.console import Console

from masquerade.evaluation.behavior_observer import trace_features
from masquerade.evaluation.bench import median_seconds
from masquerade.evaluation.cli import bench_table
from masquerade.evaluation.loopback_llm import LoopbackChatServer
from masquerade.evaluation.traces import Case, Choice, Trace
from masquerade.persona.llm import OpenAIChat, Request
from masquerade.vocabulary import default_vocabulary


def test_median_seconds_warms_up_once_then_times_every_batch():
    calls = []
    seconds = median_seconds(lambda: calls.append(1), batch=4, repeats=3)
    assert len(calls) == 1 + 4 * 3 and seconds >= 0.0


def test_local_server_answers_a_valid_instance_of_the_schema():
    schema = {
        "type": "object",
        "properties": {
            "motions": {"type": "array", "items": {"enum": ["a", "b", "c"]}, "minItems": 2, "maxItems": 2},
            "face": {"enum": ["smile", "angry"]},
        },
    }

    async def ask(url: str) -> str:
        llm = OpenAIChat(model="bench", base_url=url)
        try:
            return (await llm.complete(Request((("user", "pick"),), "pick", schema))).text
        finally:
            await llm.aclose()

    with LoopbackChatServer() as server:
        answer = json.loads(asyncio.run(ask(server.url)))
        again = json.loads(asyncio.run(ask(server.url)))
        assert server.requests == 2
    assert answer == again  # deterministic in the messages
    assert len(set(answer["motions"])) == 2 and set(answer["motions"]) <= {"a", "b", "c"}
    assert answer["face"] in ("smile", "angry")


@pytest.mark.slow
def test_bench_json_gives_every_figure(run_cli, shared_data):
    model = shared_data / "mediapipe" / "pose_landmarker_full.task"
    photo = shared_data / "video" / "tfjs_pose.jpg"
    code, out, err = run_cli(
        ["bench", "--json", "--quick", "--pose-model", str(model), "--pose-image", str(photo)]
    )
    assert code == 0, err
    figures = json.loads(out)
    assert figures["machine"]["cores"] >= 1 and figures["machine"]["python"]
    for table in ("engine_step_us_per_guest", "perception_us_per_person"):
        assert set(figures[table]) == {"1", "10", "100"} and all(v > 0 for v in figures[table].values())
    transition = figures["transition_ms"]
    assert 0 < transition["solve"] < transition["checked"]  # the check samples the solved way
    assert set(figures["simulation_speed_x_real_time"]) == {"1", "10"}
    assert all(v > 1 for v in figures["simulation_speed_x_real_time"].values())  # faster than real time
    batched, paper = figures["infusion"]["batched"], figures["infusion"]["paper"]
    assert all(row["calls"] == row["states"] + 3 for row in batched["personas"])  # the batched plan
    asked = len(default_vocabulary().possible_keys)  # |O|: the observations that can occur, and nobody
    assert all(
        row["calls"] == 2 + row["states"] * (1 + asked) for row in paper["personas"]
    )  # 2 + |s| + |s|·|O|
    slow = figures["infusion"]["latency_200ms"]
    assert set(slow["batched"]) == {"1", "8"} and set(slow["paper"]) == {"8"}
    one_at_a_time = slow["batched"]["1"]
    assert one_at_a_time["median_seconds"] >= 0.2 * one_at_a_time["median_calls"]  # each answer takes 200 ms
    mediapipe = figures["mediapipe"]
    if mediapipe["available"]:
        assert all(mediapipe[f"ms_per_frame_{people}"] > 0 for people in ("1", "1_default", "4"))
        assert mediapipe["found_1"] == mediapipe["found_1_default"] == 1  # the photo's one person
    else:
        assert "install masquerade[camera]" in mediapipe["reason"] or "no pose model" in mediapipe["reason"]
    printed = io.StringIO()
    Console(file=printed, width=200).print(bench_table(figures))  # what `bench` without --json prints
    assert "infusion, batched mode, 200 ms per answer, 8 in flight" in printed.getvalue()
    assert "MediaPipe pose" in printed.getvalue()


@pytest.mark.benchmark(group="recognition")
def test_bench_trace_features(benchmark):
    vocabulary = default_vocabulary()
    rng = random.Random(0)
    keys = vocabulary.observation_keys
    choices = tuple(
        Choice(
            i * 0.5,
            rng.choice(keys),
            "p",
            rng.choice(vocabulary.motion_names),
            rng.choice(vocabulary.face_names),
        )
        for i in range(500)
    )
    trace = Trace("minion", Case("x", "x", 0, "test"), choices, {"motion:teasing": 5.0}, {}, 10.0, 0.0)
    features = benchmark(trace_features, trace, vocabulary)
    assert features.shape == (13 * 25 + 25 + 13,)
