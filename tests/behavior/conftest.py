from __future__ import annotations

import json
from importlib import resources

import pytest

from masquerade.behavior.database import BehaviorDatabase
from masquerade.vocabulary import default_vocabulary


@pytest.fixture
def vocabulary():
    return default_vocabulary()


@pytest.fixture
def example_data() -> dict:
    """The hand-written example database as plain data, to break in tests."""
    text = (resources.files("masquerade") / "data" / "personas" / "shy_librarian.json").read_text()
    return json.loads(text)


@pytest.fixture
def example(example_data) -> BehaviorDatabase:
    return BehaviorDatabase.model_validate(example_data)
