"""The live web view: an observer of the runtime's events, and the controls it hands back.

`open_viewer("viser")` serves the 3D scene and the panel on 127.0.0.1 (another address is warned
about); subscribe the returned viewer to the runtime's `EventBus`. The controls (pause and speed
where the clock may change, persona) call a `RuntimeControls` that the runtime (or a `Replay`)
provides, from the web server's threads; cross-origin connections and out-of-range values are
refused (`masquerade.viewer.access`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Protocol, runtime_checkable

from masquerade.errors import require_extra
from masquerade.events import Event
from masquerade.network import warn_if_exposed
from masquerade.registry import Registry
from masquerade.viewer.replay import Replay, replay_log


@runtime_checkable
class RuntimeControls(Protocol):
    """What a person may change from the view while the system runs."""

    @property
    def personas(self) -> Sequence[str]:
        """Names `set_persona` accepts, for the selector; empty hides it."""
        ...

    @property
    def clock_adjustable(self) -> bool:
        """Whether pause and speed are offered: never for a real robot, whose clock is the wall clock."""
        ...

    def set_paused(self, paused: bool) -> None: ...

    def set_speed(self, speed: float) -> None:
        """Simulation speed as a multiple of real time."""
        ...

    def set_persona(self, name: str) -> None: ...

    def notify(self, message: str) -> None:
        """Report what the view refused (a cross-origin connection, an out-of-range value)."""
        ...


@runtime_checkable
class Viewer(Protocol):
    @property
    def url(self) -> str: ...

    def on_event(self, event: Event) -> None: ...

    def close(self) -> None: ...


def _open_viser(host: str, port: int, controls: RuntimeControls | None) -> Viewer:
    warn_if_exposed("the live view", host)
    viser_view = require_extra("masquerade.viewer.viser_view", "viewer", "the viser viewer")
    viewer: Viewer = viser_view.ViserViewer(host=host, port=port, controls=controls)
    return viewer


VIEWERS: Registry[Callable[[str, int, RuntimeControls | None], Viewer]] = Registry(
    "viewer", {"viser": _open_viser}
)


def open_viewer(
    spec: str = "viser", host: str = "127.0.0.1", port: int = 8080, controls: RuntimeControls | None = None
) -> Viewer:
    """Start the viewer named `spec`; a busy port moves on to the next free one (see `Viewer.url`)."""
    return VIEWERS.get(spec)(host, port, controls)


__all__ = ["VIEWERS", "Replay", "RuntimeControls", "Viewer", "open_viewer", "replay_log"]
