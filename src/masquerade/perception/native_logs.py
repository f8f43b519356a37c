"""MediaPipe's native start-up chatter, kept off the user's terminal; its errors still reach it.

Loading the Pose Landmarker prints about 50 lines to the process's stderr from C++: LiteRT and
TFLite (`INFO: …`, `WARNING: [model_load.cc:462] Sparsity tensors…` per tensor) and absl
(`W0000 00:00:… file.cc:81] …`). mediapipe 1.4 reads none of GLOG_minloglevel,
TF_CPP_MIN_LOG_LEVEL or an absl level from the environment and exports no log-level setter
(its one logging hook, `MpSetLoggingCallback`, adds an absl sink without silencing stderr, and the
LiteRT lines do not pass through absl), so the lines are filtered where they go: file descriptor
2 is captured while MediaPipe loads, runs its first frame and closes, and every line but those
INFO and WARNING ones is written on. Set MASQUERADE_NATIVE_LOGS=1 to see everything.
"""

from __future__ import annotations

import os
import re
import sys
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager

SHOW_ALL = "MASQUERADE_NATIVE_LOGS"
# LiteRT / TFLite's logger ("INFO: …", "WARNING: …") and absl's ("I1216 21:45:00.123456 42 file.cc:81] …",
# or "W0000 00:00:1797457859.399607 …" before absl is initialised), at INFO and WARNING severity only.
CHATTER = re.compile(rb"(?:INFO|WARNING): |[IW]\d{4} [\d:.]+ +\d+ [\w./-]+:\d+\] ")
# One capture at a time: two threads swapping fd 2 at once could leave it on a closed capture file.
_CAPTURING = threading.RLock()


@contextmanager
def captured_native_stderr() -> Iterator[list[bytes]]:
    """Within the block, file descriptor 2 goes to a file; the yielded list gets its lines when the
    block ends (or fails)."""
    lines: list[bytes] = []
    with _CAPTURING, tempfile.TemporaryFile() as capture:
        sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(capture.fileno(), 2)
        try:
            yield lines
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)
            capture.seek(0)
            lines.extend(capture)


@contextmanager
def quiet_native_logs() -> Iterator[None]:
    """Within the block, native INFO and WARNING lines on stderr are dropped; any other line, an
    error, a Python warning, is written to stderr when the block ends (or fails)."""
    if os.environ.get(SHOW_ALL):
        yield
        return
    lines: list[bytes] = []
    try:
        with captured_native_stderr() as lines:
            yield
    finally:
        kept = b"".join(line for line in lines if not CHATTER.match(line))
        if kept:
            os.write(2, kept)
