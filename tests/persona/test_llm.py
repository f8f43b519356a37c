from __future__ import annotations

import asyncio
import socket

import pytest

from masquerade.errors import LLMError
from masquerade.persona.cache import AnswerCache
from masquerade.persona.llm import (
    Completion,
    OpenAIChat,
    Request,
    RetryPolicy,
    parse_json_answer,
    retry_after_seconds,
)


def test_tolerant_json_parsing():
    assert parse_json_answer('{"face": "smile"}') == {"face": "smile"}
    assert parse_json_answer('```json\n{"face": "smile"}\n```') == {"face": "smile"}
    assert parse_json_answer('Sure, here it is: {"face": "smile"} Enjoy!') == {"face": "smile"}
    with pytest.raises(ValueError, match="not JSON"):
        parse_json_answer("I would smile.")
    with pytest.raises(ValueError, match="empty"):
        parse_json_answer("   ")
    with pytest.raises(ValueError, match="not JSON"):
        parse_json_answer('{"face": "sm')


def test_retry_after_in_seconds_milliseconds_or_as_a_date():
    assert retry_after_seconds({"retry-after": "3"}) == 3.0
    assert retry_after_seconds({"retry-after-ms": "250"}) == 0.25
    dated = {"retry-after": "Wed, 21 Oct 2026 07:28:05 GMT", "date": "Wed, 21 Oct 2026 07:28:00 GMT"}
    assert retry_after_seconds(dated) == 5.0
    assert retry_after_seconds({}) is None


def test_backoff_is_bounded():
    policy = RetryPolicy(attempts=5, base_delay=1.0, max_delay=8.0)
    assert [policy.delay(n) for n in range(5)] == [1.0, 2.0, 4.0, 8.0, 8.0]
    assert policy.delay(0, retry_after=120.0) == 8.0


def test_cache_keys_follow_model_messages_and_parameters(tmp_path):
    request = Request(messages=(("user", "hi"),), schema_name="x", schema={"type": "object"})
    assert request.cache_key("m") == Request(
        messages=(("user", "hi"),), schema_name="y", schema={"type": "object"}
    ).cache_key("m")
    assert request.cache_key("m") != request.cache_key("other")
    assert request.cache_key("m") != Request(request.messages, "x", request.schema, sample=1).cache_key("m")
    cache = AnswerCache(tmp_path)
    cache.put(request.cache_key("m"), "m", Completion('{"a": 1}', "stop", 3, 4))
    cache.close()
    assert AnswerCache(tmp_path).get(request.cache_key("m")) == Completion('{"a": 1}', "stop", 3, 4)


def test_a_server_that_never_answers_is_named_by_its_url():
    with socket.socket() as probe:  # a port nothing listens on once the probe closes
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]

    async def no_wait(_: float) -> None:
        return None

    llm = OpenAIChat(
        model="m", base_url=f"http://127.0.0.1:{port}/v1", retry=RetryPolicy(attempts=2), sleep=no_wait
    )
    with pytest.raises(LLMError, match=rf"m at http://127\.0\.0\.1:{port}/v1/: no answer after 2 attempts"):
        asyncio.run(llm.complete(Request((("user", "hello"),), "hello", {"type": "object"})))
