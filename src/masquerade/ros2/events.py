"""What masquerade perceives and decides, published on ROS 2 for other nodes (a runtime subscriber).

Topics (ROS names), stamped with the runtime's clock:
- `NAMESPACE/people` (std_msgs/String, JSON, each frame): per person the observation, curiosity,
  refined curiosity, heading, whether they are the person of interest, and their ROS4HRI body id;
- `NAMESPACE/decision` (std_msgs/String, JSON, each decision): state, motion, face, trigger, reason;
- `/humans/bodies/tracked` (hri_msgs/IdsList, each frame): the ROS4HRI ids of the bodies seen;
- `/humans/bodies/<id>/engagement_status` (hri_msgs/EngagementLevel, each frame): ENGAGED for the
  person of interest, ENGAGING while someone else's refined curiosity rises, DISENGAGED otherwise.
ROS4HRI ids name topics, so a masquerade id becomes `body_<id>` with non-word characters as `_`.
"""

from __future__ import annotations

import json
import re

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.topic import Topic

from masquerade.events import DecisionEvent, Event, FrameEvent, PersonFrame, event_to_dict
from masquerade.ros2.dds import XCDR1, open_domain, ros_domain_id
from masquerade.ros2.hri_msgs import Engagement, EngagementLevel, IdsList
from masquerade.ros2.msgs import Header, String, Time, dds_topic

DEFAULT_NAMESPACE = "/masquerade"
QOS = Qos(
    Policy.Reliability.Reliable(max_blocking_time=0),
    Policy.Durability.Volatile,
    Policy.History.KeepLast(10),
    XCDR1,
)


def body_id(person: str) -> str:
    """The ROS4HRI body id of a masquerade person id: a valid ROS name token."""
    return "body_" + re.sub(r"\W", "_", person)


class EventPublisher:
    """Subscribe it to the runtime's bus; `close()` removes its DDS writers."""

    def __init__(self, namespace: str = DEFAULT_NAMESPACE, domain_id: int | None = None) -> None:
        self.domain_id = ros_domain_id() if domain_id is None else domain_id
        self.namespace = "/" + namespace.strip("/")
        self._domain = open_domain(self.domain_id)
        self._participant = DomainParticipant(self.domain_id)
        self._people = self._writer(f"{self.namespace}/people", String)
        self._decisions = self._writer(f"{self.namespace}/decision", String)
        self._tracked = self._writer("/humans/bodies/tracked", IdsList)
        self._engagement: dict[str, DataWriter] = {}
        self._refined: dict[str, float] = {}

    def _writer(self, topic: str, kind: type) -> DataWriter:
        return DataWriter(self._participant, Topic(self._participant, dds_topic(topic), kind), QOS)

    def on_event(self, event: Event) -> None:
        if isinstance(event, FrameEvent):
            self._on_frame(event)
        elif isinstance(event, DecisionEvent):
            self._decisions.write(String(data=json.dumps(event_to_dict(event))))

    def _on_frame(self, event: FrameEvent) -> None:
        header = Header(stamp=Time.of(event.t))
        people = [
            {
                "id": p.id,
                "body_id": body_id(p.id),
                "observation": p.observation,
                "curiosity": p.curiosity,
                "refined_curiosity": p.refined_curiosity,
                "heading": p.heading,
                "person_of_interest": p.id == event.person_of_interest,
            }
            for p in event.people
        ]
        self._people.write(
            String(
                data=json.dumps(
                    {"t": event.t, "people": people, "person_of_interest": event.person_of_interest}
                )
            )
        )
        self._tracked.write(IdsList(header=header, ids=[body_id(p.id) for p in event.people]))
        for person in event.people:
            level = self._level(person, event.person_of_interest)
            self._engagement_writer(person.id).write(EngagementLevel(header=header, level=int(level)))
        for gone in self._engagement.keys() - {p.id for p in event.people}:
            del self._engagement[gone], self._refined[gone]

    def _level(self, person: PersonFrame, person_of_interest: str | None) -> Engagement:
        previous = self._refined.get(person.id, 0.0)
        self._refined[person.id] = person.refined_curiosity
        if person.id == person_of_interest:
            return Engagement.ENGAGED
        return Engagement.ENGAGING if person.refined_curiosity > previous else Engagement.DISENGAGED

    def _engagement_writer(self, person: str) -> DataWriter:
        writer = self._engagement.get(person)
        if writer is None:
            topic = f"/humans/bodies/{body_id(person)}/engagement_status"
            writer = self._engagement[person] = self._writer(topic, EngagementLevel)
        return writer

    def close(self) -> None:
        # cyclonedds deletes a DDS entity (and its children) once Python drops the last reference.
        self._engagement.clear()
        del self._people, self._decisions, self._tracked, self._participant, self._domain
