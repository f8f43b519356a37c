"""The two set-up commands: `make demo` installs only what the demo needs, `make test` the rest."""

from __future__ import annotations

import shutil
import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parents[1]
DEMO_EXTRAS = {"robot", "viewer"}


def extras() -> dict[str, list[str]]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    return project["optional-dependencies"]


def distribution(requirement: str) -> str:
    return canonicalize_name(Requirement(requirement).name)


def installed_with(names: set[str]) -> set[str]:
    """The distributions and everything they require (without their own extras), as installed."""
    seen: set[str] = set()
    todo = list(names)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        try:
            requires = metadata.requires(name) or []
        except metadata.PackageNotFoundError:
            continue
        for text in requires:
            requirement = Requirement(text)
            if requirement.marker is None or requirement.marker.evaluate({"extra": ""}):
                todo.append(canonicalize_name(requirement.name))
    return seen


@pytest.mark.skipif(shutil.which("make") is None, reason="needs make")
def test_make_demo_installs_the_demo_extras_only():
    planned = subprocess.run(
        ["make", "-n", "-B", "-C", str(ROOT), "demo"], capture_output=True, text=True, check=True
    ).stdout
    installs = [line for line in planned.splitlines() if "pip install" in line and "-e" in line]
    assert installs == [".venv/bin/python -m pip install -q -e '.[robot,viewer]'"]


@pytest.mark.slow
def test_the_demo_runs_without_any_other_extra():
    """Every module of the extras the demo does not install is made unimportable, then the demo runs."""
    demo = installed_with({distribution(r) for name in DEMO_EXTRAS for r in extras()[name]})
    others = {distribution(r) for name, reqs in extras().items() if name not in DEMO_EXTRAS for r in reqs}
    others -= demo | {"masquerade"}
    modules = {
        m
        for m, dists in metadata.packages_distributions().items()
        if {canonicalize_name(d) for d in dists} & others
    }
    assert {"openai", "pandas", "playwright"} <= modules, "the blocked set is read from pyproject.toml"
    script = f"""
import sys
class Block:
    def find_spec(self, name, path=None, target=None):
        if name.partition(".")[0] in {sorted(modules)!r}:
            raise ImportError(f"{{name}} is not installed by make demo", name=name)
sys.meta_path.insert(0, Block())
from masquerade.cli import main
main(["demo", "--seconds", "2", "--port", "0"])
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "the live view is at http://" in done.stdout
