"""What the runtime tells its subscribers (viewer, event log, metrics), and the JSONL event log.

The core loop only publishes; observers subscribe. Every event is a frozen dataclass with a time
stamp `t` (seconds on the runtime's clock) and a `kind`; a log line is `{"kind": ..., "t": ..., ...}`.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import IO, Any, ClassVar, Protocol

from pydantic import TypeAdapter, ValidationError

from masquerade.io import InputError, format_validation_error, jsonl_lines, open_output, write_line


@dataclass(frozen=True, slots=True)
class PersonFrame:
    """One person in one frame: keypoints (the robot's body frame, metres), observation and curiosity."""

    id: str
    keypoints: dict[str, tuple[float, float, float]]
    observation: str
    curiosity: float
    refined_curiosity: float
    heading: float


@dataclass(frozen=True, slots=True)
class SessionStart:
    """Once at the start: what runs, so a replay can rebuild the scene and the behaviour graph."""

    kind: ClassVar[str] = "session_start"
    t: float
    persona: str
    robot_urdf: str
    source: str
    database: dict[str, Any]
    robot_front: float = 0.0  # the robot config's `front`: the viewer turns the URDF so the body faces +x
    robot_base_height: float = 0.0  # the config's `base_height`: the viewer lifts the URDF onto the floor


@dataclass(frozen=True, slots=True)
class FrameEvent:
    kind: ClassVar[str] = "frame"
    t: float
    people: tuple[PersonFrame, ...]
    person_of_interest: str | None


@dataclass(frozen=True, slots=True)
class ObservationChange:
    kind: ClassVar[str] = "observation_change"
    t: float
    person: str
    previous: str | None
    observation: str


@dataclass(frozen=True, slots=True)
class PersonOfInterestChange:
    kind: ClassVar[str] = "person_of_interest"
    t: float
    previous: str | None
    person: str | None


@dataclass(frozen=True, slots=True)
class DecisionEvent:
    """The behaviour engine chose a state; `trigger` and `reason` say why."""

    kind: ClassVar[str] = "decision"
    t: float
    previous_state: str
    state: str
    motion: str
    face: str
    trigger: str
    person: str | None
    observation: str
    reason: str
    heading: float


@dataclass(frozen=True, slots=True)
class TransitionStart:
    kind: ClassVar[str] = "transition_start"
    t: float
    from_motion: str
    to_motion: str
    duration: float
    yaw_index: int


@dataclass(frozen=True, slots=True)
class JointsEvent:
    kind: ClassVar[str] = "joints"
    t: float
    names: tuple[str, ...]
    positions: tuple[float, ...]

    def __post_init__(self) -> None:
        if len(self.names) != len(self.positions):
            raise ValueError(f"{len(self.names)} joint names but {len(self.positions)} positions")


@dataclass(frozen=True, slots=True)
class FaceEvent:
    kind: ClassVar[str] = "face"
    t: float
    face: str
    emoji: str


@dataclass(frozen=True, slots=True)
class WatchdogEvent:
    """`status` is "lost" (no frame for the timeout: robot to safe idle) or "resumed"."""

    kind: ClassVar[str] = "watchdog"
    t: float
    status: str
    message: str


@dataclass(frozen=True, slots=True)
class WarningEvent:
    kind: ClassVar[str] = "warning"
    t: float
    message: str


Event = (
    SessionStart
    | FrameEvent
    | ObservationChange
    | PersonOfInterestChange
    | DecisionEvent
    | TransitionStart
    | JointsEvent
    | FaceEvent
    | WatchdogEvent
    | WarningEvent
)
EVENT_TYPES: dict[str, type[Any]] = {
    cls.kind: cls
    for cls in (
        SessionStart,
        FrameEvent,
        ObservationChange,
        PersonOfInterestChange,
        DecisionEvent,
        TransitionStart,
        JointsEvent,
        FaceEvent,
        WatchdogEvent,
        WarningEvent,
    )
}


class Subscriber(Protocol):
    def on_event(self, event: Event) -> None: ...


class EventBus:
    """Fan-out of events to subscribers, in the order they subscribed."""

    def __init__(self) -> None:
        self._subscribers: list[Subscriber] = []

    def subscribe(self, subscriber: Subscriber) -> None:
        self._subscribers.append(subscriber)

    def publish(self, event: Event) -> None:
        for subscriber in self._subscribers:
            subscriber.on_event(event)


def event_to_dict(event: Event) -> dict[str, Any]:
    return {"kind": event.kind, **asdict(event)}


_ADAPTERS = {kind: TypeAdapter(cls) for kind, cls in EVENT_TYPES.items()}


def event_from_json(line: str) -> Event:
    """Rebuild an event from its log line, checking every field's type (pydantic, strict: a log is
    written by the tool, so a string time or a short list is damage, not a format to guess at)."""
    data = json.loads(line)
    if not isinstance(data, dict):
        raise ValueError(f"an event is a JSON object, got {type(data).__name__}")
    adapter = _ADAPTERS.get(str(data.get("kind")))
    if adapter is None:
        raise ValueError(f"unknown event kind {data.get('kind')!r}")
    event: Event = adapter.validate_json(line, strict=True)
    return event


class EventLog:
    """A subscriber writing one JSON object per line, as it goes. Joint events are thinned to
    `joint_rate` Hz (0: none are written), but the first one after each decision and the last one
    of the run are always kept: metrics read motion starts and the run's end from them, so a log's
    metrics equal the run's own."""

    def __init__(self, path: Path, joint_rate: float = 25.0) -> None:
        self.path = Path(path)
        self._file: IO[str] = open_output(self.path)
        self._joint_period = 1.0 / joint_rate if joint_rate > 0 else float("inf")
        self._last_joint_t = float("-inf")
        self._decided = False
        self._unwritten: JointsEvent | None = None

    def on_event(self, event: Event) -> None:
        if isinstance(event, JointsEvent):
            if self._joint_period == float("inf"):
                return
            due = event.t - self._last_joint_t >= self._joint_period - 1e-9
            if not (due or self._decided):
                self._unwritten = event
                return
            self._last_joint_t = event.t
            self._decided = False
        elif isinstance(event, DecisionEvent):
            self._decided = True
        self._write(event)

    def _write(self, event: Event) -> None:
        self._unwritten = None
        write_line(self._file, json.dumps(event_to_dict(event), separators=(",", ":")))

    def close(self) -> None:
        if self._unwritten is not None:
            self._write(self._unwritten)
        self._file.close()


def read_event_log(path: Path) -> Iterator[Event]:
    """Events of a JSONL log in order; a bad line is an `InputError` naming the file, line and field
    (a last line cut off by a crash is left out with a warning)."""
    for where, line in jsonl_lines(Path(path)):
        try:
            yield event_from_json(line)
        except ValidationError as error:
            raise InputError(format_validation_error(error, where)) from None
        except ValueError as error:
            raise InputError(f"{where}: {error}") from None
