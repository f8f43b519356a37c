"""Evaluation: behaviour metrics from event logs and the analysis of a real user study.

`statsmodels`, `pandas` and `matplotlib` are the `evaluation` extra; they are imported only by the
functions that need them, so `masquerade metrics` and `masquerade --help` run without them.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from masquerade.io import InputError


def import_extra(module: str) -> ModuleType:
    """Import a module of the `evaluation` extra, or say how to install it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        raise InputError(f"{module} is not installed: install masquerade[evaluation]") from None
