"""The live viewer of ``m2occ serve --foxglove HOST:PORT``: the frames this instance answers, served to Foxglove
and Lichtblick over the Foxglove WebSocket protocol.

What a viewer gets is what ``m2occ predict --mcap`` records (``m2occ.viz.foxglove.frame_messages``): the request's
images and calibration, the grid, the view statuses and labels, on the same topics, so
``deploy/foxglove/layout.json`` shows a live instance as it shows a recording.

Off the request path. ``offer`` runs in the inference thread after each reply and only puts the reply on a
bounded hand-over queue, and not even that while no viewer is subscribed. A converter thread turns replies into
messages, and the viewer's own event loop (in its own thread, never the one that serves REST and gRPC) fans
each frame out into every subscribed viewer's queue of ``queue_frames`` frames. A viewer that reads slower than
frames come (or not at all) loses its oldest queued frame for each new one. Every frame a viewer loses is
counted in ``m2occ_foxglove_frames_total{outcome="dropped"}``, and so is one the hand-over queue had no room
for. So a slow or stalled viewer costs its own frames, never an inference.

The protocol (ws-protocol v1, its spec's subset a viewer needs): ``serverInfo`` and ``advertise`` on connect,
``subscribe`` / ``unsubscribe`` from the client, binary ``messageData`` (opcode 1, subscription id, timestamp,
the message's protobuf or JSON bytes) for each subscribed channel. A channel is advertised for every topic of
the nuScenes rig from the start, so a viewer can subscribe before the first request; a topic first seen in a frame
(another rig's camera) is advertised to every viewer then.

Why not ``foxglove-sdk``'s own server (``foxglove.start_server``): the 0.30.3 release accepts only the
``foxglove.sdk.v1`` subprotocol, so Lichtblick and ``@foxglove/ws-protocol``'s client, which ask for
``foxglove.websocket.v1``, get HTTP 400; and it drops a slow client's messages with one log line and no count.
This server accepts both names. The SDK still supplies the messages and their schemas.

No authentication and no TLS: bind 127.0.0.1 (or a private interface) and put the operator's own access
control in front (the README says so).
"""

from __future__ import annotations

import asyncio
import base64
import contextlib
import json
import logging
import os
import queue
import struct
import threading
import time
from dataclasses import dataclass, field

from websockets.asyncio.server import Server, ServerConnection, serve
from websockets.exceptions import ConnectionClosed

from m2occ.proto.errors import UsageError
from m2occ.proto.vocab import NUSCENES_CAMERAS
from m2occ.service.messages import Reply
from m2occ.service.metrics import Metrics
from m2occ.viz.foxglove import CameraFrame, ChannelSpec, Message, OccupancyFrame, channel_specs, frame_messages

log = logging.getLogger("m2occ.service")

SUBPROTOCOLS = ["foxglove.websocket.v1", "foxglove.sdk.v1"]
FIELD = "--foxglove"
_DATA_OP = 1  # ws-protocol's binary messageData opcode


def frame_of(reply: Reply) -> OccupancyFrame:
    """A reply with its request's images as an ``m2occ.viz.foxglove`` frame (calibration: what the network used)."""
    pred, req = reply.prediction, reply.request
    sent = {c.name: c.data for c in req.cameras if c.data is not None}
    calibration = {c.name: c for c in pred.calibration}
    cams = []
    for v in pred.views:
        cal = calibration.get(v.name)
        cams.append(CameraFrame(v.name, v.status, sent.get(v.name), cal.width if cal else 0, cal.height if cal else 0,
                                cal.intrinsics if cal else None, cal.sensor2lidar if cal else None))
    ts = req.timestamp_us * 1000 if req.timestamp_us > 0 else time.time_ns()
    return OccupancyFrame(ts, pred.labels, reply.model["pc_range"], reply.model["voxel_size"], cams,
                          confidence=pred.confidence, frame_id=req.frame_id, vehicle_id=req.vehicle_id,
                          request_id=reply.request_id, model=str(reply.model.get("name", "")))


