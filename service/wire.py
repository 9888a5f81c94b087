"""The wire: every request body into one ``ParsedRequest``, every ``Reply`` into its response form.

Requests (all end in ``raw_camera``, the one camera builder, which validates ids, matrices and names):
* ``parse_json``  — our REST JSON (and multipart: its JSON part plus image parts by camera name);
* ``parse_proto`` — ``m2occ.v1.PredictRequest`` (REST protobuf and gRPC);
* ``parse_oip_rest`` / ``parse_oip_grpc`` — Open Inference Protocol v2 tensors, JSON or the binary
  extension on REST, typed or raw contents on gRPC (``oip_tensors`` checks them against the model).
Replies: ``reply_json``, ``reply_proto``, ``reply_oip_rest``, ``reply_oip_grpc``.

Parsing only validates and copies bytes; images are decoded later, in parallel, by the engine
(``m2occ.service.decode``). Parsing runs in the engine's prep pool, never on the event loop.
"""

from __future__ import annotations

import base64
import binascii
import json
import uuid
from typing import Any

import numpy as np
from pydantic import ValidationError

from m2occ.model.errors import InputError
from m2occ.proto.codec import grid_to_json
from m2occ.proto.keys import safe_chunk
from m2occ.proto.oip import grpc_predict_v2_pb2 as oip
from m2occ.proto.v1 import occupancy_pb2 as pb
from m2occ.proto.vocab import DEFAULT_ENCODING, ENCODING_FROM_PB, ENCODING_TO_PB, OIP_MODEL, STATUS_TO_PB
from m2occ.service.engine import Engine
from m2occ.service.errors import BadRequest, NotFound
from m2occ.service.messages import OipOutputs, ParsedRequest, RawCamera, Reply
from m2occ.service.schemas import OIPInferRequest, PredictRequestJSON

PROTOBUF = "application/x-protobuf"


REQUEST_ID_MAX = 128  # characters of a client's x-request-id kept (a longer one is cut, never refused)


def new_request_id(given: str) -> str:
    """The request's id, one rule for every transport: the client's ``x-request-id`` (its first
    ``REQUEST_ID_MAX`` characters), else a fresh uuid4 hex."""
    return given[:REQUEST_ID_MAX] or uuid.uuid4().hex


# ---- the one camera builder -----------------------------------------------------------------------------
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


def raw_camera(field: str, name: str, data: bytes | None = None, width: int | None = None,
               height: int | None = None, intrinsics: Any = None, sensor2lidar: Any = None, lidar2img: Any = None,
               pixels: np.ndarray | None = None) -> RawCamera:
    """One camera of any wire form; matrices checked and named by ``field`` (e.g. ``cameras[2]``)."""
    if data is not None and len(data) == 0:
        raise InputError(f"{field}.image", "image is empty")
    return RawCamera(name=name, field=field, data=data, pixels=pixels, width=width or None, height=height or None,
                     intrinsics=_matrix(intrinsics, 3, 3, f"{field}.intrinsics"),
                     sensor2lidar=_matrix(sensor2lidar, 4, 4, f"{field}.sensor2lidar"),
                     lidar2img=_matrix(lidar2img, 4, 4, f"{field}.lidar2img"))


def _check_ids(vehicle_id: str, request_id: str) -> None:
    # vehicle ids become Zenoh key chunks: no '/', '*', '$', '?', '#' can widen the key space.
    if vehicle_id and not safe_chunk(vehicle_id):
        raise InputError("vehicle_id", "must be 1-128 of letters, digits, '_', '-', '.'")
    if request_id and not safe_chunk(request_id):
        raise InputError("request_id", "must be 1-128 of letters, digits, '_', '-', '.'")


def _validation_to_input_error(exc: ValidationError) -> InputError:
    err = exc.errors()[0]
    field = ""
    for part in err.get("loc", ()):
        field += f"[{part}]" if isinstance(part, int) else (f".{part}" if field else str(part))
    return InputError(field or "body", err.get("msg", "invalid"))


# ---- our API ---------------------------------------------------------------------------------------------
def loads_json(body: bytes) -> Any:
    try:
        return json.loads(body)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise BadRequest(f"body is not valid JSON ({exc})", "body") from exc


def parse_json(body: Any, images: dict[str, bytes] | None = None) -> ParsedRequest:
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
            try:
                raw = base64.b64decode(c.image, validate=True)
            except (binascii.Error, ValueError) as exc:
                raise InputError(f"{f}.image", "invalid base64") from exc
        if images and c.name in images:
            if raw is not None:
                raise InputError(f"{f}.image", "image given both inline and as a file part")
            raw = images[c.name]
        cams.append(raw_camera(f, c.name, raw, c.width, c.height, c.intrinsics, c.sensor2lidar, c.lidar2img))
    return ParsedRequest(req.vehicle_id, req.frame_id, req.timestamp_us, req.encoding, req.return_confidence,
                         req.request_id, cams, req.rig or None)


