"""The Cyclone DDS configuration of the ROS 2 side (driver and sources), importable without cyclonedds."""

from __future__ import annotations

import ipaddress
from collections.abc import Sequence
from xml.sax.saxutils import quoteattr


def network_config(interface: str, peers: Sequence[str] = ()) -> str:
    """Cyclone DDS on one network interface (a name such as eth0, or its address).

    With `peers` (addresses or host names of the other machines), discovery is by unicast to them
    and multicast is off, as Wi-Fi and loopback need; without, Cyclone discovers by multicast.
    """
    try:
        ipaddress.ip_address(interface)
        attribute = "address"
    except ValueError:
        attribute = "name"
    general = f"<Interfaces><NetworkInterface {attribute}={quoteattr(interface)}/></Interfaces>"
    discovery = (
        "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>"
    )
    if peers:
        general += "<AllowMulticast>false</AllowMulticast>"
        discovery += "<Peers>" + "".join(f"<Peer address={quoteattr(peer)}/>" for peer in peers) + "</Peers>"
    return (
        f"<CycloneDDS><Domain Id='any'><General>{general}</General>"
        f"<Discovery>{discovery}</Discovery></Domain></CycloneDDS>"
    )


# Discovery by unicast on the loopback interface: loopback has no multicast on most machines.
# Cyclone binds its receiving sockets to the wildcard address whatever the configuration, but with
# this one it neither sends to nor accepts discovery from any other interface (tests/ros2/test_network.py).
LOCALHOST_CONFIG = network_config("127.0.0.1", ["127.0.0.1"])