@dataclass(eq=False)  # a viewer is itself, not its fields (kept in a set)
class _Viewer:
    ws: ServerConnection
    frames: asyncio.Queue
    subscriptions: dict[int, int] = field(default_factory=dict)  # channel id -> subscription id


def parse_address(address: str) -> tuple[str, int]:
    host, _, port = address.rpartition(":")
    return host.strip("[]"), int(port)


class LiveViewer:
    def __init__(self, address: str, metrics: Metrics, queue_frames: int = 4, name: str = "m2occ-serve") -> None:
        self.address = address
        self.host, self.port = parse_address(address)
        self.metrics = metrics
        self.queue_frames = queue_frames
        self.name = name
        self._channels: dict[str, tuple[int, ChannelSpec]] = {}
        for spec in channel_specs(NUSCENES_CAMERAS).values():
            self._channels[spec.topic] = (len(self._channels) + 1, spec)
        self._viewers: set[_Viewer] = set()
        self._subscribed = 0  # viewers with at least one subscription (read by offer without a lock: a hint)
        self._handover: queue.Queue = queue.Queue(maxsize=queue_frames)
        self._loop = asyncio.new_event_loop()
        self._server: Server | None = None
        self._threads: list[threading.Thread] = []
        self._session = str(time.time_ns())

    # -- lifecycle --------------------------------------------------------------------------------------
    def start(self) -> int:
        """Listen (a ``UsageError`` on --foxglove when the address cannot be bound); returns the port."""
        loop_thread = threading.Thread(target=self._loop.run_forever, name="m2occ-foxglove", daemon=True)
        loop_thread.start()
        self._threads.append(loop_thread)
        try:
            self._server = asyncio.run_coroutine_threadsafe(self._listen(), self._loop).result(timeout=30)
        except OSError as exc:
            self._stop_loop()
            raise UsageError(FIELD, f"{self.address}: cannot listen ({exc.strerror or exc})") from exc
        self.port = self._server.sockets[0].getsockname()[1]
        converter = threading.Thread(target=self._convert, name="m2occ-foxglove-convert", daemon=True)
        converter.start()
        self._threads.append(converter)
        log.warning("foxglove viewer listening without authentication", extra={"address": f"{self.host}:{self.port}"})
        return self.port

    async def _listen(self) -> Server:
        return await serve(self._handle, self.host, self.port, subprotocols=SUBPROTOCOLS, compression=None,
                           max_size=1 << 20, ping_interval=20, ping_timeout=20, close_timeout=1)

    def close(self) -> None:
        """Close every viewer's connection and the listener, stop the threads (bounded time)."""
        if self._server is not None:
            with contextlib.suppress(Exception):
                asyncio.run_coroutine_threadsafe(self._close_server(), self._loop).result(timeout=5)
        with contextlib.suppress(queue.Full):  # the converter's stop mark; the converter drains the queue meanwhile
            self._handover.put(None, timeout=2)
        self._stop_loop()

    async def _close_server(self) -> None:
        # a viewer's socket is cut, not closed politely: a stalled one would hold the exit for the close handshake
        for v in list(self._viewers):
            v.ws.transport.abort()
        self._server.close()
        await asyncio.wait_for(self._server.wait_closed(), 3)

    def _stop_loop(self) -> None:
        self._loop.call_soon_threadsafe(self._loop.stop)
        for t in self._threads:
            t.join(timeout=5)

    # -- the request side -------------------------------------------------------------------------------
    def offer(self, reply: Reply) -> None:
        """Hand one reply to the viewers (inference thread; never blocks, never raises for a full queue)."""
        if not self._subscribed:
            return
        try:
            self._handover.put_nowait(reply)
        except queue.Full:
            self.metrics.foxglove_frames.labels("dropped").inc(self._subscribed)

    def _convert(self) -> None:
        while (reply := self._handover.get()) is not None:
            try:
                messages = frame_messages(frame_of(reply))
            except Exception:  # a frame the viewer cannot show must not stop the viewer
                log.exception("foxglove frame conversion failed")
                continue
            self._loop.call_soon_threadsafe(self._fan_out, messages)

    # -- the viewer side (the viewer's event loop) ------------------------------------------------------
    def _channel_id(self, spec: ChannelSpec) -> int:
        if spec.topic not in self._channels:
            self._channels[spec.topic] = (len(self._channels) + 1, spec)
            text = self._advertisement([spec.topic])
            for v in self._viewers:
                asyncio.ensure_future(self._send_text(v, text))
        return self._channels[spec.topic][0]

    def _fan_out(self, messages: list[Message]) -> None:
        frame = [(self._channel_id(m.channel), m.log_time_ns, m.data) for m in messages]
        for v in self._viewers:
            if not v.subscriptions:
                continue
            if v.frames.full():
                v.frames.get_nowait()
                self.metrics.foxglove_frames.labels("dropped").inc()
            v.frames.put_nowait(frame)

    def _advertisement(self, topics: list[str]) -> str:
        channels = []
        for t in topics:
            cid, s = self._channels[t]
            schema = base64.b64encode(s.schema_data).decode() if s.schema_encoding == "protobuf" else s.schema_data.decode()
            channels.append({"id": cid, "topic": t, "encoding": s.message_encoding, "schemaName": s.schema_name,
                             "schema": schema, "schemaEncoding": s.schema_encoding})
        return json.dumps({"op": "advertise", "channels": channels})

    @staticmethod
    async def _send_text(v: _Viewer, text: str) -> None:
        with contextlib.suppress(ConnectionClosed):
            await v.ws.send(text)

    async def _handle(self, ws: ServerConnection) -> None:
        v = _Viewer(ws, asyncio.Queue(maxsize=self.queue_frames))
        self._viewers.add(v)
        self.metrics.foxglove_viewers.set(len(self._viewers))
        sender = asyncio.create_task(self._send_frames(v))
        try:
            await ws.send(json.dumps({"op": "serverInfo", "name": self.name, "capabilities": [],
                                      "supportedEncodings": [], "metadata": {"pid": str(os.getpid())},
                                      "sessionId": self._session}))
            await ws.send(self._advertisement(list(self._channels)))
            async for raw in ws:
                if isinstance(raw, str):
                    await self._on_client_message(v, raw)
        except ConnectionClosed:
            pass
        finally:
            sender.cancel()
            if v.subscriptions:
                self._subscribed -= 1
            self._viewers.discard(v)
            self.metrics.foxglove_viewers.set(len(self._viewers))

    async def _on_client_message(self, v: _Viewer, raw: str) -> None:
        try:
            msg = json.loads(raw)
            op = msg["op"]
        except (ValueError, KeyError, TypeError):
            await self._status(v, "not a ws-protocol JSON message")
            return
        had = bool(v.subscriptions)
        known = {cid for cid, _ in self._channels.values()}
        if op == "subscribe":
            for sub in msg.get("subscriptions", []):
                if sub.get("channelId") in known:
                    v.subscriptions[sub["channelId"]] = int(sub["id"])
                else:
                    await self._status(v, f"unknown channel {sub.get('channelId')!r}")
        elif op == "unsubscribe":
            gone = set(msg.get("subscriptionIds", []))
            v.subscriptions = {c: s for c, s in v.subscriptions.items() if s not in gone}
        self._subscribed += int(bool(v.subscriptions)) - int(had)

    @staticmethod
    async def _status(v: _Viewer, text: str) -> None:
        with contextlib.suppress(ConnectionClosed):
            await v.ws.send(json.dumps({"op": "status", "level": 1, "message": text}))

    async def _send_frames(self, v: _Viewer) -> None:
        with contextlib.suppress(ConnectionClosed):
            while True:
                frame = await v.frames.get()
                for cid, ts, data in frame:
                    sub = v.subscriptions.get(cid)
                    if sub is not None:
                        await v.ws.send(struct.pack("<BIQ", _DATA_OP, sub, ts) + data)
                self.metrics.foxglove_frames.labels("sent").inc()
