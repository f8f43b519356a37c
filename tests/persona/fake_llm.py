"""A small OpenAI-compatible chat-completions server on 127.0.0.1 for the infuser's tests.

It speaks the real /v1/chat/completions protocol over a real socket, so the official SDK runs
unpatched. It answers every request deterministically from its content: it reads the JSON schema
of the answer (from `response_format`, or from the prompt when structured output is refused) and
fills it with enum values chosen by a hash of the messages and the seed. Faults can be queued for
the next requests, or every request after the first N can fail, to test retries and resume.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import socket
import time
from collections import deque
from http.server import BaseHTTPRequestHandler
from typing import Any

from masquerade.evaluation.bench import LocalChatServer

FAULTS = ("ok", "429", "500", "drop", "hang", "garbage", "oov", "truncate", "fenced")


def fill(schema: dict[str, Any], rng: random.Random) -> Any:
    """A valid instance of the small JSON-schema subset the infuser asks for."""
    kind = schema.get("type")
    if kind == "string" and "enum" not in schema:
        return "The character behaves as its persona says."
    if kind == "object":
        return {name: fill(sub, rng) for name, sub in schema["properties"].items()}
    if kind == "array":
        options = list(schema["items"]["enum"])
        count = rng.randint(schema.get("minItems", 1), schema.get("maxItems", len(options)))
        return rng.sample(options, count)
    return rng.choice(schema["enum"])


def read_prompt(messages: list[dict[str, str]], rng: random.Random) -> dict[str, Any]:
    """What a model without structured output answers: the answer's field from the shape the last
    message shows, the names from the question's lists (`- `name`: ...`), so the prompt alone must
    carry them."""
    question, last = messages[1]["content"], messages[-1]["content"]
    field = re.findall(r'"(\w+)":', last.rsplit("shaped like this:", 1)[1])[1]
    lists = [re.findall(r"^- `([^`]+)`", block, re.M) for block in question.split("\n\n")]
    lists = [names for names in lists if names]
    value: Any
    if field == "motions":
        lower, upper = map(int, re.search(r"between (\d+) and (\d+)", question).groups())  # type: ignore[union-attr]
        value = rng.sample(lists[0], rng.randint(lower, upper))
    elif field in ("faces", "transitions"):
        value = {
            key: rng.choice(lists[1]) if field == "faces" else rng.choice(lists[0])
            for key in (lists[0] if field == "faces" else lists[1])
        }
    else:  # face, initial_state, next_state: one of the first list
        value = rng.choice(lists[0])
    return {"reasoning": "The character behaves as its persona says.", field: value}


def spoil(value: Any) -> Any:
    """The same answer with its first name replaced by one outside the vocabulary."""
    if isinstance(value, dict):
        first = next(key for key in value if key != "reasoning")
        return {**value, first: spoil(value[first])}
    if isinstance(value, list):
        return ["dance", *value[1:]]
    return "dance"


class FakeLLMServer(LocalChatServer):
    """The benchmark's loopback server, with faults to inject and every request kept."""

    def __init__(self, latency: float = 0.0) -> None:
        self.faults: deque[str] = deque()
        self.fail_after: int | None = None  # every request after this many answers 500
        self.refuse_schema = False  # answer 400 to JSON-schema structured output, like some servers
        self.hang_seconds = 1.0
        self.authorizations: set[str] = set()
        self.bodies: list[dict[str, Any]] = []
        self.in_flight = 0
        self.peak_in_flight = 0  # most requests being answered at once
        super().__init__(latency)

    def __enter__(self) -> FakeLLMServer:
        super().__enter__()
        return self

    def answer(self, body: dict[str, Any]) -> tuple[int, dict[str, str], Any]:
        """(status, headers, payload) for one request; the payload is a dict or raw text."""
        with self._lock:
            index = self.requests
            self.requests += 1
            self.bodies.append(body)
            fault = self.faults.popleft() if self.faults else None
            if self.fail_after is not None and index >= self.fail_after:
                fault = "500"
        if self.latency:
            with self._lock:
                self.in_flight += 1
                self.peak_in_flight = max(self.peak_in_flight, self.in_flight)
            time.sleep(self.latency)
            with self._lock:
                self.in_flight -= 1
        structured = (body.get("response_format") or {}).get("type") == "json_schema"
        if fault == "429":
            return 429, {"Retry-After": "2"}, {"error": {"message": "rate limited", "type": "rate_limit"}}
        if fault == "500":
            return 500, {}, {"error": {"message": "internal error", "type": "server_error"}}
        if fault in ("drop", "hang"):
            return 0, {}, fault
        if structured and self.refuse_schema:
            return 400, {}, {"error": {"message": "response_format json_schema is not supported"}}
        messages = body["messages"]
        digest = hashlib.sha256(json.dumps([messages[:2], body.get("seed")]).encode()).hexdigest()
        if structured:
            value = fill(body["response_format"]["json_schema"]["schema"], random.Random(digest))
        else:
            value = read_prompt(messages, random.Random(digest))
        finish = "stop"
        if fault == "oov":
            value = spoil(value)
        content = json.dumps(value)
        if fault == "garbage":
            content = "Sure! Here is what I would do as this robot: I'd dance."
        elif fault == "truncate":
            content, finish = content[: len(content) // 2], "length"
        elif fault == "fenced":
            content = f"Here you are:\n```json\n{content}\n```\nHope that helps."
        prompt_tokens = sum(len(m["content"]) for m in messages) // 4
        return (
            200,
            {},
            {
                "id": f"chatcmpl-{index}",
                "object": "chat.completion",
                "created": 0,
                "model": body["model"],
                "choices": [
                    {
                        "index": 0,
                        "message": {"role": "assistant", "content": content},
                        "finish_reason": finish,
                    }
                ],
                "usage": {
                    "prompt_tokens": prompt_tokens,
                    "completion_tokens": len(content) // 4,
                    "total_tokens": prompt_tokens + len(content) // 4,
                },
            },
        )

    def _handler(self) -> type[BaseHTTPRequestHandler]:
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, format: str, *args: object) -> None:  # quiet
                pass

            def do_POST(self) -> None:
                length = int(self.headers.get("Content-Length", "0"))
                body = json.loads(self.rfile.read(length))
                server.authorizations.add(self.headers.get("Authorization", ""))
                if self.path != "/v1/chat/completions":
                    self._send(404, {}, {"error": {"message": f"no route {self.path}"}})
                    return
                status, headers, payload = server.answer(body)
                if payload == "hang":
                    time.sleep(server.hang_seconds)
                if status == 0:  # drop the connection without an answer
                    self.close_connection = True
                    self.connection.shutdown(socket.SHUT_RDWR)
                    return
                self._send(status, headers, payload)

            def _send(self, status: int, headers: dict[str, str], payload: Any) -> None:
                data = json.dumps(payload).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                for name, value in headers.items():
                    self.send_header(name, value)
                self.end_headers()
                self.wfile.write(data)

        return Handler
