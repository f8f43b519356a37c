"""Language-model backends for the persona infuser, behind the `LLM` protocol and a registry.

`openai` talks to any OpenAI-compatible chat-completions server (OpenAI, Azure OpenAI, Ollama, vLLM,
llama.cpp server, LM Studio) through the official SDK. It asks for JSON-schema structured output
and falls back to plain JSON described in the prompt when the server refuses it; it retries rate
limits (honouring Retry-After), server errors, timeouts and dropped connections with bounded
backoff. The SDK's own retries are switched off so that the backoff sleep can be injected (tests
run the real retry loop without waiting) and so every retry is counted in the summary.
"""

from __future__ import annotations

import asyncio
import hashlib
import importlib.util
import json
import os
import re
from collections.abc import Awaitable, Callable, Mapping
from dataclasses import dataclass, field
from email.utils import parsedate_to_datetime
from typing import Any, Protocol

import pydantic
import pydantic_core

from masquerade.errors import InputError, LLMError

Sleep = Callable[[float], Awaitable[None]]
DEFAULT_KEY_VARIABLE = "OPENAI_API_KEY"
JSON_INSTRUCTION = "Answer with one JSON object only, with no other text, shaped like this: {sketch}"
PREVIEW = 80


@dataclass(frozen=True, slots=True)
class Request:
    """One chat completion: messages as (role, content) pairs, and the JSON schema of the answer."""

    messages: tuple[tuple[str, str], ...]
    schema_name: str
    schema: Mapping[str, Any]
    sketch: str | None = None  # the answer's shape in a line, for a server without structured output
    temperature: float = 0.0
    seed: int | None = None
    sample: int = 0  # the k-th of several answers to the same question
    max_tokens: int | None = None  # sent only when set: newer OpenAI models reject the parameter

    def cache_key(self, model: str) -> str:
        """Content address of the request: the same model, messages and parameters, the same key."""
        canonical = json.dumps(
            {
                "model": model,
                "messages": self.messages,
                "schema": self.schema,
                "sketch": self.sketch,
                "temperature": self.temperature,
                "seed": self.seed,
                "sample": self.sample,
                "max_tokens": self.max_tokens,
            },
            sort_keys=True,
            separators=(",", ":"),
            ensure_ascii=False,
        )
        return hashlib.sha256(canonical.encode()).hexdigest()


@dataclass(frozen=True, slots=True)
class Completion:
    text: str
    finish_reason: str | None = None
    tokens_in: int = 0
    tokens_out: int = 0


class LLM(Protocol):
    """A chat model that answers a `Request` with JSON text."""

    backend: str
    model: str
    retries: int  # transport retries so far (rate limits, server errors, timeouts)
    structured: bool | None  # None until known whether the server accepts JSON-schema output

    async def complete(self, request: Request) -> Completion: ...

    async def aclose(self) -> None: ...


@dataclass(frozen=True, slots=True)
class RetryPolicy:
    """Bounded exponential backoff; a server's Retry-After wins but is capped at `max_delay`."""

    attempts: int = 6
    base_delay: float = 1.0
    max_delay: float = 30.0

    def delay(self, retry: int, retry_after: float | None = None) -> float:
        if retry_after is not None:
            return max(0.0, min(retry_after, self.max_delay))
        return float(min(self.base_delay * 2**retry, self.max_delay))


def retry_after_seconds(headers: Mapping[str, str]) -> float | None:
    """Seconds from `retry-after-ms` or `retry-after` (seconds or an HTTP date, read against `date`)."""
    milliseconds = headers.get("retry-after-ms")
    if milliseconds is not None:
        try:
            return float(milliseconds) / 1000
        except ValueError:
            pass
    value = headers.get("retry-after")
    if value is None:
        return None
    try:
        return float(value)
    except ValueError:
        pass
    now = headers.get("date")  # the server's clock: no wall-clock read here
    try:
        if now is None:
            return None
        return (parsedate_to_datetime(value) - parsedate_to_datetime(now)).total_seconds()
    except (TypeError, ValueError):
        return None


