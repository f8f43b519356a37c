from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import pytest

from masquerade.bvh import read_bvh
from masquerade.perception.config import PerceptionConfig
from masquerade.perception.engine import Perception
from masquerade.perception.formats.bvh import place_bvh
from masquerade.vocabulary import Observation

Reading = list[Observation]


@pytest.fixture(scope="session")
def mocap(shared_data: Path) -> Path:
    return shared_data / "mocap" / "bandai_namco"


@pytest.fixture
def read_clip(mocap: Path) -> Callable[..., Reading]:
    """Run a Bandai Namco clip through the perception engine; one observation per frame."""

    def run(
        name: str, distance: float = 2.0, facing_degrees: float = 0.0, config: PerceptionConfig | None = None
    ) -> Reading:
        clip = read_bvh(mocap / f"dataset-1_{name}.bvh")
        frames = place_bvh(clip, distance=distance, facing=math.radians(facing_degrees), person_id="a")
        perception = Perception(config=config)
        readings = []
        for frame in frames:
            (guest,) = perception.update(frame)
            readings.append(guest.observation)
        return readings

    return run
