"""Who may talk to the live view: its own page on this machine, and only with in-range values.

Any web page the user visits can open a WebSocket to 127.0.0.1; a browser says which site it
comes from in `Origin`, and a page behind a rebinding DNS name shows in `Host`. A connection is
refused unless Host names this server on a loopback address and Origin, when present (browsers
always send it; local tools need not), is this server's own page. Values a control sends must lie
in its range; anything else is refused, put back and reported.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

LOOPBACK_NAMES = ("127.0.0.1", "localhost", "[::1]")


def refusal(headers: Mapping[str, str], host: str, port: int) -> str | None:
    """Why a WebSocket handshake with these headers is refused, or None when it is this view's own."""
    names = {*LOOPBACK_NAMES, f"[{host}]" if ":" in host else host}
    allowed = {f"{name}:{port}" for name in names}
    asked_host = headers.get("Host", "")
    if asked_host not in allowed:
        return f"Host {asked_host!r} is not this view ({', '.join(sorted(allowed))})"
    origin = headers.get("Origin")
    if origin is not None and origin not in {f"http://{name}" for name in allowed}:
        return f"cross-origin connection from {origin!r}"
    return None


def guard_connections(server: Any, host: str, notify: Callable[[str], None]) -> set[int]:
    """Close every connection `refusal` refuses before any of its messages is handled; returns the
    refused client ids (for the controls to ignore, should a message slip through).

    viser has no handshake hook; its WebSocket server awaits connect callbacks before it reads a
    connection's first message, so the check is a connect callback on that (private) server."""
    infra = server._websock_server
    refused: set[int] = set()

    async def check(client: Any) -> None:
        connection = infra._live_connections.get(client.client_id)
        if connection is None:
            return
        reason = refusal(connection.request.headers, host, server.get_port())
        if reason is not None:
            refused.add(client.client_id)
            notify(f"viewer connection refused: {reason}")
            await connection.close(1008, "refused")

    infra.on_client_connect(check)
    return refused


def in_range(value: object, low: float, high: float) -> bool:
    """A finite number (not a bool) within [low, high]."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return False
    return math.isfinite(value) and low <= value <= high
