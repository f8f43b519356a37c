"""`masquerade infuse` and `masquerade personas`; heavy imports stay inside the commands."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from masquerade.cli_support import echo_json
from masquerade.io import InputError, check_writable

SAMPLING_TEMPERATURE = 0.7  # the default when several samples are asked for and no temperature is


def infuse_command(
    persona: Annotated[
        str, typer.Argument(help="A preset name (see `masquerade personas`) or a free-text persona.")
    ],
    output: Annotated[
        Path, typer.Option("--output", "-o", help="Where to write the behaviour database (JSON).")
    ],
    backend: Annotated[
        str | None,
        typer.Option(
            help="offline | openai | manual: you (or any chat window) answer the prompts"
            " (default: openai when --model or --base-url is given)."
        ),
    ] = None,
    model: Annotated[str | None, typer.Option(help="Model name on the server (openai backend).")] = None,
    base_url: Annotated[
        str | None, typer.Option(help="OpenAI-compatible server, e.g. http://localhost:11434/v1 (Ollama).")
    ] = None,
    api_key_env: Annotated[
        str, typer.Option(help="Environment variable holding the API key.")
    ] = "OPENAI_API_KEY",
    mode: Annotated[
        str, typer.Option(help="batched (|s|+3 calls) | paper (2+|s|+|s|·|O| calls).")
    ] = "batched",
    samples: Annotated[
        int, typer.Option(help="Answers per (state, observation): >1 gives probability rows.")
    ] = 1,
    temperature: Annotated[
        float | None,
        typer.Option(help=f"Sampling temperature (default 0, or {SAMPLING_TEMPERATURE} with --samples > 1)."),
    ] = None,
    seed: Annotated[
        int | None, typer.Option(help="Seed passed to the server (where it supports one).")
    ] = None,
    concurrency: Annotated[int, typer.Option(help="Calls in flight at once.")] = 4,
    cache: Annotated[
        Path | None, typer.Option(help="Folder of the answer cache (default: $XDG_CACHE_HOME/masquerade).")
    ] = None,
    no_cache: Annotated[bool, typer.Option("--no-cache", help="Keep answers in memory only.")] = False,
    prompts: Annotated[
        Path | None,
        typer.Option(help="manual: write the prompts of the next step to this file instead of asking here."),
    ] = None,
    answers_file: Annotated[
        Path | None,
        typer.Option("--answers", help="manual: the answers so far, each under its prompt's '## id' line."),
    ] = None,
    vocabulary: Annotated[Path | None, typer.Option(help="Vocabulary file (default: mask).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the summary as one JSON object.")] = False,
    explain: Annotated[
        bool,
        typer.Option(
            help="Print why each choice was made: the evidence, words → cues and traits → reaction "
            "(offline), or the model's reasoning."
        ),
    ] = False,
) -> None:
    """Build a persona's behaviour database with a language model, or offline."""
    import time

    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from masquerade.behavior.database import find_problems, save_database
    from masquerade.persona.cache import AnswerCache, default_cache_dir
    from masquerade.persona.infuser import BACKENDS, InfuseOptions, infuse
    from masquerade.persona.llm import LLM, create_llm
    from masquerade.persona.manual import AnswersNeeded, ManualLLM
    from masquerade.vocabulary import load_vocabulary

    check_writable(output)  # before the language model's calls, not after them
    chosen = backend or ("openai" if model or base_url else "offline")
    if chosen not in BACKENDS:
        raise InputError(f"unknown backend {chosen!r}; one of: {', '.join(BACKENDS)}")
    if (prompts or answers_file) and chosen != "manual":
        raise InputError("--prompts and --answers belong to --backend manual")
    if chosen == "offline" and samples > 1:
        raise InputError("--samples needs a language model; offline, --temperature gives probability rows")
    if temperature is None:
        temperature = SAMPLING_TEMPERATURE if samples > 1 else 0.0
    options = InfuseOptions(
        mode=mode,  # type: ignore[arg-type]  # InfuseOptions checks it
        samples=samples,
        temperature=temperature,
        seed=seed,
        concurrency=concurrency,
    )
    vocab = load_vocabulary(vocabulary)
    console = Console(stderr=True)
    llm: LLM | None = None
    manual: ManualLLM | None = None
    answers = None
    if chosen == "openai":
        if not model:
            raise InputError("the openai backend needs --model")
        llm = create_llm("openai", model=model, base_url=base_url, api_key_env=api_key_env)
    elif chosen == "manual":
        llm = manual = ManualLLM(prompts=prompts, answers=answers_file)
    if llm is not None:
        answers = AnswerCache(None if no_cache else (cache or default_cache_dir()))
    with Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        console=console,
        transient=True,
        disable=llm is None or chosen == "manual" or not console.is_terminal,
    ) as progress:
        task = progress.add_task("infusing", total=None)

        def on_progress(step: str, done: int, planned: int) -> None:
            progress.update(task, description=step[:40], completed=done, total=planned)

        try:
            result = infuse(
                persona,
                vocab,
                llm=llm,
                options=options,
                cache=answers,
                on_progress=on_progress,
                clock=time.perf_counter,
            )
        except AnswersNeeded:
            assert manual is not None and manual.prompts is not None
            plural = "s" if manual.written > 1 else ""
            console.print(
                f"wrote {manual.written} prompt{plural} to {manual.prompts}: answer each under its '## id'"
                f" line in {manual.answers or 'a file'}, then run the same command again"
                + ("" if manual.answers else " with --answers FILE")
            )
            raise typer.Exit(2) from None  # not done yet, waiting for answers
        finally:
            if answers is not None:
                answers.close()
    problems = find_problems(result.database, vocab)
    if problems:  # the pipeline checks every answer, so this is a bug, not bad input
        raise RuntimeError("infuser built an invalid database: " + "; ".join(map(str, problems[:5])))
    save_database(result.database, output)
    summary = result.summary.as_dict()
    if as_json:
        typer.echo(json.dumps(summary, ensure_ascii=False))
    else:
        console.print(
            f"wrote {output}: {len(result.summary.states)} states ({', '.join(result.summary.states)}); "
            f"{summary['calls']} calls, {summary['cached']} cached, {summary['retries']} retries, "
            f"{summary['repairs']} repairs, {summary['tokens_in']} tokens in, {summary['tokens_out']} out, "
            f"{summary['seconds']} s"
        )
    if explain:
        if result.explanation is not None:
            lines = list(result.explanation.lines)
        else:  # a language model's reasoning, step by step
            lines = [f"{step}: {reason}" for step, reason in result.reasoning.items()]
        console.print("\n".join(lines), markup=False, highlight=False, soft_wrap=True)
    elif result.explanation is not None:  # what the embedded model understood, in one line
        console.print(result.explanation.summary, markup=False, highlight=False, soft_wrap=True)


