"""The LLM pipeline against a local OpenAI-compatible server on a real socket (the SDK unpatched)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from masquerade.behavior.database import find_problems
from masquerade.cli import main
from masquerade.persona.cache import AnswerCache
from masquerade.persona.infuser import InfuseOptions, Infusion, infuse, planned_calls
from masquerade.persona.llm import LLMError, OpenAIChat, RetryPolicy
from masquerade.vocabulary import Vocabulary

from .conftest import RecordedSleep
from .fake_llm import FakeLLMServer

OBSERVATIONS = 61  # asked about: the 72 less the 12 impossible, and nobody


def run_cli(args: list[str]) -> int:
    """`masquerade ARGS` in-process; its exit status (typer exits even on success)."""
    try:
        main(args)
    except SystemExit as exited:
        return int(exited.code or 0)
    return 0


def chat(server: FakeLLMServer, sleep: RecordedSleep, **options: object) -> OpenAIChat:
    return OpenAIChat(model="fake-model", base_url=server.url, sleep=sleep, **options)  # type: ignore[arg-type]


def build(
    server: FakeLLMServer,
    sleep: RecordedSleep,
    vocab: Vocabulary,
    cache: AnswerCache,
    persona: str = "scrooge",
    **options: object,
) -> Infusion:
    return infuse(persona, vocab, llm=chat(server, sleep), options=InfuseOptions(**options), cache=cache)  # type: ignore[arg-type]


@pytest.mark.parametrize(("mode", "concurrency"), [("batched", 1), ("batched", 4), ("paper", 8)])
def test_builds_a_valid_database_with_the_formula_s_calls(server, sleep, vocab, tmp_path, mode, concurrency):
    result = build(server, sleep, vocab, AnswerCache(tmp_path), mode=mode, concurrency=concurrency)
    database = result.database
    assert find_problems(database, vocab) == []
    states = len(database.states)
    assert 4 <= states <= 6
    assert [s.name for s in database.states] == [s.motion for s in database.states]
    expected = planned_calls(mode, states, OBSERVATIONS)
    assert expected == (2 + states + states * OBSERVATIONS if mode == "paper" else states + 3)
    assert server.requests == result.summary.calls == database.provenance.calls == expected
    assert result.summary.cached == 0 and result.summary.retries == 0
    assert result.summary.tokens_in > 0 and database.provenance.tokens_out == result.summary.tokens_out
    assert database.provenance.backend == "openai" and database.provenance.mode == mode
    extra = database.provenance.model_extra or {}
    assert extra["structured_output"] is True and set(extra["prompts"]) >= {"motions", "transitions"}


def test_a_second_run_makes_no_calls_and_gives_the_same_database(server, sleep, vocab, tmp_path):
    first = build(server, sleep, vocab, AnswerCache(tmp_path), mode="paper", concurrency=8)
    made = server.requests
    second = build(server, sleep, vocab, AnswerCache(tmp_path), mode="paper", concurrency=8)
    assert server.requests == made
    assert second.summary.calls == 0 and second.summary.cached == first.summary.calls
    assert second.database.transitions == first.database.transitions
    assert second.database.states == first.database.states


def test_a_run_killed_halfway_resumes_where_it_stopped(server, sleep, vocab, tmp_path):
    cache_dir, output = tmp_path / "cache", tmp_path / "scrooge.json"
    server.fail_after = 50
    llm = chat(server, sleep, retry=RetryPolicy(attempts=3))
    with pytest.raises(LLMError, match="no answer after 3 attempts"):
        infuse(
            "scrooge",
            vocab,
            llm=llm,
            options=InfuseOptions(mode="paper", concurrency=4),
            cache=AnswerCache(cache_dir),
        )
    assert not output.exists()
    kept = len(AnswerCache(cache_dir))
    assert 50 - 4 <= kept <= 50  # every answer that arrived (up to 4 were in flight when it failed)
    server.fail_after = None
    before = server.requests
    resumed = build(server, sleep, vocab, AnswerCache(cache_dir), mode="paper", concurrency=4)
    total = planned_calls("paper", len(resumed.database.states), OBSERVATIONS)
    assert resumed.summary.cached == kept
    assert resumed.summary.calls == server.requests - before == total - kept
    assert find_problems(resumed.database, vocab) == []


def test_rate_limits_errors_drops_garbage_and_wrong_names_still_end_in_a_valid_database(
    server, sleep, vocab, tmp_path
):
    # one fault per step: the motion call is retried three times, then each later step is repaired once
    server.faults.extend(
        ["429", "500", "drop", "ok", "garbage", "ok", "oov", "ok", "truncate", "ok", "fenced"]
    )
    result = build(server, sleep, vocab, AnswerCache(tmp_path), mode="batched", concurrency=1)
    assert find_problems(result.database, vocab) == []
    planned = planned_calls("batched", len(result.database.states), OBSERVATIONS)
    assert result.summary.retries == 3  # 429, 500, dropped connection
    assert result.summary.repairs == 3  # garbage, a name outside the vocabulary, a cut-off answer
    assert server.requests == planned + 6
    assert sleep.delays == [2.0, 2.0, 4.0]  # Retry-After: 2, then backoff 1·2^1, 1·2^2
    repairs = [b["messages"][-1]["content"] for b in server.bodies if len(b["messages"]) > 2]
    # the initial state's answer names a motion outside the states: pydantic's message, in one line
    assert any(
        text.startswith("That answer is not valid: initial_state: Input should be")
        and "(got 'dance')" in text
        for text in repairs
    )
    assert any("not JSON" in text for text in repairs) and any("cut off" in text for text in repairs)


def test_a_model_that_keeps_answering_outside_the_vocabulary_fails_with_one_clear_error(
    server, sleep, vocab, tmp_path
):
    server.faults.extend(["oov"] * 3)
    with pytest.raises(LLMError) as raised:
        build(server, sleep, vocab, AnswerCache(tmp_path))
    message = str(raised.value)
    assert "motions: no valid answer after 3 tries" in message and "motions.0: Input should be" in message
    assert "(got 'dance')" in message and "\n" not in message


def test_a_server_refusing_json_schema_gets_a_short_plain_json_line_and_the_prompt_suffices(
    server, sleep, vocab, tmp_path
):
    server.refuse_schema = True
    llm = chat(server, sleep)
    result = infuse(
        "minion", vocab, llm=llm, options=InfuseOptions(mode="batched"), cache=AnswerCache(tmp_path)
    )
    assert find_problems(result.database, vocab) == []
    assert llm.structured is False
    assert server.requests == planned_calls("batched", len(result.database.states), OBSERVATIONS) + 1
    refused, retried = (body["messages"][-1]["content"] for body in server.bodies[:2])
    assert "response_format" in server.bodies[0] and "response_format" not in server.bodies[1]
    added = retried.removeprefix(refused)
    assert added != retried and added.count("\n") == 2 and len(added) < 200 and "schema" not in added
    assert all("response_format" not in body for body in server.bodies[1:])


def test_a_hanging_server_times_out_and_is_retried(server, sleep, vocab, tmp_path):
    server.hang_seconds = 2.5
    server.faults.append("hang")
    llm = chat(server, sleep, timeout=1.0)  # generous: the shared test machine may be slow
    result = infuse("spock", vocab, llm=llm, options=InfuseOptions(), cache=AnswerCache(tmp_path))
    assert find_problems(result.database, vocab) == []
    assert result.summary.retries >= 1 and sleep.delays[0] == 1.0


def test_samples_become_probability_rows(server, sleep, vocab, tmp_path):
    result = build(server, sleep, vocab, AnswerCache(tmp_path), samples=3, temperature=0.7, seed=1)
    database = result.database
    assert find_problems(database, vocab) == []
    states = len(database.states)
    assert result.summary.calls == planned_calls("batched", states, OBSERVATIONS, samples=3) == 3 + 3 * states
    rows = [
        row
        for by_state in database.transitions.values()
        for row in by_state.values()
        if isinstance(row, dict)
    ]
    assert rows, "three different answers per pair should give stochastic rows"
    allowed = {round(1 / 3, 6), round(2 / 3, 6), 0.333334}
    assert all(set(row.values()) <= allowed for row in rows)


def test_cli_with_a_server_writes_the_database_and_never_shows_the_key(
    server, tmp_path, monkeypatch, capsys, vocab
):
    monkeypatch.setenv("ROBOT_KEY", "sk-very-secret-123")
    output = tmp_path / "lion.json"
    args = ["infuse", "cowardly-lion", "-o", str(output), "--base-url", server.url, "--model", "fake-model"]
    args += ["--api-key-env", "ROBOT_KEY", "--cache", str(tmp_path / "cache"), "--mode", "batched", "--json"]
    assert run_cli(args) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["calls"] == server.requests == len(summary["states"]) + 3
    assert set(summary) == {
        "calls",
        "cached",
        "retries",
        "repairs",
        "tokens_in",
        "tokens_out",
        "seconds",
        "states",
    }
    assert server.authorizations == {"Bearer sk-very-secret-123"}
    assert run_cli(args) == 0
    out, err = capsys.readouterr()
    assert json.loads(out)["calls"] == 0
    stored = output.read_text() + (tmp_path / "cache" / "llm-answers.sqlite").read_bytes().decode(
        errors="ignore"
    )
    assert "sk-very-secret" not in stored + out + err


def test_cli_reports_a_rejected_key_as_one_error_and_writes_nothing(tmp_path, monkeypatch, capsys):
    class Unauthorized(FakeLLMServer):
        def answer(self, body):  # type: ignore[no-untyped-def]
            return 401, {}, {"error": {"message": "Incorrect API key provided: sk-wrong-key"}}

    monkeypatch.setenv("OPENAI_API_KEY", "sk-wrong-key")
    output = tmp_path / "out.json"
    with Unauthorized() as server:
        args = ["infuse", "spock", "-o", str(output), "--base-url", server.url, "--model", "m", "--no-cache"]
        assert run_cli(args) == 1
    err = capsys.readouterr().err
    assert "authentication failed (HTTP 401)" in err and "$OPENAI_API_KEY" in err and "sk-wrong" not in err
    assert not output.exists() and list(Path(tmp_path).iterdir()) == []


def test_progress_counts_every_answer_up_to_the_plan(server, sleep, vocab):
    seen: list[tuple[str, int, int]] = []
    result = infuse(
        "minion",
        vocab,
        llm=chat(server, sleep),
        options=InfuseOptions(mode="paper", concurrency=8),
        on_progress=lambda step, done, planned: seen.append((step, done, planned)),
    )
    planned = planned_calls("paper", len(result.database.states), OBSERVATIONS)
    assert seen[0] == ("motions", 1, 1)
    assert [done for _, done, _ in seen] == list(range(1, planned + 1))
    assert seen[-1][2] == planned and any(step.startswith("face for ") for step, _, _ in seen)


def test_one_backend_serves_several_builds(server, sleep, vocab):
    llm = chat(server, sleep)
    first = infuse("spock", vocab, llm=llm)
    second = infuse("sloth", vocab, llm=llm)
    assert find_problems(first.database, vocab) == find_problems(second.database, vocab) == []
    assert server.requests == first.summary.calls + second.summary.calls


def test_an_invalid_answer_is_never_cached_and_a_rerun_asks_again(server, sleep, vocab, tmp_path):
    server.faults.extend(["oov"] * 3)  # the motion step never gets a valid answer
    with pytest.raises(LLMError, match="motions: no valid answer after 3 tries"):
        build(server, sleep, vocab, AnswerCache(tmp_path))
    assert len(AnswerCache(tmp_path)) == 0
    before = server.requests
    rerun = build(server, sleep, vocab, AnswerCache(tmp_path))
    assert find_problems(rerun.database, vocab) == []
    assert rerun.summary.cached == 0 and rerun.summary.calls == server.requests - before > 0


def test_a_repaired_answer_is_cached_under_the_question_so_a_rerun_makes_no_call(
    server, sleep, vocab, tmp_path
):
    server.faults.extend(["oov"])
    first = build(server, sleep, vocab, AnswerCache(tmp_path))
    assert first.summary.repairs == 1
    again = build(server, sleep, vocab, AnswerCache(tmp_path))
    assert again.summary.calls == 0 and again.database == first.database.model_copy(
        update={"provenance": again.database.provenance}
    )


def test_a_deeply_nested_answer_is_sent_back_for_repair_in_one_line(server, sleep, vocab, tmp_path):
    server.faults.extend(["nested"])
    result = build(server, sleep, vocab, AnswerCache(tmp_path))
    assert find_problems(result.database, vocab) == [] and result.summary.repairs == 1
    repair = next(b["messages"][-1]["content"] for b in server.bodies if len(b["messages"]) > 2)
    assert "not JSON (recursion limit exceeded" in repair and repair.count("\n") == 1


@pytest.mark.parametrize(
    ("faults", "expected"),
    [
        (["html"], "the server's answer (HTTP 200) is not a chat completion"),
        (["nested"] * 3, "motions: no valid answer after 3 tries (the answer is not JSON (recursion limit"),
    ],
)
def test_cli_reports_an_html_page_or_a_pathological_answer_in_one_line(
    server, tmp_path, capsys, faults, expected
):
    server.faults.extend(faults)
    output = tmp_path / "out.json"
    args = ["infuse", "spock", "-o", str(output), "--base-url", server.url, "--model", "m", "--no-cache"]
    assert run_cli(args) == 1
    err = capsys.readouterr().err
    assert err.startswith("error: m: ") and expected in err and err.count("\n") == 1
    assert "Traceback" not in err and not output.exists()
    if faults == ["html"]:
        assert "'<!DOCTYPE html><html><head><title>Sign in</title>" in err and "--base-url" in err
