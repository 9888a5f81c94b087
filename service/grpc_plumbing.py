"""gRPC handler plumbing shared by the interceptors: rebuilding a method handler around new behaviour,
refusing a call without reading its message, and deserializing so that bad bytes are a client error.

A leaf module (it imports nothing of the service but its errors), so ``m2occ.service.auth`` and
``m2occ.service.grpc_server`` both use it without importing each other.

Why deserializing needs care: grpc.aio runs a handler's ``request_deserializer`` itself, and when it
raises (protobuf's ``DecodeError`` on bytes that are not the message) the call ends with ``UNKNOWN``
and a traceback in the log, before any interceptor or servicer code could say otherwise.
``tolerant_deserializer`` never raises: it returns an ``Undecodable`` in place of the message, and
``decoded`` (called first by the error interceptor's behaviour) turns that into ``BadRequest``, which
the one error mapping answers as ``INVALID_ARGUMENT`` naming the message type.
"""

from __future__ import annotations

from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass
from typing import Any

import grpc

from m2occ.service.errors import BadRequest


@dataclass(frozen=True)
class Undecodable:
    """What ``tolerant_deserializer`` returns for bytes that are not a ``type_name`` message."""

    type_name: str
    size: int
    reason: str

    def error(self, field: str = "request") -> BadRequest:
        return BadRequest(f"{self.size} bytes that are not a valid {self.type_name} message ({self.reason})", field)


def tolerant_deserializer(des: Callable[[bytes], Any] | None) -> Callable[[bytes], Any] | None:
    """``des`` (a message class's ``FromString``) returning ``Undecodable`` instead of raising."""
    if des is None:
        return None
    owner = getattr(des, "__self__", None)  # FromString is bound to its message class
    descriptor = getattr(owner, "DESCRIPTOR", None)
    type_name = descriptor.full_name if descriptor is not None else "request"

    def deserialize(data: bytes) -> Any:
        try:
            return des(data)
        except Exception as exc:  # protobuf's DecodeError, or whatever else a message class raises on bad bytes
            return Undecodable(type_name, len(data), (str(exc) or type(exc).__name__)[:200])

    return deserialize


def decoded(request: Any) -> Any:
    """``request`` itself, or raise the ``BadRequest`` of an ``Undecodable``."""
    if isinstance(request, Undecodable):
        raise request.error()
    return request


async def decoded_stream(requests: AsyncIterator[Any]) -> AsyncIterator[Any]:
    """A request stream whose undecodable messages raise ``BadRequest`` (field ``requests[i]``) where they arrive."""
    i = 0
    async for r in requests:
        if isinstance(r, Undecodable):
            raise r.error(f"requests[{i}]")
        yield r
        i += 1


def rebuild(handler: grpc.RpcMethodHandler, behaviour, raw_request: bool = False,
            deserializer: Callable[[bytes], Any] | None = None) -> grpc.RpcMethodHandler:
    """``handler`` with another behaviour of the same kind; no request parsing when ``raw_request``,
    else ``deserializer`` (default: the handler's own)."""
    des = None if raw_request else (deserializer or handler.request_deserializer)
    ser = handler.response_serializer
    if handler.unary_unary:
        return grpc.unary_unary_rpc_method_handler(behaviour, des, ser)
    if handler.unary_stream:
        return grpc.unary_stream_rpc_method_handler(behaviour, des, ser)
    if handler.stream_unary:
        return grpc.stream_unary_rpc_method_handler(behaviour, des, ser)
    return grpc.stream_stream_rpc_method_handler(behaviour, des, ser)


def behaviour(handler: grpc.RpcMethodHandler):
    return handler.unary_unary or handler.unary_stream or handler.stream_unary or handler.stream_stream


def raising_handler(handler: grpc.RpcMethodHandler, exc: BaseException) -> grpc.RpcMethodHandler:
    """A handler of ``handler``'s kind that refuses with ``exc`` without reading the request."""
    if handler.response_streaming:
        async def refuse_stream(request, context):
            raise exc
            yield  # pragma: no cover - makes this an async generator

        return rebuild(handler, refuse_stream, raw_request=True)

    async def refuse(request, context):
        raise exc

    return rebuild(handler, refuse, raw_request=True)