def plain_messages(request: Request) -> list[dict[str, str]]:
    """The request's messages for a reader without structured output: the last one says to answer
    in JSON, shaped as the sketch (or, without one, the schema) shows."""
    messages = [{"role": role, "content": content} for role, content in request.messages]
    shape = request.sketch or json.dumps(request.schema, ensure_ascii=False)
    messages[-1]["content"] += "\n\n" + JSON_INSTRUCTION.format(sketch=shape)
    return messages


def preview(text: str) -> str:
    """The start of a text on one line, quoted, for an error message."""
    flat = " ".join(text.split())
    return repr(flat[:PREVIEW] + ("..." if len(flat) > PREVIEW else ""))


def json_candidates(text: str) -> list[str]:
    """Where a JSON value may sit in a model's answer: a fenced block, the whole text, or from the
    first { to the last }."""
    stripped = text.strip()
    fenced = re.search(r"```(?:json|JSON)?\s*(.*?)```", stripped, re.DOTALL)
    candidates = [fenced.group(1).strip()] if fenced else []
    candidates.append(stripped)
    start, end = stripped.find("{"), stripped.rfind("}")
    if 0 <= start < end:
        candidates.append(stripped[start : end + 1])
    return list(dict.fromkeys(candidates))


def parse_json_answer(text: str) -> Any:
    """The JSON value in a model's answer, tolerating code fences and text around it.

    pydantic's parser (jiter) reads it: unlike `json.loads` it stops a deeply nested answer with a
    ValueError at its recursion limit instead of a RecursionError.
    """
    if not text.strip():
        raise ValueError("the answer is empty")
    reason = ""
    for candidate in json_candidates(text):
        try:
            return pydantic_core.from_json(candidate)
        except ValueError as error:
            reason = reason or str(error)
    raise ValueError(f"the answer is not JSON ({reason}): {preview(text)}")


