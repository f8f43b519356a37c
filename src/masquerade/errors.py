"""The errors the `masquerade` command reports as one line and exit status 1, never a traceback.

`InputError` is the user's to fix (a bad file, flag or value); `LLMError` is a language model or
the network failing for good, not the input's fault; `PlanningError` is a motion that cannot be
planned, which the runtime survives by keeping the motion that plays.
"""

from __future__ import annotations

import importlib
from types import ModuleType


class MasqueradeError(Exception):
    """Any failure the CLI reports by its message alone."""


class InputError(MasqueradeError):
    """Bad input from a user or a file."""


class LLMError(MasqueradeError):
    """A language-model step failed for good; the message names the step and the reason."""


class PlanningError(MasqueradeError):
    """No trajectory could be planned between two states."""


class SourceError(MasqueradeError):
    """A pose source failed while running; the runtime raises it once the robot is at rest."""


# libraries that no extra can install: what to do instead
NOT_ON_PYPI = {"pyzed": "install the ZED SDK and its Python API (pyzed)"}


def require_extra(module: str, extra: str, user: str = "this") -> ModuleType:
    """Import an optional module (a library, or a masquerade module that imports one), or fail
    naming the missing library and the extra that provides it: "`user` needs viser: install
    masquerade[viewer]"."""
    try:
        return importlib.import_module(module)
    except ImportError as error:
        package = (error.name or module).partition(".")[0]
        advice = NOT_ON_PYPI.get(package, f"install masquerade[{extra}]")
        raise InputError(f"{user} needs {package}: {advice}") from None
