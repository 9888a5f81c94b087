"""Request/response schemas: REST JSON (pydantic), multipart and protobuf, all into one ``ParsedRequest``.

JSON body (``POST /v1/occupancy``)::

    {"vehicle_id": "veh-1", "frame_id": "f-0", "timestamp_us": 0, "rig": "nuscenes", "encoding": "zstd",
     "return_confidence": false, "request_id": "",
     "cameras": [{"name": "CAM_FRONT", "image": "<base64 JPEG/PNG>" | null, "width": 1600, "height": 900,
                  "intrinsics": [[fx,0,cx],[0,fy,cy],[0,0,1]], "sensor2lidar": [[...4x4...]],
                  "lidar2img": [[...4x4...]]}]}

A camera with no image, or a rig camera not listed, is missing. multipart/form-data: a JSON part
named ``request`` (same fields, images omitted) plus one file part per camera, named by the camera.
``application/x-protobuf``: ``m2occ.v1.PredictRequest``.

The reply's grid is in the LiDAR frame of the request's calibration (nuScenes: x right, y forward,
z up), C order x, y, z. Decoding an image is strict: undecodable, truncated, 0-pixel and
over-``max_image_pixels`` images are refused with the camera's field named.
"""

from __future__ import annotations

import base64
import binascii
import io
import uuid
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np
from m2occ.codec import ENCODINGS
from m2occ.keys import safe_chunk
from m2occ.v1 import occupancy_pb2 as pb
from PIL import Image
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from model.errors import InputError
from model.predictor import CameraInput, CameraSet, Prediction
from service.errors import BadRequest

FRAME_NOTE = (
    "The grid is in the LiDAR frame of the request's calibration (for nuScenes: x right, y forward, z up; "
    "CAM_FRONT looks along +y, yaw ~ +90 deg), C order over x, y, z ('xyz')."
)
ENCODING_TO_PB = {"zstd": pb.ZSTD, "lz4": pb.LZ4, "rle": pb.RLE, "sparse": pb.SPARSE, "raw": pb.RAW}
PB_TO_ENCODING = {v: k for k, v in ENCODING_TO_PB.items()} | {pb.ENCODING_UNSPECIFIED: "zstd"}
STATUS_TO_PB = {"present": pb.PRESENT, "missing": pb.MISSING, "reconstructed": pb.RECONSTRUCTED}