def parse_proto_bytes(data: bytes) -> pb.PredictRequest:
    msg = pb.PredictRequest()
    try:
        msg.ParseFromString(data)
    except Exception as exc:  # protobuf raises DecodeError, a plain Exception subclass
        raise BadRequest(f"body is not a valid m2occ.v1.PredictRequest ({exc})", "body") from exc
    return msg


def parse_proto(msg: pb.PredictRequest) -> ParsedRequest:
    _check_ids(msg.vehicle_id, msg.request_id)
    if msg.encoding not in ENCODING_FROM_PB:
        raise InputError("encoding", f"unknown encoding {msg.encoding}")
    cams = [raw_camera(f"cameras[{i}]", c.name, c.image if c.image else None, c.width, c.height, list(c.intrinsics),
                       list(c.sensor2lidar), list(c.lidar2img)) for i, c in enumerate(msg.cameras)]
    return ParsedRequest(msg.vehicle_id, msg.frame_id, msg.timestamp_us, ENCODING_FROM_PB[msg.encoding],
                         msg.return_confidence, msg.request_id, cams, msg.rig or None)


def _grid_json(r: Reply, data: bytes) -> dict:
    m = r.model
    return grid_to_json(data, m["grid_shape"], r.request.encoding, pc_range=m["pc_range"], voxel_size=m["voxel_size"],
                        frame="lidar")


def reply_json(r: Reply) -> dict:
    m = r.model
    return {
        "grid": _grid_json(r, r.grid_data),
        "confidence": _grid_json(r, r.confidence_data) if r.confidence_data is not None else None,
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
                        frame=m["frame"], runtime=m.get("runtime", ""), precision=m.get("precision", ""))


def reply_proto(r: Reply) -> pb.PredictResponse:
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


# ---- Open Inference Protocol v2 --------------------------------------------------------------------------
OIP_DTYPES = {"UINT8": np.uint8, "FP32": np.float32, "BOOL": np.bool_}
OIP_OUTPUTS = ("labels", "confidence")
OIP_EXTENSIONS = ("binary_tensor_data",)


def oip_inputs(m: dict) -> list[dict]:
    """The input tensors of the model metadata: images UINT8 [N,3,H,W], lidar2img FP32 [N,4,4], view_mask BOOL [N]."""
    n = len(m["camera_names"])
    h, w = m["image_size"]
    return [{"name": "images", "datatype": "UINT8", "shape": [n, 3, h, w]},
            {"name": "lidar2img", "datatype": "FP32", "shape": [n, 4, 4]},
            {"name": "view_mask", "datatype": "BOOL", "shape": [n]}]


def oip_outputs(m: dict) -> list[dict]:
    return [{"name": name, "datatype": "UINT8", "shape": list(m["grid_shape"])} for name in OIP_OUTPUTS]


OIP_PLATFORMS = {"eager": "pytorch", "compile": "pytorch_inductor", "openvino": "openvino_onnx",
                 "onnxruntime": "onnxruntime_onnx"}


def oip_platform(m: dict) -> str:
    """The OIP ``platform``: the runtime (Triton's names where it has one) and, unless fp32, the precision."""
    platform = OIP_PLATFORMS.get(m.get("runtime", "eager"), "pytorch")
    precision = m.get("precision", "fp32")
    return platform + ("" if precision == "fp32" else f"_{precision}")


def oip_model_metadata(m: dict) -> dict:
    return {"name": OIP_MODEL, "versions": [oip_version(m)], "platform": oip_platform(m), "inputs": oip_inputs(m),
            "outputs": oip_outputs(m)}


def oip_version(m: dict) -> str:
    return m.get("sha256", "")[:12] or "1"


def oip_model(engine: Engine, name: str, version: str | None, admitted: bool = False) -> dict:
    """The served model's info for an OIP call on ``name`` (and ``version``, None or "" = any); REST and gRPC.

    ``NotFound`` for another model or version. Readiness: an ``admitted`` call (infer, past admission)
    needs the model loaded, so a drain lets it finish; the others need the server ready (not draining).
    """
    if name != OIP_MODEL:
        raise NotFound(f"unknown model {name!r}; this server serves {OIP_MODEL!r}", "model_name")
    if admitted:
        engine.check_loaded()
    else:
        engine.check_ready()
    m = engine.model_info
    if version and version != oip_version(m):
        raise NotFound(f"model {OIP_MODEL} has no version {version!r} (it has {oip_version(m)!r})", "model_version")
    return m


