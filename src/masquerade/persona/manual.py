"""`--backend manual`: a person, or any chat window, answers the infuser's prompts; no API key.

Each prompt is printed and its answer read from the terminal (ended by an empty line), or, with
`prompts`, every prompt of the current step is written to that file and the build stops; the
answers go in an `answers` file under each prompt's `## <id>` heading, and the next run takes them
and goes one step further. Answers are validated exactly as a model's (an invalid one comes back as
a repair prompt) and kept in the same cache, so every run resumes where the last one stopped.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

from masquerade.errors import InputError, LLMError
from masquerade.io import atomic_write_text
from masquerade.persona.llm import Completion, Request, plain_messages

MODEL = "manual"
HEADING = "## "


class AnswersNeeded(LLMError):
    """Prompts were written for a person to answer; the build goes on when the command is rerun."""


def prompt_id(request: Request) -> str:
    """A short, stable name of a prompt: its cache key's start."""
    return request.cache_key(MODEL)[:12]


def read_answers(path: Path) -> dict[str, str]:
    """`## <id>` headings, each followed by its answer, as {id: answer}."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise InputError(f"{path}: cannot read the answers: {error.strerror or error}") from None
    answers: dict[str, list[str]] = {}
    current: list[str] | None = None
    for line in text.splitlines():
        if line.startswith(HEADING):
            words = line[len(HEADING) :].split()
            if not words:
                raise InputError(f"{path}: a '{HEADING.strip()}' heading without a prompt id")
            current = answers.setdefault(words[0], [])
        elif current is not None:
            current.append(line)
    return {ident: "\n".join(lines).strip() for ident, lines in answers.items()}


def render(request: Request, step: str = "") -> str:
    """A prompt as a person reads it: its id, then each message under its role."""
    parts = [f"{HEADING}{prompt_id(request)}  {step}".rstrip()]
    for message in plain_messages(request):
        parts += [f"[{message['role']}]", message["content"], ""]
    return "\n".join(parts)


@dataclass
class ManualLLM:
    """The `LLM` protocol answered by a person."""

    prompts: Path | None = None  # write pending prompts here instead of asking in the terminal
    answers: Path | None = None  # answers given so far, under `## <id>` headings
    input: TextIO = field(default_factory=lambda: sys.stdin)
    output: TextIO = field(default_factory=lambda: sys.stderr)
    backend: str = "manual"
    model: str = MODEL
    retries: int = 0
    structured: bool | None = False  # a person reads the shape from the prompt
    _given: dict[str, str] = field(init=False, repr=False, default_factory=dict)
    written: int = 0  # prompts written to `prompts` by the last build
    _pending: dict[str, str] = field(init=False, repr=False, default_factory=dict)

    def __post_init__(self) -> None:
        if self.answers is not None and self.answers.exists():
            self._given = read_answers(self.answers)

    async def complete(self, request: Request) -> Completion:
        ident = prompt_id(request)
        if ident in self._given:
            return Completion(self._given[ident], "stop")
        if self.prompts is not None:
            self._pending[ident] = render(request, request.schema_name)
            raise AnswersNeeded(f"{self.prompts}: prompts to answer")
        return Completion(self._ask(request), "stop")

    def _ask(self, request: Request) -> str:
        self.output.write(
            render(request, request.schema_name) + "\nYour answer (end it with an empty line):\n"
        )
        self.output.flush()
        lines: list[str] = []
        for line in iter(self.input.readline, ""):
            if not line.strip() and lines:
                break
            if line.strip():
                lines.append(line.rstrip("\n"))
        if not lines:
            raise LLMError(f"manual: no answer to prompt {prompt_id(request)} (the input ended)")
        return "\n".join(lines)

    async def aclose(self) -> None:
        """Write the prompts still to answer, atomically, all of one step in one file."""
        if self.prompts is not None and self._pending:
            count = len(self._pending)
            header = (
                f"# {count} prompt{'s' if count > 1 else ''} for masquerade's persona infuser\n"
                f"Answer each in the answers file under the same '## id' line; then run the same command again.\n\n"
            )
            atomic_write_text(self.prompts, header + "\n".join(self._pending.values()) + "\n")
            self.written = count
            self._pending.clear()
