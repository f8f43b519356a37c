"""Browser fixtures of the viewer tests: Debian's headless Chromium driven by Playwright (no download)."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from browser_helpers import CHROMIUM, CHROMIUM_ARGS, VIEWPORT
from playwright.sync_api import Page, sync_playwright

from masquerade.viewer import RuntimeControls, open_viewer
from masquerade.viewer.viser_view import ViserViewer


@pytest.fixture
def page(tmp_path: Path) -> Iterator[Page]:
    if not CHROMIUM.exists():
        message = f"{CHROMIUM} is missing: `apt-get install chromium` (`make test` does it as root)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    with sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            str(tmp_path / "profile"),
            executable_path=str(CHROMIUM),
            headless=True,
            args=CHROMIUM_ARGS,
            viewport=VIEWPORT,
        )
        try:
            yield context.pages[0] if context.pages else context.new_page()
        finally:
            context.close()


@pytest.fixture
def viewer(controls: RuntimeControls) -> Iterator[ViserViewer]:
    """A live viser view on a free loopback port, driving the test module's own `controls`."""
    opened = open_viewer("viser", port=0, controls=controls)
    assert isinstance(opened, ViserViewer)
    yield opened
    opened.close()


@pytest.fixture
def view() -> Iterator[ViserViewer]:
    """A live viser view on a free loopback port, with no runtime behind it (a replay's, a demo's scene)."""
    opened = open_viewer("viser", port=0)
    assert isinstance(opened, ViserViewer)
    yield opened
    opened.close()