def _tensor(name: str, datatype: str, shape: list[int], values: Any, raw: bytes | None, spec: dict) -> np.ndarray:
    if datatype != spec["datatype"]:
        raise InputError(f"inputs.{name}.datatype", f"must be {spec['datatype']}, got {datatype}")
    if list(shape) != spec["shape"]:
        raise InputError(f"inputs.{name}.shape", f"must be {spec['shape']}, got {list(shape)}")
    dtype = OIP_DTYPES[datatype]
    count = int(np.prod(spec["shape"]))
    if raw is not None:
        if len(raw) != count * np.dtype(dtype).itemsize:
            raise InputError(f"inputs.{name}", f"binary data of {len(raw)} bytes, expected {count * np.dtype(dtype).itemsize}")
        arr = np.frombuffer(raw, dtype=np.dtype(dtype).newbyteorder("<")).astype(dtype)
    else:
        if values is None:
            raise InputError(f"inputs.{name}.data", "no data (neither data nor binary_data_size)")
        try:
            arr = np.asarray(values, dtype=np.float64 if dtype != np.bool_ else np.bool_).reshape(-1)
        except (TypeError, ValueError) as exc:
            raise InputError(f"inputs.{name}.data", f"not a numeric {datatype} tensor") from exc
        if arr.size != count:
            raise InputError(f"inputs.{name}.data", f"{arr.size} values, expected {count} for shape {spec['shape']}")
        if dtype == np.uint8 and (not np.all(np.isfinite(arr)) or arr.min() < 0 or arr.max() > 255
                                  or np.any(arr != np.round(arr))):
            raise InputError(f"inputs.{name}.data", "UINT8 values must be integers in 0..255")
        arr = arr.astype(dtype)
    if dtype == np.float32 and not np.all(np.isfinite(arr)):
        raise InputError(f"inputs.{name}", "contains NaN or Inf")
    return arr.reshape(spec["shape"])


def oip_request(m: dict, tensors: dict[str, np.ndarray], request_id: str, confidence: bool,
                params: dict[str, Any] | None = None) -> ParsedRequest:
    """Model tensors -> ParsedRequest: present views as pixels at the input size, calibrated by their lidar2img.

    Optional request parameters ``vehicle_id``, ``frame_id`` (strings) and ``timestamp_us`` (int) name
    the frame in the Zenoh events, as the fields of the same names do on /v1.
    """
    missing = [s["name"] for s in oip_inputs(m) if s["name"] not in tensors]
    if missing:
        raise InputError("inputs", f"missing input tensor(s) {missing}; the model takes images, lidar2img, view_mask")
    images, l2i, mask = tensors["images"], tensors["lidar2img"], tensors["view_mask"]
    if not mask.any():
        raise InputError("inputs.view_mask", "no view is present (at least one must be true)")
    h, w = m["image_size"]
    cams = []
    for i, name in enumerate(m["camera_names"]):
        pixels = np.ascontiguousarray(images[i].transpose(1, 2, 0)) if mask[i] else None
        cams.append(raw_camera(f"images[{i}]", name, None, w, h, None, None, l2i[i].astype(np.float64), pixels))
    if request_id and not safe_chunk(request_id):
        request_id = ""
    p = params or {}
    vehicle, frame, stamp = p.get("vehicle_id", ""), p.get("frame_id", ""), p.get("timestamp_us", 0)
    if not isinstance(vehicle, str) or not isinstance(frame, str) or not isinstance(stamp, int):
        raise InputError("parameters", "vehicle_id and frame_id must be strings, timestamp_us an integer")
    _check_ids(vehicle, "")
    return ParsedRequest(vehicle, frame[:256], stamp, DEFAULT_ENCODING, confidence, request_id, cams, None)


def _wanted_outputs(names: list[str] | None) -> list[str]:
    if not names:
        return list(OIP_OUTPUTS)  # none requested: all of the model's outputs, as the protocol says
    for i, n in enumerate(names):
        if n not in OIP_OUTPUTS:
            raise InputError(f"outputs[{i}].name", f"unknown output {n!r}; the model has {list(OIP_OUTPUTS)}")
    return names


