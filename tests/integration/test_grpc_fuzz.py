"""gRPC fuzzing, as schemathesis is for REST: every answer a documented status, never UNKNOWN or INTERNAL.

Against a real ``m2occ serve`` (tiny model), bounded (``M2OCC_FUZZ_CASES``, 600 in CI) and seeded (hypothesis,
``derandomize``), over every method of ``m2occ.v1.OccupancyService`` and ``inference.GRPCInferenceService``
(and the health check):
* random bytes;
* messages generated from the protobuf descriptors at the wire level, with wrong wire types, invalid UTF-8
  in strings, negative and huge varints, huge repeated fields and truncations;
* structured mutations of valid requests: camera names, image bytes, sizes and calibration matrices of a
  real ``PredictRequest``; shapes, datatypes, raw contents, names and parameters of a real OIP
  ``ModelInferRequest``.
Afterwards the server is still ready, its log holds no traceback, and ``/metrics`` counted the refusals.
"""

from __future__ import annotations

import functools
import io
import os
import re
import struct

import grpc
import httpx
import numpy as np
import pytest
from google.protobuf.descriptor import FieldDescriptor as F
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

from m2occ.model.network.config import get_config
from m2occ.model.network.rig import Rig
from m2occ.proto.oip import grpc_predict_v2_pb2 as oip
from m2occ.proto.v1 import occupancy_pb2 as pb
from tests.integration.server_helpers import Server

pytestmark = [pytest.mark.timeout(600), pytest.mark.slow]

# Every status a client can be answered with; UNKNOWN and INTERNAL would mean a server fault.
DOCUMENTED = {"OK", "INVALID_ARGUMENT", "NOT_FOUND", "RESOURCE_EXHAUSTED", "UNAVAILABLE", "DEADLINE_EXCEEDED",
              "UNAUTHENTICATED", "PERMISSION_DENIED"}
OCC, OIP = "/m2occ.v1.OccupancyService/", "/inference.GRPCInferenceService/"
METHODS = {  # method -> request type (unary-unary calls; PredictStream is fuzzed with the Predict cases)
    OCC + "Predict": pb.PredictRequest, OCC + "GetModelInfo": pb.GetModelInfoRequest,
    OIP + "ServerLive": oip.ServerLiveRequest, OIP + "ServerReady": oip.ServerReadyRequest,
    OIP + "ModelReady": oip.ModelReadyRequest, OIP + "ServerMetadata": oip.ServerMetadataRequest,
    OIP + "ModelMetadata": oip.ModelMetadataRequest, OIP + "ModelInfer": oip.ModelInferRequest,
    "/grpc.health.v1.Health/Check": None,
}
CFG = get_config("tiny")


@pytest.fixture(scope="module")
def server(tiny_ckpt):
    with Server(tiny_ckpt, "--queue-size", "64") as s:
        yield s


@pytest.fixture(scope="module")
def channel(server):
    with grpc.insecure_channel(server.grpc_target, options=[("grpc.max_send_message_length", 64 << 20)]) as ch:
        yield ch


def _call(channel, method: str, data: bytes) -> str:
    try:
        channel.unary_unary(method)(data, timeout=30)
        return "OK"
    except grpc.RpcError as exc:
        return exc.code().name


# ---- valid seeds -------------------------------------------------------------------------------------------
def _jpeg(seed: int) -> bytes:
    rng = np.random.default_rng(seed)
    buf = io.BytesIO()
    Image.fromarray(rng.integers(0, 255, (64, 128, 3), dtype=np.uint8)).save(buf, "JPEG")
    return buf.getvalue()


@functools.cache
def _valid_predict_bytes() -> bytes:
    rig = Rig.nuscenes()
    l2i = rig.lidar2img(CFG.image_size).numpy()
    cams = [pb.Camera(name=n, image=_jpeg(i), width=CFG.image_size[1], height=CFG.image_size[0],
                      lidar2img=l2i[i].ravel().tolist()) for i, n in enumerate(CFG.camera_names) if n != "CAM_BACK"]
    return pb.PredictRequest(vehicle_id="fuzz", frame_id="f", cameras=cams).SerializeToString()


