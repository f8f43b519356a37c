"""Calls and wall time against a local server with 50 ms latency per call, at concurrency 1 and 8.

The ratios are what is tested (calls in flight overlap); `masquerade bench` reports the figures at
the issue's 200 ms. Run with `pytest tests/persona/test_latency.py -s` to see the table.
"""

from __future__ import annotations

import time

import pytest

from masquerade.persona.cache import AnswerCache
from masquerade.persona.infuser import InfuseOptions, infuse, planned_calls
from masquerade.persona.llm import OpenAIChat
from masquerade.persona.presets import PRESETS

from .fake_llm import FakeLLMServer

LATENCY = 0.05


def measure(
    server: FakeLLMServer, persona: str, vocab, mode: str, concurrency: int
) -> tuple[int, int, float]:
    llm = OpenAIChat(model="fake-model", base_url=server.url)
    options = InfuseOptions(mode=mode, concurrency=concurrency)  # type: ignore[arg-type]
    started = time.perf_counter()
    result = infuse(persona, vocab, llm=llm, options=options, cache=AnswerCache(None))
    seconds = time.perf_counter() - started
    assert result.summary.calls == planned_calls(mode, len(result.database.states), 73)  # type: ignore[arg-type]
    return result.summary.calls, len(result.database.states), seconds


@pytest.mark.slow
def test_latency_of_both_modes_at_concurrency_1_and_8(vocab):
    rows = []
    with FakeLLMServer(latency=LATENCY) as server:
        for persona in [p.name for p in PRESETS]:
            for concurrency in (1, 8):
                rows.append(
                    (
                        "batched",
                        persona,
                        concurrency,
                        *measure(server, persona, vocab, "batched", concurrency),
                    )
                )
        for concurrency in (1, 8):
            rows.append(
                ("paper", "scrooge", concurrency, *measure(server, "scrooge", vocab, "paper", concurrency))
            )
    print(f"\n{'mode':<8} {'persona':<26} {'conc':>4} {'states':>6} {'calls':>6} {'seconds':>8}")
    for mode, persona, concurrency, calls, states, seconds in rows:
        print(f"{mode:<8} {persona:<26} {concurrency:>4} {states:>6} {calls:>6} {seconds:>8.2f}")
    paper = {row[2]: row for row in rows if row[0] == "paper"}
    assert paper[1][3] == paper[8][3]
    assert paper[1][5] >= paper[1][3] * LATENCY  # one call at a time
    assert paper[8][5] < paper[1][5] / 4  # eight in flight
    batched = {(row[1], row[2]): row[5] for row in rows if row[0] == "batched"}
    for persona in {row[1] for row in rows if row[0] == "batched"}:
        # motions, faces and the initial state come one after the other; the states' rows in parallel
        assert batched[persona, 8] < batched[persona, 1]
