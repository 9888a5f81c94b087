"""The wire-independent request and reply every transport parses into and answers from.

``m2occ.service.wire`` turns JSON, multipart, protobuf and OIP tensors into a ``ParsedRequest`` and a ``Reply`` back
into each; ``m2occ.service.engine`` runs one; ``m2occ.service.events`` publishes what a ``Reply`` says.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from m2occ.model.predictor import Prediction


@dataclass
class RawCamera:
    """One camera as it arrived: encoded image bytes (or, from OIP, pixels already at the model's input size)."""

    name: str
    field: str  # where it came from, for error messages: "cameras[2]", "images[2]"
    data: bytes | None = None
    pixels: np.ndarray | None = None  # uint8 [H, W, 3]
    width: int | None = None
    height: int | None = None
    intrinsics: np.ndarray | None = None
    sensor2lidar: np.ndarray | None = None
    lidar2img: np.ndarray | None = None

    @property
    def present(self) -> bool:
        return self.data is not None or self.pixels is not None


@dataclass
class ParsedRequest:
    vehicle_id: str
    frame_id: str
    timestamp_us: int
    encoding: str
    return_confidence: bool
    request_id: str
    cameras: list[RawCamera]
    rig: str | None = None
    outputs: OipOutputs | None = None  # an Open Inference Protocol request: what it asked back


@dataclass(frozen=True)
class OipOutputs:
    """What an OIP infer request asked back: its outputs in order, those to send as binary data (REST's
    extension) and the id to answer with."""

    names: tuple[str, ...]
    binary: frozenset[str] = frozenset()
    id: str = ""


@dataclass
class Reply:
    """Everything a response carries, independent of the wire format."""

    request: ParsedRequest
    request_id: str
    prediction: Prediction
    grid_data: bytes
    confidence_data: bytes | None
    model: dict
    timings: dict[str, float] = field(default_factory=dict)
    trace_id: str = ""  # W3C trace id of the request's trace (tracing on), carried in its Zenoh events
    trace: Any = None  # the request's OpenTelemetry context (tracing on): the parent of the event publish span
