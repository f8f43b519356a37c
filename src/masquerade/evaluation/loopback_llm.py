"""A chat-completions server on 127.0.0.1 that needs no model: `masquerade bench` and the tests
talk to it through the official openai SDK, over a real socket, unpatched.

Every structured request gets a valid instance of its JSON schema (from `response_format`, or
from the prompt when structured output is not used), chosen by a hash of the persona's messages
and the seed: the same request is answered the same way, on every machine. Written on the
standard library's HTTP server so that the benchmark needs neither test helpers nor services;
the persona tests add fault injection on top (tests/persona/fake_llm.py).
"""

from __future__ import annotations

import hashlib
import json
import random
import socket
import threading
import time
from collections.abc import Mapping
from email.message import Message
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

Reply = tuple[int, dict[str, str], Any]  # status (0 drops the connection), headers, JSON payload or text


def fill_schema(schema: Mapping[str, Any], rng: random.Random) -> Any:
    """A valid instance of the JSON-schema subset the infuser asks for (objects, enum arrays, enums,
    free text)."""
    kind = schema.get("type")
    if kind == "string" and "enum" not in schema:
        return "The character behaves as its persona says."
    if kind == "object":
        return {name: fill_schema(sub, rng) for name, sub in schema["properties"].items()}
    if kind == "array":
        options = list(schema["items"]["enum"])
        count = rng.randint(schema.get("minItems", 1), schema.get("maxItems", len(options)))
        return rng.sample(options, count)
    return rng.choice(schema["enum"])


def requested_schema(body: Mapping[str, Any]) -> Any:
    """The JSON schema a request asks its answer to match."""
    format_ = body.get("response_format") or {}
    if format_.get("type") == "json_schema":
        return format_["json_schema"]["schema"]
    return json.loads(body["messages"][-1]["content"].rsplit("JSON schema:\n", 1)[1])


def schema_instance(body: Mapping[str, Any]) -> Any:
    """The deterministic answer to a request: its schema filled from a hash of its persona (the
    first two messages) and seed, so a retry or a resumed build gets the same answer."""
    key = json.dumps([body["messages"][:2], body.get("seed")]).encode()
    return fill_schema(requested_schema(body), random.Random(hashlib.sha256(key).hexdigest()))


def chat_completion(
    body: Mapping[str, Any], index: int, content: str, finish: str = "stop"
) -> dict[str, Any]:
    """A chat.completion object answering `body` with `content`; tokens counted as characters / 4."""
    prompt_tokens = sum(len(message["content"]) for message in body["messages"]) // 4
    completion_tokens = len(content) // 4
    return {
        "id": f"chatcmpl-{index}",
        "object": "chat.completion",
        "created": 0,
        "model": body["model"],
        "choices": [
            {"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": finish}
        ],
        "usage": {
            "prompt_tokens": prompt_tokens,
            "completion_tokens": completion_tokens,
            "total_tokens": prompt_tokens + completion_tokens,
        },
    }


class LoopbackChatServer:
    """Serves /v1/chat/completions on a free port of 127.0.0.1 while used as a context manager.

    `latency` is the seconds each answer takes, as a hosted model's would; `peak_in_flight` counts
    the most requests being answered at once. Subclasses change `answer`.
    """

    def __init__(self, latency: float = 0.0) -> None:
        self.latency = latency
        self.requests = 0
        self.in_flight = 0
        self.peak_in_flight = 0
        self._lock = threading.Lock()
        self._server = ThreadingHTTPServer(("127.0.0.1", 0), self._handler())
        self._server.daemon_threads = True
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    @property
    def url(self) -> str:
        host, port = self._server.server_address[:2]
        return f"http://{host!s}:{port}/v1"

    def __enter__(self) -> LoopbackChatServer:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._server.shutdown()
        self._server.server_close()

    def count(self) -> int:
        """Count a request; returns its index."""
        with self._lock:
            self.requests += 1
            return self.requests - 1

    def wait(self) -> None:
        """Take `latency` seconds, counted as in flight."""
        if not self.latency:
            return
        with self._lock:
            self.in_flight += 1
            self.peak_in_flight = max(self.peak_in_flight, self.in_flight)
        time.sleep(self.latency)
        with self._lock:
            self.in_flight -= 1

    def answer(self, body: dict[str, Any]) -> Reply:
        index = self.count()
        self.wait()
        return 200, {}, chat_completion(body, index, json.dumps(schema_instance(body)))

    def on_headers(self, headers: Message) -> None:
        """Called with each request's headers before it is answered (tests look at them)."""

    def _handler(self) -> type[BaseHTTPRequestHandler]:
        server = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, format: str, *args: object) -> None:  # quiet
                pass

            def do_POST(self) -> None:
                body = json.loads(self.rfile.read(int(self.headers.get("Content-Length", "0"))))
                server.on_headers(self.headers)
                if self.path != "/v1/chat/completions":
                    self._send(404, {}, {"error": {"message": f"no route {self.path}"}})
                    return
                status, headers, payload = server.answer(body)
                if status == 0:  # drop the connection without an answer
                    self.close_connection = True
                    self.connection.shutdown(socket.SHUT_RDWR)
                    return
                self._send(status, headers, payload)

            def _send(self, status: int, headers: dict[str, str], payload: Any) -> None:
                # text is sent as it is (an HTML page, say), to test what a client makes of it
                data = payload.encode() if isinstance(payload, str) else json.dumps(payload).encode()
                self.send_response(status)
                if "Content-Type" not in headers:
                    self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                for name, value in headers.items():
                    self.send_header(name, value)
                self.end_headers()
                self.wfile.write(data)

        return Handler
