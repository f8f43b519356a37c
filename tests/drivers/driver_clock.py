"""A wall clock the driver tests move by hand, injected where a real robot reads time.monotonic."""

from __future__ import annotations


class ManualClock:
    """Monotonic seconds that stand still until the test sets `now`."""

    def __init__(self, now: float = 100.0) -> None:
        self.now = now

    def __call__(self) -> float:
        return self.now
