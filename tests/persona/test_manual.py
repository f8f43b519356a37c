"""`--backend manual`: prompts a person answers, from the terminal or through files, as a model's."""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

from masquerade.behavior.database import find_problems, load_database
from masquerade.persona.cache import AnswerCache
from masquerade.persona.infuser import infuse
from masquerade.persona.manual import ManualLLM, read_answers

from .fake_llm import read_prompt
from .test_infuser import run_cli

ROLE = re.compile(r"^\[(system|user|assistant)\]$")


def prompts_in(text: str) -> dict[str, list[dict[str, str]]]:
    """The prompts a person reads, as {id: chat messages}: what a chat window would be given."""
    prompts: dict[str, list[dict[str, str]]] = {}
    messages: list[dict[str, str]] = []
    for line in text.splitlines():
        if line.startswith("## "):
            messages = prompts.setdefault(line.split()[1], [])
        elif ROLE.match(line):
            messages.append({"role": ROLE.match(line)[1], "content": ""})  # type: ignore[index]
        elif messages:
            messages[-1]["content"] += line + "\n"
    return {ident: [{**m, "content": m["content"].strip()} for m in chat] for ident, chat in prompts.items()}


def answer(messages: list[dict[str, str]]) -> str:
    """A person's answer, from the prompt alone (as the server without structured output answers)."""
    return json.dumps(read_prompt({"messages": messages}))


class Person(io.StringIO):
    """A terminal where someone reads each prompt printed to `screen` and types an answer."""

    def __init__(self, screen: io.StringIO) -> None:
        super().__init__()
        self.screen = screen
        self.answered = 0

    def readline(self, size: int | None = -1) -> str:
        if self.tell() == len(self.getvalue()):
            shown = self.screen.getvalue()
            (chat,) = prompts_in(shown[shown.rindex("## ") :]).values()
            position = self.tell()
            self.write(answer(chat) + "\n\n")
            self.seek(position)
            self.answered += 1
        return super().readline(size)


def test_a_person_at_the_terminal_builds_a_valid_database(vocab, tmp_path):
    screen = io.StringIO()
    person = Person(screen)
    llm = ManualLLM(input=person, output=screen)
    result = infuse("cowardly-lion", vocab, llm=llm, cache=AnswerCache(tmp_path))
    assert find_problems(result.database, vocab) == []
    assert result.database.provenance.backend == "manual" and result.summary.calls == person.answered
    assert person.answered == len(result.database.states) + 3
    shown = screen.getvalue()
    assert shown.count("Your answer (end it with an empty line):") == person.answered
    assert shown.count("The Cowardly Lion from The Wizard of Oz") == person.answered
    again = infuse(
        "cowardly-lion",
        vocab,
        llm=ManualLLM(input=io.StringIO(""), output=screen),
        cache=AnswerCache(tmp_path),
    )
    assert again.summary.calls == 0 and again.database.transitions == result.database.transitions


def test_through_files_each_run_goes_one_step_further_and_a_wrong_answer_comes_back(
    tmp_path: Path, vocab, capsys
):
    prompts, answers, output = tmp_path / "prompts.md", tmp_path / "answers.md", tmp_path / "lion.json"
    args = [
        "infuse",
        "cowardly-lion",
        "-o",
        str(output),
        "--backend",
        "manual",
        "--cache",
        str(tmp_path / "c"),
    ]
    args += ["--prompts", str(prompts), "--answers", str(answers)]
    rounds: list[int] = []
    written: list[str] = []
    while (status := run_cli(args)) == 2:
        written.append(prompts.read_text())
        asked = prompts_in(written[-1])
        rounds.append(len(asked))
        replies = {ident: answer(chat) for ident, chat in asked.items()}
        if len(rounds) == 1:  # the first answer names a motion the vocabulary lacks
            (ident,) = replies
            replies[ident] = replies[ident].replace(json.loads(replies[ident])["motions"][0], "moonwalk")
        with answers.open("a") as file:
            file.writelines(f"## {ident}\n{reply}\n\n" for ident, reply in replies.items())
        assert len(rounds) < 6
    assert status == 0
    database = load_database(output, vocab)
    # motions, its repair, faces, then the initial state with every state's row at once
    assert rounds == [1, 1, 1, 1 + len(database.states)]
    assert (
        "That answer is not valid: motions.0: Input should be" in written[1]
        and "(got 'moonwalk')" in written[1]
    )
    assert len(read_answers(answers)) == sum(rounds)
    err = " ".join(capsys.readouterr().err.split())  # as rich wrapped it
    assert (
        f"wrote 1 prompt to {prompts}: answer each under its '## id' line in {answers}" in err
        and "then run the same command again" in err
    )
