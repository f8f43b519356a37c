"""The DDS side of a ROS 2 node in plain Cyclone DDS: the domain number, its configuration, XCDR1.

Shared by the ros2 driver (out) and the ros2 pose source (in), so neither stage imports the other.
"""

from __future__ import annotations

import os
from weakref import WeakValueDictionary

from cyclonedds.core import Policy
from cyclonedds.domain import Domain

from masquerade.ros2.config import LOCALHOST_CONFIG

# rmw_cyclonedds reads and writes the original CDR encoding (XCDR1), not XCDR2.
XCDR1 = Policy.DataRepresentation(use_cdrv0_representation=True)

# A DDS domain is configured once per process; participants on the same domain share it.
_domains: WeakValueDictionary[int, Domain] = WeakValueDictionary()


def ros_domain_id() -> int:
    value = os.environ.get("ROS_DOMAIN_ID") or "0"  # unset or empty: ROS 2 uses domain 0
    if not value.isdigit() or int(value) > 232:
        raise ValueError(f"ROS_DOMAIN_ID={value!r} is not a DDS domain number (0 to 232)")
    return int(value)


def open_domain(domain_id: int) -> Domain | None:
    """The loopback-only domain, unless `CYCLONEDDS_URI` says how to configure Cyclone DDS.

    Keep the returned domain while its participants live. None: Cyclone's own configuration applies.
    """
    if os.environ.get("CYCLONEDDS_URI"):
        return None
    domain = _domains.get(domain_id)
    if domain is None:
        domain = _domains[domain_id] = Domain(domain_id, LOCALHOST_CONFIG)
    return domain