def valid_predict() -> pb.PredictRequest:
    """A valid request (5 real JPEGs, CAM_BACK missing, lidar2img calibration); a fresh copy each call."""
    return pb.PredictRequest.FromString(_valid_predict_bytes())


@functools.cache
def _valid_infer_bytes() -> bytes:
    n, (h, w) = len(CFG.camera_names), CFG.image_size
    T = oip.ModelInferRequest.InferInputTensor
    images = np.random.default_rng(0).integers(0, 255, (n, 3, h, w), dtype=np.uint8)
    l2i = Rig.nuscenes().lidar2img(CFG.image_size).numpy().astype(np.float32)
    mask = np.array([True] * (n - 1) + [False])
    req = oip.ModelInferRequest(model_name="m2occ", inputs=[
        T(name="images", datatype="UINT8", shape=[n, 3, h, w]), T(name="lidar2img", datatype="FP32", shape=[n, 4, 4]),
        T(name="view_mask", datatype="BOOL", shape=[n])])
    req.raw_input_contents.extend([images.tobytes(), l2i.tobytes(), mask.tobytes()])
    return req.SerializeToString()


def valid_infer() -> oip.ModelInferRequest:
    """A valid OIP request (raw tensors at the model's input size, one view masked); a fresh copy each call."""
    return oip.ModelInferRequest.FromString(_valid_infer_bytes())


# ---- wire-level messages from the descriptors ------------------------------------------------------------
def _varint(n: int) -> bytes:
    n &= (1 << 64) - 1
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        out.append(b | (0x80 if n else 0))
        if not n:
            return bytes(out)


def _tag(num: int, wt: int) -> bytes:
    return _varint(num << 3 | wt)


INTS = st.one_of(st.integers(-3, 300), st.integers(-(2**63), 2**64 - 1))
FLOATS = st.floats(allow_nan=True, allow_infinity=True, width=64)
TEXTS = st.one_of(st.text(max_size=12), st.sampled_from(["m2occ", "images", "lidar2img", "view_mask", "FP32",
                                                          "UINT8", "BOOL", "CAM_BACK", "nuscenes", "1"]))


@st.composite
def wire_message(draw, desc, depth: int = 0) -> bytes:
    """Bytes of a message of descriptor ``desc``: each field 0..n times, sometimes with the wrong wire type."""
    out = bytearray()
    for f in desc.fields:
        repeated = f.is_repeated
        huge = repeated and depth == 0 and f.type != F.TYPE_MESSAGE
        count = draw(st.sampled_from([0, 1, 1, 2, 7] + ([3000] if huge else [])))
        for _ in range(count if repeated else min(count, 2)):
            if draw(st.integers(0, 19)) == 0:  # a wrong wire type for this field
                wt = draw(st.sampled_from([0, 1, 2, 5]))
                payload = {0: _varint(draw(INTS)), 1: draw(st.binary(min_size=8, max_size=8)),
                           2: _varint(len(b := draw(st.binary(max_size=16)))) + b,
                           5: draw(st.binary(min_size=4, max_size=4))}[wt]
                out += _tag(f.number, wt) + payload
                continue
            t = f.type
            if t == F.TYPE_MESSAGE:
                body = draw(wire_message(f.message_type, depth + 1)) if depth < 3 else b""
                out += _tag(f.number, 2) + _varint(len(body)) + body
            elif t in (F.TYPE_STRING, F.TYPE_BYTES):
                raw = draw(st.one_of(TEXTS.map(str.encode), st.binary(max_size=24)))  # bytes: invalid UTF-8 too
                out += _tag(f.number, 2) + _varint(len(raw)) + raw
            elif t in (F.TYPE_DOUBLE, F.TYPE_FIXED64, F.TYPE_SFIXED64):
                out += _tag(f.number, 1) + struct.pack("<d", draw(FLOATS))
            elif t in (F.TYPE_FLOAT, F.TYPE_FIXED32, F.TYPE_SFIXED32):
                out += _tag(f.number, 5) + struct.pack("<f", draw(st.floats(width=32, allow_nan=True)))
            else:  # varint kinds: ints, bools, enums
                out += _tag(f.number, 0) + _varint(draw(INTS))
    if draw(st.integers(0, 9)) == 0 and out:  # truncated
        out = out[: draw(st.integers(0, len(out) - 1))]
    return bytes(out)


