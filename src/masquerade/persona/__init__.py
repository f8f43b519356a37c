"""The persona infuser: persona text + vocabulary → behaviour database (paper, section III-B).

    from masquerade.persona import load_persona, infuse, PRESETS

`load_persona(name_or_path, vocabulary)` gives the runtime a preset's shipped database or a file;
`infuse(persona, vocabulary, llm=None)` builds one (offline without an `llm`, see `llm.create_llm`).
Names resolve lazily so that `masquerade --help` does not import the infuser.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

_EXPORTS = {
    "PRESETS": "presets",
    "Preset": "presets",
    "load_persona": "presets",
    "infuse": "infuser",
    "InfuseOptions": "infuser",
    "Infusion": "infuser",
    "Summary": "infuser",
    "planned_calls": "infuser",
    "LLM": "llm",
    "LLMError": "llm",
    "LLM_BACKENDS": "llm",
    "create_llm": "llm",
    "AnswerCache": "cache",
    "build_offline": "offline",
    "read_text": "traits",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'masquerade.persona' has no attribute {name!r}")
    return getattr(import_module(f"masquerade.persona.{_EXPORTS[name]}"), name)
