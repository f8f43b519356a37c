"""`rosbag:DIR[#TOPIC]`: the ZED ROS 2 wrapper's body tracking replayed from a rosbag2 bag (sqlite3 or mcap).

Read with rosbags (no ROS installation), streamed message by message. Times are the messages' header
stamps, the first at t = 0, so the runtime's clock replays the bag at its own pace (`run`) or as fast
as possible on a simulated clock (`run --simulated`, `observe`, `record`). Without a topic, the bag's one
`zed_msgs/msg/ObjectsStamped` topic is used and named on stderr.
"""

from __future__ import annotations

import sys
from collections.abc import Generator
from pathlib import Path
from typing import Any

from masquerade.io import InputError
from masquerade.perception.formats.camera import CameraPose
from masquerade.perception.formats.zed_ros import skeletons_from_objects, stamp_seconds
from masquerade.perception.skeleton import Frame
from masquerade.perception.sources import require
from masquerade.ros2.definitions import OBJECTS_STAMPED, typestore


class RosbagSource:
    """Frames of one ObjectsStamped topic of a bag; `read(t)` gives the newest frame stamped by t."""

    blocking = False  # a local file, decoded a message at a time

    def __init__(self, path: Path, topic: str = "", *, camera: CameraPose | None = None) -> None:
        highlevel = require("rosbags.highlevel", "rosbag")
        self.path = path
        self._camera = camera
        try:
            self._reader = highlevel.AnyReader([path], default_typestore=typestore())
            self._reader.open()
        except Exception as error:  # rosbags raises several kinds (metadata, storage, sqlite, hashes)
            raise InputError(f"{path}: not a readable rosbag2 bag: {_first_line(error)}") from None
        self._connection = self._pick(topic)
        self.topic: str = self._connection.topic
        count = self._connection.msgcount
        span = self._span()
        self.frame_rate = (count - 1) / span if count > 1 and span > 0 else 30.0
        self.duration: float | None = span + 1.0 / self.frame_rate
        self._messages = self._frames()
        self._pending: Frame | None = next(self._messages, None)
        if self._pending is None:
            raise InputError(f"{path}: topic {self.topic} has no messages")

    def _pick(self, topic: str) -> Any:
        types = {c.topic: c.msgtype for c in self._reader.connections}
        listing = ", ".join(f"{name} ({kind})" for name, kind in sorted(types.items())) or "none"
        if topic:
            if topic not in types:
                raise InputError(f"{self.path}: no topic {topic}; its topics: {listing}")
            if types[topic] != OBJECTS_STAMPED:
                raise InputError(f"{self.path}: topic {topic} is {types[topic]}, not {OBJECTS_STAMPED}")
        else:
            candidates = sorted(name for name, kind in types.items() if kind == OBJECTS_STAMPED)
            if len(candidates) != 1:
                found = "no" if not candidates else f"{len(candidates)} ({', '.join(candidates)}), pick one:"
                raise InputError(
                    f"{self.path}: {found} {OBJECTS_STAMPED} topics; use rosbag:DIR#TOPIC (topics: {listing})"
                )
            topic = candidates[0]
        connection = next(c for c in self._reader.connections if c.topic == topic)
        print(f"rosbag: {self.path}: reading {topic} ({connection.msgcount} messages)", file=sys.stderr)
        return connection

    def _span(self) -> float:
        """Seconds from the topic's first to its last message by the bag's log times (read, not decoded)."""
        times = [stamp for _, stamp, _ in self._reader.messages(connections=[self._connection])]
        return (max(times) - min(times)) * 1e-9 if times else 0.0

    def _frames(self) -> Generator[Frame, None, None]:
        start: float | None = None
        last = float("-inf")
        for number, (_, _, raw) in enumerate(self._reader.messages(connections=[self._connection]), 1):
            where = f"{self.path}: {self.topic} message {number}"
            try:
                message = self._reader.deserialize(raw, OBJECTS_STAMPED)
            except Exception as error:  # a truncated or foreign message: name it, never a traceback
                raise InputError(f"{where}: cannot decode: {_first_line(error)}") from None
            try:
                skeletons = tuple(skeletons_from_objects(message.objects, self._camera))
            except (ValueError, AttributeError) as error:  # a body format or a definition we cannot read
                raise InputError(f"{where}: {error}") from None
            stamp = stamp_seconds(message.header)
            start = stamp if start is None else start
            if stamp - start < last:
                continue  # stamped before the frame already given: the bag's clock does not go back
            last = stamp - start
            yield Frame(last, skeletons)

    def read(self, t: float) -> Frame | None:
        newest = None
        while self._pending is not None and self._pending.t <= t + 1e-6:
            newest, self._pending = self._pending, next(self._messages, None)
        return newest

    def close(self) -> None:
        self._messages.close()
        self._reader.close()


def _first_line(error: BaseException) -> str:
    text = str(error).strip() or type(error).__name__
    return text.splitlines()[0]


def open_rosbag(argument: str, *, camera: CameraPose | None = None, **_options: object) -> RosbagSource:
    """`rosbag:DIR` or `rosbag:DIR#TOPIC` (a rosbag2 directory, or its .db3/.mcap file)."""
    location, _, topic = argument.partition("#")
    if not location:
        raise InputError("rosbag needs a bag: rosbag:DIR or rosbag:DIR#TOPIC")
    path = Path(location)
    if path.is_file():  # a bag's storage file: rosbags opens the directory holding its metadata.yaml
        path = path.parent
    if not path.is_dir():
        raise InputError(f"{path}: no such bag directory")
    return RosbagSource(path, topic, camera=camera)
