"""The Cyclone DDS configuration of the ROS 2 side (driver and sources), importable without cyclonedds."""

# Discovery by unicast on the loopback interface: loopback has no multicast on most machines.
LOCALHOST_CONFIG = (
    "<CycloneDDS><Domain Id='any'><General><Interfaces><NetworkInterface address='127.0.0.1'/>"
    "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
    "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>"
    "<Peers><Peer address='127.0.0.1'/></Peers></Discovery></Domain></CycloneDDS>"
)
