"""Where skeletons come from: a `PoseSource` protocol and a registry keyed by the spec's prefix.

`open_source("sim:greeting")`, `open_source("replay:visit.jsonl")`, `open_source("camera:0")`, ...
The runtime drives time: it calls `read(t)` with its clock and gets the frame for that moment, or
None when there is no new frame (or the source has ended). A `blocking` source (a device, a network,
a pipe, a pose model) may take longer than a control tick to read: on the wall clock the runtime
reads it on its own thread (`newest.OffLoopSource`). Hardware sources import their libraries only
when opened and name the extra to install when they are missing.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from masquerade.errors import require_extra
from masquerade.perception.skeleton import Frame
from masquerade.registry import Registry


@runtime_checkable
class PoseSource(Protocol):
    """A stream of skeleton frames on the runtime's clock."""

    frame_rate: float
    duration: float | None  # seconds; None for a live source
    blocking: bool  # a read may wait on the world or on a pose model (False: computed from data)

    def read(self, t: float) -> Frame | None:
        """The newest frame at time t, or None when none is new (or the source has ended)."""
        ...

    def close(self) -> None: ...


# prefix → "module:function(argument, **options)"; imported only when used.
SOURCES: dict[str, str] = {
    "replay": "masquerade.perception.sources.replay:open_replay",
    "sim": "masquerade.perception.sources.scenario:open_scenario",
    "camera": "masquerade.perception.sources.camera:open_camera",
    "video": "masquerade.perception.sources.camera:open_video",
    "realsense": "masquerade.perception.sources.realsense:open_realsense",
    "zed": "masquerade.perception.sources.zed:open_zed",
    "loop": "masquerade.perception.sources.loop:open_loop",
    "rosbag": "masquerade.perception.sources.rosbag:open_rosbag",
    "ros2": "masquerade.perception.sources.ros2:open_ros2",
}

_OPENERS: Registry[Callable[..., PoseSource]] = Registry(
    "pose source", SOURCES, ", ".join(f"{kind}:..." for kind in SOURCES)
)


def open_source(spec: str, **options: Any) -> PoseSource:
    """Open `KIND[:ARGUMENT]`, e.g. `sim:cafe`, `replay:FILE.jsonl`, `replay:FILE.bvh`, `camera:0`, `zed`."""
    kind, _, argument = spec.partition(":")
    return _OPENERS.get(kind, spec)(argument, **options)


DEFAULT_MAX_PEOPLE = 2  # people a pose model tracks at most: at a café counter a guest and a companion


def pose_options(pose_model: Path | None, max_people: int | None) -> dict[str, Any]:
    """The options of the sources that run a pose model (camera, video, realsense), as given; a source
    ignores the options it has no use for, and an option not given keeps its default."""
    given = {"pose_model": pose_model, "max_people": max_people}
    return {name: value for name, value in given.items() if value is not None}


def require(module: str, extra: str) -> Any:
    """Import an optional library of a source, or fail with the extra that provides it."""
    return require_extra(module, extra, "this source")


__all__ = ["DEFAULT_MAX_PEOPLE", "SOURCES", "Frame", "PoseSource", "open_source", "pose_options", "require"]