# ---- structured mutations of valid requests ---------------------------------------------------------------
MATRIX = st.lists(st.one_of(FLOATS, st.just(1.0)), max_size=20)


@st.composite
def mutated_predict(draw) -> bytes:
    req = valid_predict()
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["name", "image", "size", "matrix", "cams", "meta", "bytes"]))
        cam = req.cameras[draw(st.integers(0, len(req.cameras) - 1))] if req.cameras else None
        if kind == "name" and cam is not None:
            cam.name = draw(st.sampled_from(["", "CAM_ROOF", "CAM_BACK", "CAM_FRONT", "cam_front", "x" * 300]))
        elif kind == "image" and cam is not None:
            img = cam.image
            cam.image = draw(st.sampled_from([b"", img[: len(img) // 2], img[:20], b"\xff\xd8\xff" + bytes(50),
                                              b"\x89PNG\r\n\x1a\n" + bytes(40), img[::-1]]))
        elif kind == "size" and cam is not None:
            cam.width, cam.height = draw(st.integers(0, 2**32 - 1)), draw(st.sampled_from([0, 1, 64, 70000]))
        elif kind == "matrix" and cam is not None:
            field = draw(st.sampled_from(["intrinsics", "sensor2lidar", "lidar2img"]))
            cam.ClearField(field)
            getattr(cam, field).extend(draw(MATRIX))
        elif kind == "cams":
            extra = draw(st.sampled_from([1, 10, 1000]))
            req.cameras.extend(pb.Camera(name=draw(st.sampled_from(["CAM_FRONT", "CAM_BACK", "X"])))
                               for _ in range(extra))
        elif kind == "meta":
            req.encoding = draw(st.integers(0, 7)) if draw(st.booleans()) else req.encoding
            req.rig = draw(TEXTS)
            req.vehicle_id = draw(st.text(max_size=300))
        data = req.SerializeToString()
        if kind == "bytes":
            return data[: draw(st.integers(0, len(data)))]
    return req.SerializeToString()


DATATYPES = ["BOOL", "UINT8", "UINT16", "UINT32", "UINT64", "INT8", "INT16", "INT32", "INT64", "FP16", "FP32",
             "FP64", "BYTES", "BF16", "", "uint8"]


@st.composite
def mutated_infer(draw) -> bytes:
    req = valid_infer()
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["shape", "datatype", "raw", "name", "drop", "contents", "model", "params",
                                     "outputs", "bytes"]))
        i = draw(st.integers(0, len(req.inputs) - 1)) if req.inputs else 0
        if kind == "shape" and req.inputs:
            req.inputs[i].ClearField("shape")
            req.inputs[i].shape.extend(draw(st.lists(st.integers(-(2**63), 2**63 - 1) | st.integers(-2, 8),
                                                     max_size=6)))
        elif kind == "datatype" and req.inputs:
            req.inputs[i].datatype = draw(st.sampled_from(DATATYPES))
        elif kind == "raw" and req.raw_input_contents:
            j = draw(st.integers(0, len(req.raw_input_contents) - 1))
            raw = req.raw_input_contents[j]
            req.raw_input_contents[j] = draw(st.sampled_from([b"", raw[:-1], raw[: len(raw) // 2], raw + b"\0",
                                                              raw + raw]))
        elif kind == "name" and req.inputs:
            req.inputs[i].name = draw(st.sampled_from(["", "images", "view_mask", "labels", "x" * 100]))
        elif kind == "drop" and req.inputs:
            del req.inputs[i]
        elif kind == "contents" and req.inputs:  # typed contents instead of (or as well as) raw bytes
            if draw(st.booleans()):
                req.ClearField("raw_input_contents")
            c = req.inputs[i].contents
            c.fp32_contents.extend(draw(st.lists(st.floats(width=32, allow_nan=True), max_size=50)))
            c.uint_contents.extend(draw(st.lists(st.integers(0, 2**32 - 1), max_size=50)))
            c.bool_contents.extend(draw(st.lists(st.booleans(), max_size=10)))
        elif kind == "model":
            req.model_name = draw(st.sampled_from(["", "m2occ", "other"]))
            req.model_version = draw(st.sampled_from(["", "1", "x", "-1"]))
        elif kind == "params":
            p = req.parameters[draw(TEXTS)]
            choice = draw(st.sampled_from(["bool_param", "int64_param", "string_param"]))
            setattr(p, choice, draw({"bool_param": st.booleans(), "int64_param": st.integers(-(2**63), 2**63 - 1),
                                     "string_param": TEXTS}[choice]))
        elif kind == "outputs":
            req.outputs.add(name=draw(st.sampled_from(["labels", "confidence", "", "logits"])))
        if kind == "bytes":
            data = req.SerializeToString()
            return data[: draw(st.integers(0, len(data)))]
    return req.SerializeToString()


CASES = st.one_of(
    st.tuples(st.sampled_from(sorted(METHODS)), st.binary(max_size=2048)),
    st.sampled_from(sorted(m for m, t in METHODS.items() if t is not None)).flatmap(
        lambda m: st.tuples(st.just(m), wire_message(METHODS[m].DESCRIPTOR))),
    st.tuples(st.just(OCC + "Predict"), mutated_predict()),
    st.tuples(st.just(OIP + "ModelInfer"), mutated_infer()),
)
# CI runs the first 600 cases of the derandomized sequence (~2 minutes); M2OCC_FUZZ_CASES=2000 runs the full
# count of the full fuzzing run (~6 minutes on 2 cores).
N_CASES = int(os.environ.get("M2OCC_FUZZ_CASES", "600"))


def test_grpc_fuzz_every_answer_is_documented(server, channel):
    assert _call(channel, OCC + "Predict", valid_predict().SerializeToString()) == "OK"  # the seeds are valid
    assert _call(channel, OIP + "ModelInfer", valid_infer().SerializeToString()) == "OK"
    seen: dict[str, int] = {}
    bad: list[tuple[str, bytes, str]] = []

    @settings(max_examples=N_CASES, deadline=None, derandomize=True, database=None,
              suppress_health_check=list(HealthCheck))
    @given(CASES)
    def run(case):
        method, data = case
        code = _call(channel, method, data)
        seen[code] = seen.get(code, 0) + 1
        if code not in DOCUMENTED:
            bad.append((method, data[:64], code))

    run()
    assert sum(seen.values()) >= N_CASES, seen
    assert not bad, bad[:5]
    assert seen.get("INVALID_ARGUMENT", 0) > N_CASES // 2 and seen.get("OK", 0) > 0, seen
    # A stream of one good and one undecodable message ends with INVALID_ARGUMENT naming the index.
    stream = channel.stream_stream(OCC + "PredictStream")
    with pytest.raises(grpc.RpcError) as e:
        list(stream(iter([valid_predict().SerializeToString(), b"\xff\xff"]), timeout=60))
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT and e.value.details().startswith("requests[1]")
    # Still serving; no traceback in the log; the refusals are counted by method and code.
    assert httpx.get(server.url + "/readyz").status_code == 200
    assert _call(channel, OCC + "Predict", valid_predict().SerializeToString()) == "OK"
    log = "".join(server.stderr_lines)
    assert "Traceback" not in log and '"exc"' not in log
    metrics = httpx.get(server.url + "/metrics").text
    counted = re.search(r'm2occ_requests_total\{route="grpc:Predict",status="INVALID_ARGUMENT"\} (\d+)', metrics)
    assert counted and int(float(counted.group(1))) > 0


def test_undecodable_messages_name_the_type_and_log_one_line(server, channel):
    before = len(server.stderr_lines)
    with pytest.raises(grpc.RpcError) as e:
        channel.unary_unary(OIP + "ModelInfer")(b"\x0a\xff\xff\xff", timeout=10)
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert "inference.ModelInferRequest" in e.value.details()
    with pytest.raises(grpc.RpcError) as e:
        channel.unary_unary("/grpc.health.v1.Health/Check")(b"\xff", timeout=10)
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT
    new = "".join(server.stderr_lines[before:])
    assert "Traceback" not in new
