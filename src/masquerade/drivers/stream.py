"""The stream driver: a WebSocket server that any robot controller or screen can subscribe to.

Messages are JSON text frames in the `masquerade.drivers/1` format (`masquerade.drivers.messages`,
JSON Schema: `masquerade schema drivers`). A subscriber first gets `hello` (the joints and their
limits), then the current face and joint state, then every command as it is sent. The server
runs its own asyncio loop on a background thread: `send` only hands the encoded message to that
loop, so the control loop never waits for the network or for a slow subscriber. Anything a
subscriber sends is ignored.
"""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Sequence

from websockets.asyncio.server import Server, ServerConnection, broadcast, serve

from masquerade.actions.commands import FaceCommand, JointCommand, JointSpec
from masquerade.actions.face_svg import face_svg
from masquerade.drivers.base import Driver
from masquerade.drivers.messages import FaceMessage, HelloMessage, JointLimits, JointsMessage, encode
from masquerade.drivers.safety import ViolationCallback

DEFAULT_PORT = 8765
START_TIMEOUT = 10.0
CLOSE_TIMEOUT = 1.0


class StreamDriver(Driver):
    def __init__(
        self,
        joints: Sequence[JointSpec],
        host: str = "127.0.0.1",
        port: int = DEFAULT_PORT,
        on_violation: ViolationCallback | None = None,
    ) -> None:
        super().__init__(joints, on_violation)
        self._hello = encode(HelloMessage(joints=tuple(JointLimits.of(spec) for spec in self.joints)))
        self._last_face: str | None = None
        self._last_joints: str | None = None
        self._clients: set[ServerConnection] = set()
        self._loop = asyncio.new_event_loop()
        self._server: Server | None = None
        self._started = threading.Event()
        self._error: BaseException | None = None
        self._thread = threading.Thread(
            target=self._run, args=(host, port), name="masquerade-stream", daemon=True
        )
        self._thread.start()
        if not self._started.wait(START_TIMEOUT) or self._server is None:
            raise OSError(
                f"stream driver cannot listen on {host}:{port}: {self._error or 'the server did not start'}"
            )
        bound_host, bound_port = self._server.sockets[0].getsockname()[:2]
        self.url: str = f"ws://{bound_host}:{bound_port}"

    def _run(self, host: str, port: int) -> None:
        asyncio.set_event_loop(self._loop)
        try:
            self._server = self._loop.run_until_complete(self._listen(host, port))
        except OSError as error:
            self._error = error
        finally:
            self._started.set()
        if self._server is not None:
            self._loop.run_forever()
        self._loop.close()

    async def _listen(self, host: str, port: int) -> Server:
        # A subscriber that stopped reading must not hold up close() for long.
        return await serve(self._subscriber, host, port, close_timeout=CLOSE_TIMEOUT)

    async def _subscriber(self, connection: ServerConnection) -> None:
        await connection.send(self._hello)
        for current in (self._last_face, self._last_joints):
            if current is not None:
                await connection.send(current)
        self._clients.add(connection)
        try:
            async for _ in connection:
                pass
        finally:
            self._clients.discard(connection)

    @property
    def subscribers(self) -> int:
        return len(self._clients)

    def _publish(self, text: str) -> None:
        self._loop.call_soon_threadsafe(broadcast, self._clients, text)

    def _forward(self, command: JointCommand) -> None:
        self._last_joints = encode(JointsMessage.of(command))
        self._publish(self._last_joints)

    def _show(self, face: FaceCommand) -> None:
        message = FaceMessage(t=face.t, face=face.face, emoji=face.emoji, svg=face_svg(face.face))
        self._last_face = encode(message)
        self._publish(self._last_face)

    async def _shutdown(self) -> None:
        if self._server is not None:
            self._server.close()
            await self._server.wait_closed()

    def _close(self) -> None:
        asyncio.run_coroutine_threadsafe(self._shutdown(), self._loop).result(START_TIMEOUT)
        self._loop.call_soon_threadsafe(self._loop.stop)
        self._thread.join(START_TIMEOUT)