def parse_oip_rest(m: dict, body: bytes, header_length: str | None) -> ParsedRequest:
    """The request of a REST infer body (JSON or binary extension), with the outputs to return (and which as
    binary) in its ``outputs``."""
    if header_length is not None:
        try:
            n = int(header_length)
        except ValueError:
            raise BadRequest("inference-header-content-length is not a number", "inference-header-content-length") from None
        if not 0 < n <= len(body):
            raise BadRequest(f"inference-header-content-length {n} does not fit the body of {len(body)} bytes",
                             "inference-header-content-length")
        head, blob = body[:n], body[n:]
    else:
        head, blob = body, b""
    try:
        req = OIPInferRequest.model_validate(loads_json(head))
    except ValidationError as exc:
        raise _validation_to_input_error(exc) from exc
    specs = {s["name"]: s for s in oip_inputs(m)}
    tensors: dict[str, np.ndarray] = {}
    offset = 0
    for i, t in enumerate(req.inputs):
        if t.name not in specs:
            raise InputError(f"inputs[{i}].name", f"unknown input {t.name!r}; the model takes {list(specs)}")
        size = (t.parameters or {}).get("binary_data_size")
        raw = None
        if size is not None:
            if not isinstance(size, int) or size < 0 or offset + size > len(blob):
                raise InputError(f"inputs[{i}].parameters.binary_data_size", "does not fit the binary data sent")
            raw, offset = blob[offset:offset + size], offset + size
        tensors[t.name] = _tensor(t.name, t.datatype, t.shape, t.data, raw, specs[t.name])
    if offset != len(blob):
        raise BadRequest(f"{len(blob) - offset} bytes of binary data belong to no input", "body")
    outs = req.outputs or []
    wanted = _wanted_outputs([o.name for o in outs])
    all_binary = bool((req.parameters or {}).get("binary_data_output", False))
    binary = {o.name for o in outs if (o.parameters or {}).get("binary_data", all_binary)}
    if not outs and all_binary:
        binary = set(wanted)
    parsed = oip_request(m, tensors, req.id or "", "confidence" in wanted, req.parameters)
    parsed.outputs = OipOutputs(tuple(wanted), frozenset(binary), parsed.request_id)
    return parsed


def _output_array(r: Reply, name: str) -> np.ndarray:
    p = r.prediction
    arr = p.labels if name == "labels" else p.confidence
    return np.ascontiguousarray(arr, dtype=np.uint8)


def reply_oip_rest(r: Reply) -> tuple[bytes, int | None]:
    """(body, JSON header length or None): JSON outputs, binary ones appended after the JSON (the extension); the
    outputs are those the request asked for (``r.request.outputs``)."""
    asked = r.request.outputs
    assert asked is not None, "an OIP reply answers an OIP request"
    binary, request_id = asked.binary, asked.id
    outputs, blobs = [], []
    for name in asked.names:
        arr = _output_array(r, name)
        out: dict[str, Any] = {"name": name, "datatype": "UINT8", "shape": list(arr.shape)}
        if name in binary:
            data = arr.tobytes()
            out["parameters"] = {"binary_data_size": len(data)}
            blobs.append(data)
        else:
            out["data"] = arr.reshape(-1).tolist()
        outputs.append(out)
    head = json.dumps({"model_name": OIP_MODEL, "model_version": oip_version(r.model), "id": request_id,
                       "outputs": outputs}, separators=(",", ":")).encode()
    if not blobs:
        return head, None
    return head + b"".join(blobs), len(head)


def parse_oip_grpc(m: dict, msg: oip.ModelInferRequest) -> ParsedRequest:
    """The request of a gRPC ModelInfer message, with the outputs to return in its ``outputs``."""
    specs = {s["name"]: s for s in oip_inputs(m)}
    use_raw = len(msg.raw_input_contents) > 0
    if use_raw and len(msg.raw_input_contents) != len(msg.inputs):
        raise InputError("raw_input_contents", f"{len(msg.raw_input_contents)} entries for {len(msg.inputs)} inputs")
    tensors: dict[str, np.ndarray] = {}
    for i, t in enumerate(msg.inputs):
        if t.name not in specs:
            raise InputError(f"inputs[{i}].name", f"unknown input {t.name!r}; the model takes {list(specs)}")
        c = t.contents
        values = {"UINT8": c.uint_contents, "FP32": c.fp32_contents, "BOOL": c.bool_contents}.get(t.datatype)
        tensors[t.name] = _tensor(t.name, t.datatype, list(t.shape), list(values) if values is not None else None,
                                  msg.raw_input_contents[i] if use_raw else None, specs[t.name])
    wanted = _wanted_outputs([o.name for o in msg.outputs])
    params = {k: getattr(v, v.WhichOneof("parameter_choice")) for k, v in msg.parameters.items()
              if v.WhichOneof("parameter_choice")}
    parsed = oip_request(m, tensors, msg.id, "confidence" in wanted, params)
    parsed.outputs = OipOutputs(tuple(wanted), id=msg.id)
    return parsed


def reply_oip_grpc(r: Reply) -> oip.ModelInferResponse:
    asked = r.request.outputs
    assert asked is not None, "an OIP reply answers an OIP request"
    resp = oip.ModelInferResponse(model_name=OIP_MODEL, model_version=oip_version(r.model), id=asked.id)
    for name in asked.names:
        arr = _output_array(r, name)
        resp.outputs.append(oip.ModelInferResponse.InferOutputTensor(name=name, datatype="UINT8", shape=list(arr.shape)))
        resp.raw_output_contents.append(arr.tobytes())
    return resp
