"""Servers listen on loopback by default; another address is the user's explicit choice, and warned about."""

from __future__ import annotations

import ipaddress
import sys


def warn_if_exposed(what: str, host: str) -> None:
    """One line on stderr when a server is given an address other than loopback."""
    try:
        loopback = host == "localhost" or ipaddress.ip_address(host).is_loopback
    except ValueError:  # a host name: it may resolve to anything
        loopback = False
    if not loopback:
        print(
            f"warning: {what} listens on {host}, reachable from other machines; "
            "use 127.0.0.1 unless the robot is elsewhere on a trusted network",
            file=sys.stderr,
        )
