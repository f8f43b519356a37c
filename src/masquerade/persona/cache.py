"""A content-addressed store of language-model answers in one SQLite file.

Each answer is committed the moment it arrives, keyed by `Request.cache_key` (model, messages and
parameters), so an interrupted build resumes where it stopped and a rerun makes no calls.
"""

from __future__ import annotations

import os
import sqlite3
from pathlib import Path

from masquerade.io import InputError
from masquerade.persona.llm import Completion

CACHE_FILE = "llm-answers.sqlite"


def default_cache_dir() -> Path:
    """`$XDG_CACHE_HOME/masquerade` (or `~/.cache/masquerade`)."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "masquerade"


class AnswerCache:
    """Answers by key; `AnswerCache(None)` keeps them in memory only."""

    def __init__(self, directory: Path | str | None) -> None:
        if directory is None:
            target = ":memory:"
        else:
            folder = Path(directory)
            try:
                folder.mkdir(parents=True, exist_ok=True)
            except OSError as error:
                raise InputError(f"{folder}: cannot create the cache folder: {error}") from None
            target = str(folder / CACHE_FILE)
        try:
            self._db = sqlite3.connect(target)
            self._db.execute(
                "CREATE TABLE IF NOT EXISTS answers (key TEXT PRIMARY KEY, model TEXT NOT NULL,"
                " text TEXT NOT NULL, finish_reason TEXT, tokens_in INTEGER NOT NULL,"
                " tokens_out INTEGER NOT NULL)"
            )
            self._db.commit()
        except sqlite3.Error as error:
            raise InputError(f"{target}: not a usable cache: {error}") from None

    def get(self, key: str) -> Completion | None:
        row = self._db.execute(
            "SELECT text, finish_reason, tokens_in, tokens_out FROM answers WHERE key = ?", (key,)
        ).fetchone()
        return None if row is None else Completion(*row)

    def put(self, key: str, model: str, completion: Completion) -> None:
        self._db.execute(
            "INSERT OR REPLACE INTO answers VALUES (?, ?, ?, ?, ?, ?)",
            (
                key,
                model,
                completion.text,
                completion.finish_reason,
                completion.tokens_in,
                completion.tokens_out,
            ),
        )
        self._db.commit()

    def __len__(self) -> int:
        return int(self._db.execute("SELECT COUNT(*) FROM answers").fetchone()[0])

    def close(self) -> None:
        self._db.close()
