"""Replaying a JSONL event log into a viewer at the pace it was recorded.

A replay plays to a person watching, so it is paced by a real clock; the clock and the sleep are
arguments so tests run it on a fake one. `Replay` is also the view's `RuntimeControls` for the
replay: pause and speed work as they do live; the persona is the one recorded.
"""

from __future__ import annotations

import math
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from xml.etree import ElementTree

from masquerade.actions.robot import robot_config_path
from masquerade.actions.robot_config import RobotConfig
from masquerade.events import SessionStart, Subscriber, read_event_log
from masquerade.io import InputError, load_model


class Replay:
    """Feeds the events of `path` to a subscriber, `speed` times faster than they were recorded."""

    personas: tuple[str, ...] = ()

    def __init__(
        self,
        path: Path | str,
        speed: float = 1.0,
        *,
        clock: Callable[[], float] = time.monotonic,
        sleep: Callable[[float], None] = time.sleep,
        poll: float = 0.05,
    ) -> None:
        self.path = Path(path)
        self._clock = clock
        self._sleep = sleep
        self._poll = poll
        self._lock = threading.Lock()
        self._paused = False
        self.speed = 1.0
        self.set_speed(speed)

    clock_adjustable = True  # a replay's clock drives no robot

    def notify(self, message: str) -> None:
        print(f"warning: {message}", file=sys.stderr)

    def set_speed(self, speed: float) -> None:
        """`math.inf` plays as fast as the subscriber takes the events."""
        if not speed > 0:
            raise ValueError(f"replay speed must be positive, got {speed}")
        with self._lock:
            self.speed = speed

    def set_paused(self, paused: bool) -> None:
        with self._lock:
            self._paused = paused

    def set_persona(self, name: str) -> None:
        raise ValueError(f"a replay shows the persona it recorded; cannot switch to {name!r}")

    def run(self, subscriber: Subscriber) -> int:
        """Play the whole log; returns the number of events delivered."""
        delivered = 0
        previous_t: float | None = None
        previous_wall = self._clock()
        for event in read_event_log(self.path):
            if isinstance(event, SessionStart):
                event = replace(event, robot_urdf=str(log_robot(event.robot_urdf)))
            if previous_t is not None:
                previous_wall = self._wait(previous_wall, event.t - previous_t)
            previous_t = event.t
            subscriber.on_event(event)
            delivered += 1
        return delivered

    def _wait(self, since_wall: float, log_seconds: float) -> float:
        """Sleep until `log_seconds` of log time after `since_wall` (paused time excluded); the deadline.

        Deadlines are chained rather than measured from each delivery, so the time the subscriber
        takes does not add up over a long log; a subscriber slower than the log catches up.
        """
        deadline = since_wall
        while True:
            with self._lock:
                paused, speed = self._paused, self.speed
            now = self._clock()
            if paused:
                self._sleep(self._poll)
                since_wall += self._clock() - now
                continue
            deadline = since_wall + (max(log_seconds, 0.0) / speed if math.isfinite(speed) else 0.0)
            if deadline <= now:
                return deadline
            self._sleep(min(deadline - now, self._poll))


def log_robot(urdf: str) -> Path:
    """The URDF a log's session names, resolved like `--robot`: the file where it was recorded, else
    the shipped robot of that file's name (a log from another machine); what is not a URDF robot
    model is refused, since the view would otherwise parse any file the log points at."""
    path = Path(urdf)
    if not path.is_file():
        config_path = robot_config_path(path.stem)
        path = config_path.parent / load_model(RobotConfig, config_path).urdf
    try:
        is_robot = path.suffix == ".urdf" and ElementTree.parse(path).getroot().tag == "robot"
    except (ElementTree.ParseError, OSError):
        is_robot = False
    if not is_robot:
        raise InputError(f"{urdf}: the log's robot_urdf is not a URDF robot model")
    return path


def replay_log(path: Path | str, viewer: Subscriber, speed: float = 1.0) -> int:
    """Play the event log at `path` into `viewer` at its time stamps; the number of events played."""
    return Replay(path, speed).run(viewer)
