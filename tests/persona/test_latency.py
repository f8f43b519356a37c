"""Calls in flight against a local server with 50 ms latency per call, at concurrency 1 and 8.

What is tested is how many calls the server answers at once (never more than asked, and the batched
rows and the paper's pairs in parallel); wall times are printed, not asserted: `masquerade bench`
reports them at the issue's 200 ms. Run with `pytest tests/persona/test_latency.py -s` for the table.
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
) -> tuple[int, int, float, int]:
    server.peak_in_flight = 0
    llm = OpenAIChat(model="fake-model", base_url=server.url)
    options = InfuseOptions(mode=mode, concurrency=concurrency)  # type: ignore[arg-type]
    started = time.perf_counter()
    result = infuse(persona, vocab, llm=llm, options=options, cache=AnswerCache(None))
    seconds = time.perf_counter() - started
    assert result.summary.calls == planned_calls(mode, len(result.database.states), len(vocab.possible_keys))  # type: ignore[arg-type]
    return result.summary.calls, len(result.database.states), seconds, server.peak_in_flight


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
    print(f"\n{'mode':<8} {'persona':<26} {'conc':>4} {'states':>6} {'calls':>6} {'seconds':>8} {'peak':>4}")
    for mode, persona, concurrency, calls, states, seconds, peak in rows:
        print(f"{mode:<8} {persona:<26} {concurrency:>4} {states:>6} {calls:>6} {seconds:>8.2f} {peak:>4}")
    for mode, _, concurrency, _, _, _, peak in rows:
        assert peak <= concurrency, "never more calls in flight than asked for"
        if concurrency == 8:
            # batched: the states' rows overlap; paper: many (state, observation) pairs at once
            assert peak >= (2 if mode == "batched" else 4)
        else:
            assert peak == 1