def personas_command(
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON instead of a table.")] = False,
) -> None:
    """List the preset personas (their databases ship with masquerade)."""
    from masquerade.persona.presets import PRESETS

    if as_json:
        rows = [{"name": p.name, "title": p.title, "description": p.description} for p in PRESETS]
        echo_json(rows)
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"{len(PRESETS)} preset personas")
    table.add_column("name", no_wrap=True, min_width=max(len(p.name) for p in PRESETS))  # ids are typed
    table.add_column("persona")
    table.add_column("description")
    for p in PRESETS:
        table.add_row(p.name, p.title, p.description)
    Console().print(table)


def persona_test_command(
    test_set: Annotated[
        Path, typer.Argument(help="A persona test set (YAML), e.g. tests/persona/persona_set.yaml.")
    ],
    vocabulary: Annotated[Path | None, typer.Option(help="Vocabulary file (default: mask).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the score as JSON.")] = False,
) -> None:
    """Score the embedded persona model on a test set: the share of expected key reactions that hold."""
    from masquerade.persona.offline import build_offline
    from masquerade.persona.testset import alike_pairs, load_test_set, score_test_set
    from masquerade.vocabulary import load_vocabulary

    vocab = load_vocabulary(vocabulary)
    score = score_test_set(load_test_set(test_set, vocab), vocab, lambda p: build_offline(p, vocab)[0])
    alike = alike_pairs([r.reactions for r in score.results])
    if as_json:
        echo_json(
            {
                "score": round(score.score, 4),
                "held": score.held,
                "expected": score.expected,
                "alike_pairs": [[score.results[i].text, score.results[j].text] for i, j in alike],
                "failed": [
                    {"text": r.text, "situation": s, "reaction": r.reactions[s]}
                    for r in score.results
                    for s, ok in r.held.items()
                    if not ok
                ],
            }
        )
        return
    for result in score.results:
        missed = [f"{s}: {result.reactions[s]}" for s, ok in result.held.items() if not ok]
        typer.echo(
            f"{'ok  ' if not missed else 'MISS'} {result.text}"
            + (f"  ({'; '.join(missed)})" if missed else "")
        )
    typer.echo(
        f"{score.held} of {score.expected} expected reactions hold ({score.score:.0%}) on {len(score.results)} "
        f"personas; {len(alike)} pairs react alike in 5 of the 6 key situations"
    )
