from __future__ import annotations

from collections.abc import Iterator

import pytest

from masquerade.vocabulary import Vocabulary, default_vocabulary

from .fake_llm import FakeLLMServer


@pytest.fixture
def server() -> Iterator[FakeLLMServer]:
    with FakeLLMServer() as running:
        yield running


@pytest.fixture(scope="session")
def vocab() -> Vocabulary:
    return default_vocabulary()


class RecordedSleep:
    """An injected backoff sleep that returns at once and remembers what it was asked to wait."""

    def __init__(self) -> None:
        self.delays: list[float] = []

    async def __call__(self, seconds: float) -> None:
        self.delays.append(seconds)


@pytest.fixture
def sleep() -> RecordedSleep:
    return RecordedSleep()
