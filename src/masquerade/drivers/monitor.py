"""Joint speeds as a robot on the far side of a driver sees them: positions by arrival time.

The robot executes each command when it arrives and holds it until the next, so the speed that
matters is measured on the wall clock over a window (`WINDOW`, 0.2 s): for every command, the
distance from the last command received at least a window earlier, over the time between their
arrivals. A burst after a freeze and a jump after a silence both show up; the jitter of single
arrivals does not. `SpeedMonitor` is such a robot for the stream driver: a WebSocket client on
its own thread (for `masquerade soak --wall-seconds` and the tests).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass

from websockets.exceptions import ConnectionClosed
from websockets.sync.client import ClientConnection, connect

from masquerade.actions.commands import JointCommand, JointSpec
from masquerade.drivers.messages import HelloMessage, JointsMessage, decode

WINDOW = 0.2
"""Seconds over which the speed a robot sees is measured."""


@dataclass(frozen=True, slots=True)
class Arrival:
    """A joint command and the wall-clock second (monotonic) it reached the robot."""

    at: float
    command: JointCommand


def window_speeds(arrivals: Sequence[Arrival], names: Sequence[str], window: float = WINDOW) -> list[float]:
    """The highest speed of each named joint over any window, rad/s (0 for a joint never moved)."""
    index = {name: i for i, name in enumerate(names)}
    fastest = [0.0] * len(names)
    start = 0
    for end, last in enumerate(arrivals):
        while start + 1 < end and arrivals[start + 1].at <= last.at - window:
            start += 1
        first = arrivals[start]
        span = last.at - first.at
        if start == end or span < window:
            continue
        before = dict(zip(first.command.names, first.command.positions, strict=True))
        for name, position in zip(last.command.names, last.command.positions, strict=True):
            if name in before and name in index:
                i = index[name]
                fastest[i] = max(fastest[i], abs(position - before[name]) / span)
    return fastest


def speed_ratio(arrivals: Sequence[Arrival], joints: Sequence[JointSpec], window: float = WINDOW) -> float:
    """The highest joint speed seen over any window as a multiple of that joint's max_velocity."""
    speeds = window_speeds(arrivals, [spec.name for spec in joints], window)
    return max((speed / spec.max_velocity for speed, spec in zip(speeds, joints, strict=True)), default=0.0)


class SpeedMonitor:
    """A robot on the stream driver that keeps every joint command with its arrival time."""

    def __init__(self, url: str, open_timeout: float = 10.0) -> None:
        self.url = url
        self.arrivals: list[Arrival] = []
        self._connection: ClientConnection = connect(url, open_timeout=open_timeout)
        hello = decode(self._connection.recv(timeout=open_timeout))
        if not isinstance(hello, HelloMessage):
            raise ValueError(f"{url}: the first message is {hello.type}, not hello")
        self.joints = tuple(limits.spec() for limits in hello.joints)
        self._lock = threading.Lock()
        self._thread = threading.Thread(target=self._receive, name="masquerade-monitor", daemon=True)
        self._thread.start()

    def _receive(self) -> None:
        try:
            for text in self._connection:
                at = time.monotonic()
                message = decode(text)
                if isinstance(message, JointsMessage):
                    with self._lock:
                        self.arrivals.append(Arrival(at, message.command()))
        except ConnectionClosed:
            pass

    def ratio(self, joints: Sequence[JointSpec] | None = None) -> float:
        """The worst speed seen so far over max_velocity (of `joints`, default the hello's)."""
        with self._lock:
            arrivals = list(self.arrivals)
        return speed_ratio(arrivals, joints or self.joints)

    def close(self) -> None:
        self._connection.close()
        self._thread.join(5.0)