class CameraJSON(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(description="camera name of the model's rig, e.g. CAM_BACK")
    image: str | None = Field(default=None, description="base64 JPEG or PNG; null or absent = missing view")
    width: int | None = Field(default=None, ge=1, le=65535, description="image size the calibration refers to")
    height: int | None = Field(default=None, ge=1, le=65535)
    intrinsics: list[list[float]] | None = Field(default=None, description="3x3")
    sensor2lidar: list[list[float]] | None = Field(default=None, description="4x4 camera -> LiDAR")
    lidar2img: list[list[float]] | None = Field(default=None, description="4x4 LiDAR -> pixels (alternative)")


class PredictRequestJSON(BaseModel):
    model_config = ConfigDict(extra="forbid")
    vehicle_id: str = Field(default="", max_length=128, description="letters, digits, '_', '-', '.'")
    frame_id: str = Field(default="", max_length=256)
    timestamp_us: int = 0
    rig: str | None = Field(default=None, description="rig profile giving calibration to cameras that send none")
    encoding: str = Field(default="zstd", description=f"grid encoding: one of {list(ENCODINGS)}")
    return_confidence: bool = False
    request_id: str = Field(default="", max_length=128)
    cameras: list[CameraJSON] = Field(max_length=64)


class GridJSON(BaseModel):
    shape: list[int]
    dtype: str = "uint8"
    order: str = "xyz"
    encoding: str
    data: str = Field(description="base64 of the encoded grid")
    pc_range: list[float]
    voxel_size: list[float]
    frame: str = Field(default="lidar", description=FRAME_NOTE)


class ViewJSON(BaseModel):
    name: str
    status: str = Field(description="present | missing | reconstructed")
    left_evidence: bool = False
    right_evidence: bool = False


class ModelJSON(BaseModel):
    name: str
    sha256: str
    variant: str = ""
    config: str = ""


class PredictResponseJSON(BaseModel):
    grid: GridJSON
    confidence: GridJSON | None = None
    classes: list[str]
    views: list[ViewJSON]
    model: ModelJSON
    timing_ms: dict[str, float]
    request_id: str
    vehicle_id: str = ""
    frame_id: str = ""
    timestamp_us: int = 0


@dataclass
class ParsedRequest:
    vehicle_id: str
    frame_id: str
    timestamp_us: int
    encoding: str
    return_confidence: bool
    request_id: str
    cameras: CameraSet


def decode_image(data: bytes, field: str, max_pixels: int) -> Image.Image:
    """JPEG/PNG bytes -> fully decoded RGB image, or ``InputError`` naming ``field``."""
    if not data:
        raise InputError(field, "image is empty")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            im = Image.open(io.BytesIO(data))
            if im.format not in ("JPEG", "PNG"):
                raise InputError(field, f"must be JPEG or PNG, got {im.format or 'unknown'}")
            w, h = im.size
            if w == 0 or h == 0:
                raise InputError(field, "image has 0 pixels")
            if w * h > max_pixels:
                raise InputError(field, f"image of {w}x{h} pixels is over the limit of {max_pixels}")
            im.load()  # decodes the whole image: truncated data fails here
            return im.convert("RGB")
    except InputError:
        raise
    except (Image.DecompressionBombWarning, Image.DecompressionBombError) as exc:
        raise InputError(field, f"decompression bomb refused ({exc})") from exc
    except (OSError, ValueError, SyntaxError) as exc:
        raise InputError(field, f"not a decodable JPEG or PNG image ({exc})") from exc


def _b64(value: str, field: str) -> bytes:
    try:
        return base64.b64decode(value, validate=True)
    except (binascii.Error, ValueError) as exc:
        raise InputError(field, "invalid base64") from exc


def _matrix(value: Any, rows: int, cols: int, field: str) -> np.ndarray | None:
    if value is None or (isinstance(value, (list, tuple)) and len(value) == 0):
        return None
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:  # ragged or non-numeric nested lists
        raise InputError(field, f"must be a numeric {rows}x{cols} matrix") from exc
    if a.size == rows * cols and a.ndim == 1:
        a = a.reshape(rows, cols)
    if a.shape != (rows, cols):
        raise InputError(field, f"must be {rows}x{cols}, got shape {list(a.shape)}")
    if not np.all(np.isfinite(a)):
        raise InputError(field, "contains NaN or Inf")
    return a


def _check_ids(vehicle_id: str, request_id: str) -> None:
    # vehicle ids become Zenoh key chunks: no '/', '*', '$', '?', '#' can widen the key space.
    if vehicle_id and not safe_chunk(vehicle_id):
        raise InputError("vehicle_id", "must be 1-128 of letters, digits, '_', '-', '.'")
    if request_id and not safe_chunk(request_id):
        raise InputError("request_id", "must be 1-128 of letters, digits, '_', '-', '.'")


def _encoding(name: str) -> str:
    if name not in ENCODINGS:
        raise InputError("encoding", f"unknown encoding {name!r}; choose one of {list(ENCODINGS)}")
    return name


def _validation_to_input_error(exc: ValidationError) -> InputError:
    err = exc.errors()[0]
    loc = err.get("loc", ())
    field = ""
    for part in loc:
        field += f"[{part}]" if isinstance(part, int) else (f".{part}" if field else str(part))
    return InputError(field or "body", err.get("msg", "invalid"))


def parse_json(body: Any, max_pixels: int, images: dict[str, bytes] | None = None) -> ParsedRequest:
    """A JSON request (dict) -> ParsedRequest. ``images`` = multipart file parts by camera name."""
    try:
        req = PredictRequestJSON.model_validate(body)
    except ValidationError as exc:
        raise _validation_to_input_error(exc) from exc
    _check_ids(req.vehicle_id, req.request_id)
    names = {c.name for c in req.cameras}
    for extra in sorted(set(images or {}) - names):
        raise InputError(f"files.{extra}", f"image part {extra!r} matches no camera of the request")
    cams = []
    for i, c in enumerate(req.cameras):
        f = f"cameras[{i}]"
        raw: bytes | None = None
        if c.image is not None:
            raw = _b64(c.image, f"{f}.image")
        if images and c.name in images:
            if raw is not None:
                raise InputError(f"{f}.image", "image given both inline and as a file part")
            raw = images[c.name]
        cams.append(CameraInput(
            name=c.name,
            image=decode_image(raw, f"{f}.image", max_pixels) if raw is not None else None,
            width=c.width, height=c.height,
            intrinsics=_matrix(c.intrinsics, 3, 3, f"{f}.intrinsics"),
            sensor2lidar=_matrix(c.sensor2lidar, 4, 4, f"{f}.sensor2lidar"),
            lidar2img=_matrix(c.lidar2img, 4, 4, f"{f}.lidar2img"),
        ))
    return ParsedRequest(req.vehicle_id, req.frame_id, req.timestamp_us, _encoding(req.encoding),
                         req.return_confidence, req.request_id, CameraSet(cams, req.rig or None))


def parse_proto_bytes(data: bytes) -> pb.PredictRequest:
    msg = pb.PredictRequest()
    try:
        msg.ParseFromString(data)
    except Exception as exc:  # protobuf raises DecodeError, a plain Exception subclass
        raise BadRequest(f"body is not a valid m2occ.v1.PredictRequest ({exc})", "body") from exc
    return msg


def parse_proto(msg: pb.PredictRequest, max_pixels: int) -> ParsedRequest:
    _check_ids(msg.vehicle_id, msg.request_id)
    if msg.encoding not in PB_TO_ENCODING:
        raise InputError("encoding", f"unknown encoding {msg.encoding}")
    cams = []
    for i, c in enumerate(msg.cameras):
        f = f"cameras[{i}]"
        cams.append(CameraInput(
            name=c.name,
            image=decode_image(c.image, f"{f}.image", max_pixels) if c.image else None,
            width=c.width or None, height=c.height or None,
            intrinsics=_matrix(list(c.intrinsics), 3, 3, f"{f}.intrinsics"),
            sensor2lidar=_matrix(list(c.sensor2lidar), 4, 4, f"{f}.sensor2lidar"),
            lidar2img=_matrix(list(c.lidar2img), 4, 4, f"{f}.lidar2img"),
        ))
    return ParsedRequest(msg.vehicle_id, msg.frame_id, msg.timestamp_us, PB_TO_ENCODING[msg.encoding],
                         msg.return_confidence, msg.request_id, CameraSet(cams, msg.rig or None))


def new_request_id(given: str) -> str:
    return given or uuid.uuid4().hex


@dataclass
class Reply:
    """Everything a response carries, independent of the wire format."""

    request: ParsedRequest
    request_id: str
    prediction: Prediction
    grid_data: bytes
    confidence_data: bytes | None
    model: dict
    timings: dict[str, float]


def reply_to_json(r: Reply) -> dict:
    m = r.model

    def grid(data: bytes, encoding: str) -> dict:
        return {"shape": m["grid_shape"], "dtype": "uint8", "order": "xyz", "encoding": encoding,
                "data": base64.b64encode(data).decode(), "pc_range": m["pc_range"], "voxel_size": m["voxel_size"],
                "frame": "lidar"}

    return {
        "grid": grid(r.grid_data, r.request.encoding),
        "confidence": grid(r.confidence_data, r.request.encoding) if r.confidence_data is not None else None,
        "classes": m["classes"],
        "views": [{"name": v.name, "status": v.status, "left_evidence": v.left_evidence,
                   "right_evidence": v.right_evidence} for v in r.prediction.views],
        "model": {"name": m["name"], "sha256": m["sha256"], "variant": m["variant"], "config": m["config"]},
        "timing_ms": {k: round(v, 3) for k, v in r.timings.items()},
        "request_id": r.request_id,
        "vehicle_id": r.request.vehicle_id,
        "frame_id": r.request.frame_id,
        "timestamp_us": r.request.timestamp_us,
    }


def model_info_proto(m: dict) -> pb.ModelInfo:
    return pb.ModelInfo(name=m["name"], sha256=m["sha256"], variant=m["variant"], config=m["config"],
                        classes=m["classes"], camera_names=m["camera_names"], image_size=m["image_size"],
                        grid_shape=m["grid_shape"], pc_range=m["pc_range"], voxel_size=m["voxel_size"],
                        frame=m["frame"])


def reply_to_proto(r: Reply) -> pb.PredictResponse:
    m = r.model

    def grid(data: bytes) -> pb.VoxelGrid:
        return pb.VoxelGrid(shape=m["grid_shape"], dtype="uint8", order="xyz",
                            encoding=ENCODING_TO_PB[r.request.encoding], data=data, pc_range=m["pc_range"],
                            voxel_size=m["voxel_size"], frame="lidar")

    resp = pb.PredictResponse(
        grid=grid(r.grid_data), classes=m["classes"],
        views=[pb.View(name=v.name, status=STATUS_TO_PB[v.status], left_evidence=v.left_evidence,
                       right_evidence=v.right_evidence) for v in r.prediction.views],
        model=model_info_proto(m), request_id=r.request_id, vehicle_id=r.request.vehicle_id,
        frame_id=r.request.frame_id, timestamp_us=r.request.timestamp_us,
    )
    if r.confidence_data is not None:
        resp.confidence.CopyFrom(grid(r.confidence_data))
    for k, v in r.timings.items():
        resp.timing_ms[k] = v
    return resp
