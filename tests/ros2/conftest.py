from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from tests.ros2.zed_data import official_typestore, walk

from masquerade.perception.skeleton import Frame


@pytest.fixture(scope="session")
def zed_store(shared_data: Path) -> Any:
    return official_typestore(shared_data)


@pytest.fixture(scope="session")
def walk_frames(shared_data: Path) -> tuple[Frame, ...]:
    return walk(shared_data)