@dataclass
class OpenAIChat:
    """Any OpenAI-compatible chat-completions server, through the official `openai` SDK."""

    model: str
    base_url: str | None = None
    api_key_env: str = DEFAULT_KEY_VARIABLE
    timeout: float = 120.0
    retry: RetryPolicy = field(default_factory=RetryPolicy)
    sleep: Sleep = asyncio.sleep
    structured: bool | None = None
    backend: str = "openai"
    retries: int = 0
    _client: Any = field(init=False, repr=False, default=None)
    _loop: asyncio.AbstractEventLoop | None = field(init=False, repr=False, default=None)
    _secret: str = field(init=False, repr=False, default="")

    def __post_init__(self) -> None:
        if importlib.util.find_spec("openai") is None:
            raise InputError("the openai backend needs the openai SDK: install masquerade[llm]")
        key = os.environ.get(self.api_key_env, "")
        if not key and self.base_url is None:
            raise InputError(
                f"the openai backend needs an API key in ${self.api_key_env} (or give --base-url)"
            )
        self._secret = key

    def _client_here(self) -> Any:
        """The SDK client of the running event loop (its connection pool cannot outlive a loop)."""
        import openai

        loop = asyncio.get_running_loop()
        if self._client is None or self._loop is not loop:
            # Local servers (Ollama, llama.cpp, vLLM) accept any key; the SDK insists on one.
            self._client = openai.AsyncOpenAI(
                api_key=self._secret or "unused", base_url=self.base_url, timeout=self.timeout, max_retries=0
            )
            self._loop = loop
        return self._client

    async def aclose(self) -> None:
        if self._client is not None:
            await self._client.close()
            self._client = self._loop = None

    async def complete(self, request: Request) -> Completion:
        import openai

        last = "no attempt"
        for attempt in range(self.retry.attempts):
            structured = self.structured is not False
            try:
                return await self._create(request, structured)
            except (openai.BadRequestError, openai.UnprocessableEntityError) as error:
                if structured and self.structured is None:
                    self.structured = (
                        False  # the server refuses JSON-schema output: describe it in the prompt
                    )
                    return await self.complete(request)
                raise LLMError(
                    f"{self.model}: the server refused the request: {self._scrub(error.message)}"
                ) from None
            except (openai.AuthenticationError, openai.PermissionDeniedError) as error:
                raise LLMError(
                    f"{self.model}: authentication failed (HTTP {error.status_code});"
                    f" check the key in ${self.api_key_env}"
                ) from None
            except openai.NotFoundError:
                raise LLMError(
                    f"{self.model}: not found on the server at {self._client_here().base_url} (HTTP 404):"
                    " check --model and --base-url"
                ) from None
            except openai.APIStatusError as error:
                if error.status_code not in (408, 409, 429) and error.status_code < 500:
                    raise LLMError(
                        f"{self.model}: HTTP {error.status_code}: {self._scrub(error.message)}"
                    ) from None
                last = f"HTTP {error.status_code}"
                delay = self.retry.delay(attempt, retry_after_seconds(error.response.headers))
            except (openai.APITimeoutError, openai.APIConnectionError) as error:
                last = type(error).__name__
                delay = self.retry.delay(attempt)
            if attempt + 1 < self.retry.attempts:
                self.retries += 1
                await self.sleep(delay)
        raise LLMError(
            f"{self.model} at {self._client_here().base_url}: no answer after {self.retry.attempts} attempts"
            f" (last: {last})"
        )

    async def _create(self, request: Request, structured: bool) -> Completion:
        from openai.types.chat import ChatCompletion

        options: dict[str, Any] = {}
        if structured:
            messages = [{"role": role, "content": content} for role, content in request.messages]
            options["response_format"] = {
                "type": "json_schema",
                "json_schema": {"name": request.schema_name, "schema": dict(request.schema), "strict": True},
            }
        else:
            messages = plain_messages(request)
        if request.seed is not None:
            options["seed"] = request.seed + request.sample
        if request.max_tokens is not None:
            options["max_tokens"] = request.max_tokens
        raw = await self._client_here().chat.completions.with_raw_response.create(
            model=self.model,
            messages=messages,
            temperature=request.temperature,
            **options,
        )
        try:  # read here, not by the SDK: an HTML page or a deeply nested body must not be a traceback
            response = ChatCompletion.model_validate_json(raw.text)
        except pydantic.ValidationError as error:
            reason = error.errors(include_url=False)[0]["msg"]
            raise LLMError(
                f"{self.model}: the server's answer (HTTP {raw.status_code}) is not a chat completion"
                f" ({reason}): {preview(raw.text)}; check --base-url"
            ) from None
        if self.structured is None and structured:
            self.structured = True
        choice = response.choices[0] if response.choices else None
        usage = response.usage
        return Completion(
            text=(choice.message.content or "") if choice else "",
            finish_reason=choice.finish_reason if choice else None,
            tokens_in=(usage.prompt_tokens or 0) if usage else 0,
            tokens_out=(usage.completion_tokens or 0) if usage else 0,
        )

    def _scrub(self, message: str) -> str:
        """A server's error text, with the key blanked out should the server echo it."""
        return message.replace(self._secret, "***") if self._secret else message


LLM_BACKENDS: dict[str, Callable[..., LLM]] = {"openai": OpenAIChat}


def create_llm(backend: str, **options: Any) -> LLM:
    """An LLM backend by registry name (`openai`), with its options (model, base_url, ...)."""
    try:
        factory = LLM_BACKENDS[backend]
    except KeyError:
        raise InputError(f"unknown LLM backend {backend!r}; one of: {', '.join(LLM_BACKENDS)}") from None
    return factory(**options)
