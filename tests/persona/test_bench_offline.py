"""Offline builds of the ten presets (the brief asks for under 1 s each)."""

from __future__ import annotations

import pytest

from masquerade.behavior.database import Persona
from masquerade.persona.offline import build_offline
from masquerade.persona.presets import PRESETS


@pytest.mark.benchmark(group="persona-offline")
@pytest.mark.parametrize("preset", PRESETS, ids=[p.name for p in PRESETS])
def test_bench_offline_preset(benchmark, preset, vocab):
    persona = Persona(name=preset.title, description=preset.description)
    database, _ = benchmark(build_offline, persona, vocab)
    assert len(database.transitions) == len(database.states)
