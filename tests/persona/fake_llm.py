"""The loopback chat-completions server with faults to inject, for the infuser's tests.

`masquerade.evaluation.loopback_llm` answers every request deterministically from its content;
here faults can be queued for the next requests, or every request after the first N can fail, to
test retries and resume, and every request is kept. Without structured output it answers as a
model reading the prompt would: the names it may use come from the prompt's lists alone.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import time
from collections import deque
from email.message import Message
from typing import Any

from masquerade.evaluation.loopback_llm import LoopbackChatServer, Reply, chat_completion, schema_instance

FAULTS = ("ok", "429", "500", "drop", "hang", "garbage", "oov", "truncate", "fenced", "html", "nested")
HTML_PAGE = "<!DOCTYPE html><html><head><title>Sign in</title></head><body>Please sign in.</body></html>"
REASONING = "The character behaves as its persona says."


def read_prompt(body: dict[str, Any]) -> dict[str, Any]:
    """What a model without structured output answers: the field the shape in the last message
    names, with names from the question's lists (lines "- `name`: ..."), chosen by a hash."""
    messages = body["messages"]
    rng = random.Random(hashlib.sha256(json.dumps([messages[:2], body.get("seed")]).encode()).hexdigest())
    question, shape = messages[1]["content"], messages[-1]["content"].rsplit("shaped like this:", 1)[1]
    field = re.findall(r'"(\w+)":', shape)[1]
    lists = [re.findall(r"^- `([^`]+)`", block, re.M) for block in question.split("\n\n")]
    first, *rest = [names for names in lists if names]
    value: Any
    if field == "motions":
        lower, upper = map(int, re.findall(r"between (\d+) and (\d+)", question)[0])
        value = rng.sample(first, rng.randint(lower, upper))
    elif field == "faces":  # the motions, then the faces
        value = {motion: rng.choice(rest[0]) for motion in first}
    elif field == "transitions":  # the states, then the observations
        value = {key: rng.choice(first) for key in rest[0]}
    else:  # face, initial_state, next_state: one of the first list
        value = rng.choice(first)
    return {"reasoning": REASONING, field: value}


def spoil(value: Any) -> Any:
    """The same answer with its first name replaced by one outside the vocabulary."""
    if isinstance(value, dict):
        first = next(key for key in value if key != "reasoning")
        return {**value, first: spoil(value[first])}
    if isinstance(value, list):
        return ["dance", *value[1:]]
    return "dance"


class FakeLLMServer(LoopbackChatServer):
    """The loopback server, with faults to inject and every request kept."""

    def __init__(self, latency: float = 0.0) -> None:
        self.faults: deque[str] = deque()
        self.fail_after: int | None = None  # every request after this many answers 500
        self.refuse_schema = False  # answer 400 to JSON-schema structured output, like some servers
        self.hang_seconds = 1.0
        self.authorizations: set[str] = set()
        self.bodies: list[dict[str, Any]] = []
        super().__init__(latency)

    def __enter__(self) -> FakeLLMServer:
        super().__enter__()
        return self

    def on_headers(self, headers: Message) -> None:
        self.authorizations.add(headers.get("Authorization", ""))

    def answer(self, body: dict[str, Any]) -> Reply:
        index = self.count()
        with self._lock:
            self.bodies.append(body)
            fault = self.faults.popleft() if self.faults else None
            if self.fail_after is not None and index >= self.fail_after:
                fault = "500"
        self.wait()
        structured = (body.get("response_format") or {}).get("type") == "json_schema"
        if fault == "429":
            return 429, {"Retry-After": "2"}, {"error": {"message": "rate limited", "type": "rate_limit"}}
        if fault == "500":
            return 500, {}, {"error": {"message": "internal error", "type": "server_error"}}
        if fault in ("drop", "hang"):
            time.sleep(self.hang_seconds if fault == "hang" else 0.0)
            return 0, {}, None
        if structured and self.refuse_schema:
            return 400, {}, {"error": {"message": "response_format json_schema is not supported"}}
        if fault == "html":  # a proxy's or a web UI's page, with status 200
            return 200, {"Content-Type": "text/html"}, HTML_PAGE
        value = schema_instance(body) if structured else read_prompt(body)
        if fault == "oov":
            value = spoil(value)
        content, finish = json.dumps(value), "stop"
        if fault == "garbage":
            content = "Sure! Here is what I would do as this robot: I'd dance."
        elif fault == "truncate":
            content, finish = content[: len(content) // 2], "length"
        elif fault == "nested":
            content = "[" * 100_000 + "]" * 100_000
        elif fault == "fenced":
            content = f"Here you are:\n```json\n{content}\n```\nHope that helps."
        return 200, {}, chat_completion(body, index, content, finish)
