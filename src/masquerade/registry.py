"""Backends keyed by name: pose sources, drivers, viewers and file schemas all look up the same way.

An entry is the object itself or `"module:attribute"`, imported only when that name is used, so
that a heavy or optional library costs nothing until it is asked for.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping
from typing import Generic, TypeVar

from masquerade.errors import InputError

T = TypeVar("T")


class Registry(Generic[T]):
    """The `kind` of backend (for messages) and its entries; `usage` lists them for a person
    (default: the names)."""

    def __init__(self, kind: str, entries: Mapping[str, T | str], usage: str | None = None) -> None:
        self.kind = kind
        self._entries = entries
        self._usage = usage

    def __iter__(self) -> Iterator[str]:
        """The names, in the order given."""
        return iter(self._entries)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def get(self, name: str, spec: str | None = None) -> T:
        """The entry called `name`; an unknown name is an `InputError` naming `spec` (what the user
        wrote, default: the name) and listing the known ones."""
        if name not in self._entries:
            usage = self._usage or ", ".join(self._entries)
            raise InputError(f"unknown {self.kind} {spec or name!r}; one of: {usage}")
        entry = self._entries[name]
        if isinstance(entry, str):
            module, _, attribute = entry.partition(":")
            loaded: T = getattr(importlib.import_module(module), attribute)
            return loaded
        return entry
