"""Reading off the caller's thread: the newest of what a blocking read gives, never a queue.

`Newest` calls a blocking read again and again on a daemon thread and keeps only its latest result.
A camera uses it for its captures (the pose model then works on now, not on a backlog), and the
runtime for a whole blocking source (`OffLoopSource`), so that its control loop never waits on a
device, a network, a pipe or a pose model. A read that never returns holds only its own thread:
`close` gives up on it after `CLOSE_TIMEOUT` and leaves it to the process's exit.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from typing import Generic, TypeVar

from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import PoseSource

log = logging.getLogger("masquerade")

T = TypeVar("T")

# how long `close` waits for a read to return: a read that is not stuck returns within a frame
# period plus the pose model's slowest frame (about 0.1 s measured with 4 people)
CLOSE_TIMEOUT = 1.0


class Newest(Generic[T]):
    """Calls `read` on its own daemon thread, again and again, keeping only the newest result.

    `read` returns an item, or None when it has nothing new (the thread then waits `idle` s before
    asking again). An exception ends the thread and is raised by `take`, once, after the item it
    had already given; it is how a failing device or a capture that ended is reported.
    """

    def __init__(self, read: Callable[[], T | None], *, name: str, idle: float = 0.0) -> None:
        self._read, self._idle = read, idle
        self._item: T | None = None
        self._error: Exception | None = None
        self._new = threading.Condition()
        self._stop = threading.Event()
        self.produced = 0
        self.taken = 0
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                item = self._read()
            except Exception as error:  # any read's failure is the taker's to report
                with self._new:
                    self._error = error
                    self._new.notify_all()
                return
            if item is None:
                self._stop.wait(self._idle)
                continue
            with self._new:
                self._item = item
                self.produced += 1
                self._new.notify_all()

    def take(self, timeout: float = 0.0) -> T | None:
        """The newest item not taken yet, waiting up to `timeout` s for one; None when none came."""
        with self._new:
            if self._item is None and self._error is None and not self._stop.is_set():
                self._new.wait(timeout)
            item, self._item = self._item, None
            if item is None and self._error is not None:
                error, self._error = self._error, None
                raise error
        if item is not None:
            self.taken += 1
        return item

    @property
    def dropped(self) -> int:
        """Items replaced by a newer one before anyone took them."""
        return self.produced - self.taken - (self._item is not None)

    def close(self) -> bool:
        """Stop reading; True once the thread has ended, False when its read is stuck (then whatever
        it reads from must be left open: closing it under a running read is not safe)."""
        self._stop.set()
        with self._new:
            self._new.notify_all()
        self._thread.join(timeout=CLOSE_TIMEOUT)
        return not self._thread.is_alive()


class OffLoopSource:
    """A blocking pose source read on its own thread: `read(t)` never waits.

    The thread reads the inner source at the latest time the loop asked for, so each frame carries
    the runtime time its read began; `read` hands over the newest frame that arrived since the last
    call (None when none did) and raises what the inner source raised.
    """

    blocking = False  # this one never blocks

    def __init__(self, inner: PoseSource, name: str) -> None:
        self.inner, self.name = inner, name
        self.frame_rate = inner.frame_rate
        self.duration = inner.duration
        self._t = 0.0
        self._reader: Newest[Frame] | None = None

    def read(self, t: float) -> Frame | None:
        self._t = t
        if self._reader is None:  # started by the loop's first read, so frames carry its time
            self._reader = Newest(self._read, name=f"source {self.name}", idle=0.5 / self.frame_rate)
        return self._reader.take()

    def _read(self) -> Frame | None:
        return self.inner.read(self._t)

    def close(self) -> None:
        if self._reader is not None and not self._reader.close():
            log.warning("%s: a read is still blocked; the source is left to the process's exit", self.name)
            return
        self.inner.close()
