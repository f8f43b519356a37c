"""ROS 2 subscriptions in this process, in plain Cyclone DDS: what a robot's controllers would read."""

from __future__ import annotations

import time
from typing import Any

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.internal import InvalidSample
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic

from masquerade.ros2.dds import open_domain
from masquerade.ros2.msgs import dds_topic


class Ros2Reader:
    """Reliable keep-all readers of ROS topics (name → message type), every sample kept in order."""

    def __init__(self, domain_id: int, topics: dict[str, type]) -> None:
        self._domain = open_domain(domain_id)
        self._participant = DomainParticipant(domain_id)
        qos = Qos(Policy.Reliability.Reliable(max_blocking_time=0), Policy.History.KeepAll)
        self._readers = {
            name: DataReader(self._participant, Topic(self._participant, dds_topic(name), kind), qos)
            for name, kind in topics.items()
        }
        self.samples: dict[str, list[Any]] = {name: [] for name in topics}

    def wait_matched(self, *names: str, timeout: float = 10.0) -> None:
        deadline = time.monotonic() + timeout
        for name in names:
            while not self._readers[name].get_matched_publications():
                assert time.monotonic() < deadline, f"no publisher of {name} matched"
                time.sleep(0.01)

    def take(self) -> dict[str, list[Any]]:
        """Every sample received so far, by topic (not the notices of a writer that went away)."""
        for name, reader in self._readers.items():
            while batch := reader.take(N=1000):
                self.samples[name] += [s for s in batch if not isinstance(s, InvalidSample)]
        return self.samples

    def wait_for(self, name: str, count: int, timeout: float = 10.0) -> list[Any]:
        deadline = time.monotonic() + timeout
        while len(self.take()[name]) < count:
            assert time.monotonic() < deadline, f"{len(self.samples[name])} of {count} samples on {name}"
            time.sleep(0.005)
        return self.samples[name]
