"""The service on real servers (uvicorn + grpc.aio on 127.0.0.1), real JPEGs from the nuScenes sample."""

from __future__ import annotations

import base64
import concurrent.futures
import copy
import io
import json
import os
import re
import signal
import socket
import subprocess
import time
from pathlib import Path

import grpc
import httpx
import numpy as np
import pytest
from grpc_health.v1 import health_pb2, health_pb2_grpc
from PIL import Image

from m2occ.client import Client, InvalidArgument, Overloaded, Unauthenticated
from m2occ.client.request import to_json
from m2occ.proto.v1 import occupancy_pb2 as pb
from m2occ.proto.v1 import occupancy_pb2_grpc as pb_grpc
from tests.integration.server_helpers import Server, free_port, make_checkpoint, metric, wait_for

pytestmark = pytest.mark.timeout(300)


@pytest.fixture(scope="module")
def server(tiny_ckpt):
    with Server(tiny_ckpt, "--max-body-bytes", str(4 * 1024 * 1024)) as s:
        yield s


@pytest.fixture(scope="module")
def sample_json(sample_req):
    return to_json(sample_req)


def post(server, body, **kw):
    return httpx.post(server.url + "/v1/occupancy", json=body, timeout=60, **kw)


# ---- the four transports -------------------------------------------------------------------------------
def test_same_grid_from_json_multipart_protobuf_and_grpc(server, sample_req):
    results = {}
    for name, kw in [("json", dict(url=server.url)), ("multipart", dict(url=server.url, rest_format="multipart")),
                     ("protobuf", dict(url=server.url, rest_format="protobuf")), ("grpc", dict(grpc=server.grpc_target))]:
        with Client(**kw) as c:
            results[name] = c.predict(sample_req)
    ref = results["json"]
    assert ref.labels.shape == (40, 40, 4) and ref.labels.dtype == np.uint8
    for name, r in results.items():
        assert np.array_equal(r.labels, ref.labels), name
        assert r.views == {"CAM_FRONT": "present", "CAM_FRONT_RIGHT": "present", "CAM_FRONT_LEFT": "present",
                           "CAM_BACK": "reconstructed", "CAM_BACK_LEFT": "present", "CAM_BACK_RIGHT": "present"}, name
        assert r.model["sha256"] == ref.model["sha256"] and len(r.model["sha256"]) == 64
        assert r.pc_range == [-50.0, -50.0, -5.0, 50.0, 50.0, 3.0]


def test_reply_metadata_and_request_id(server, sample_json):
    r = post(server, sample_json, headers={"x-request-id": "abc-123"})
    assert r.status_code == 200, r.text
    body = r.json()
    assert r.headers["x-request-id"] == "abc-123" and body["request_id"] == "abc-123"
    g = body["grid"]
    assert g["order"] == "xyz" and g["dtype"] == "uint8" and g["frame"] == "lidar" and g["encoding"] == "zstd"
    assert body["classes"][0] == "empty" and len(body["classes"]) == 17
    assert {"inference", "decode", "encode"} <= set(body["timing_ms"])
    assert body["vehicle_id"] == "veh-1" and body["frame_id"] == "f-1"


def test_rig_profile_and_lidar2img_calibration_agree(server, sample_json):
    """Same images, calibrated three ways (intrinsics+pose, lidar2img, the 'nuscenes' profile): same grid."""
    a = post(server, sample_json).json()
    via_l2i = copy.deepcopy(sample_json)
    for cam in via_l2i["cameras"]:
        k = np.eye(4)
        k[:3, :3] = np.array(cam.pop("intrinsics"))
        cam["lidar2img"] = (k @ np.linalg.inv(np.array(cam.pop("sensor2lidar")))).tolist()
    b = post(server, via_l2i).json()
    profile = copy.deepcopy(sample_json)
    profile["rig"] = "nuscenes"
    for cam in profile["cameras"]:
        for key in ("intrinsics", "sensor2lidar", "width", "height"):
            cam.pop(key, None)
    c = post(server, profile).json()
    grids = [np.frombuffer(base64.b64decode(x["grid"]["data"]), dtype=np.uint8) for x in (a, b, c)]
    assert a["grid"]["data"] == b["grid"]["data"] == c["grid"]["data"], [g.shape for g in grids]


def test_resized_images_are_accepted(server, sample_json):
    small = copy.deepcopy(sample_json)
    for cam in small["cameras"]:
        if cam["image"]:
            im = Image.open(io.BytesIO(base64.b64decode(cam["image"]))).resize((400, 225))
            buf = io.BytesIO()
            im.save(buf, format="PNG")
            cam["image"] = base64.b64encode(buf.getvalue()).decode()
    r = post(server, small)
    assert r.status_code == 200, r.text


@pytest.mark.parametrize("encoding", ["zstd", "lz4", "rle", "sparse", "raw"])
def test_every_encoding_decodes_to_the_same_grid(server, sample_req, encoding):
    req = copy.deepcopy(sample_req)
    req.encoding = {"zstd": pb.ZSTD, "lz4": pb.LZ4, "rle": pb.RLE, "sparse": pb.SPARSE, "raw": pb.RAW}[encoding]
    req.return_confidence = True
    with Client(server.url) as c:
        r = c.predict(req)
        ref = c.predict(sample_req)
    assert r.encoding == encoding
    assert np.array_equal(r.labels, ref.labels)
    assert r.confidence is not None and r.confidence.shape == r.labels.shape and r.confidence.max() > 0


@pytest.mark.parametrize("runtime", ["openvino", "onnxruntime"])
def test_an_exported_graph_runtime_serves_eagers_grid_and_says_so(server, tiny_ckpt, sample_req, runtime):
    with Server(tiny_ckpt, "--runtime", runtime, "--precision", "auto") as graph_server:
        m = httpx.get(graph_server.url + "/v1/model").json()
        assert m["runtime"] == runtime and m["precision"] == "fp32"  # the exported graphs run fp32 whatever auto says
        platform = httpx.get(graph_server.url + "/v2/models/m2occ").json()["platform"]
        assert platform == {"openvino": "openvino_onnx", "onnxruntime": "onnxruntime_onnx"}[runtime]
        with Client(graph_server.url) as c, Client(server.url) as ref:
            got, want = c.predict(sample_req), ref.predict(sample_req)
        # OpenVINO's static graphs per view count come in the background (in spare time); then it says so
        wait_for(lambda: httpx.get(graph_server.url + "/v1/model").json()["specialised"], 120)
    eager = httpx.get(server.url + "/v1/model").json()
    assert eager["runtime"] == "eager" and eager["specialised"] is True  # nothing to specialise
    assert float((got.labels == want.labels).mean()) >= 0.999
    assert got.views == want.views


def test_the_default_runtime_is_measured_within_the_accuracy_record_and_the_choice_cached(tmp_path, sample_req):
    import shutil

    from m2occ.model.inference.checkpoint import accuracy_path

    ck = make_checkpoint(tmp_path, "tiny", seed=3)
    sha = json.loads(ck.with_suffix(".json").read_text())["sha256"]
    # the record says openvino fp32 keeps the bound and onnxruntime does not: only the former may be timed
    rows = {"openvino/fp32": 0.0, "onnxruntime/fp32": 0.9}
    accuracy_path(ck).write_text(json.dumps({"sha256": sha, "scenes": 50, "rows": {
        k: {"max_abs_diou": d, "max_abs_dmiou": d, "agreement": 1.0} for k, d in rows.items()}}))
    env = {"M2OCC_RUNTIME": "auto", "M2OCC_PRECISION": "auto", "M2OCC_CACHE_DIR": str(tmp_path / "cache")}
    with Server(ck, env=env) as first:
        m = httpx.get(first.url + "/v1/model").json()
        choice = m["runtime_choice"]
        timed = {f"{r['runtime']}/{r['precision']}": r["ms"] for r in choice["table"]}
        assert choice["asked"] == "auto/auto" and choice["how"] == "measured"
        assert set(timed) == {"eager/fp32", "openvino/fp32"}
        assert f"{m['runtime']}/{m['precision']}" == min(timed, key=timed.get)
        with grpc.insecure_channel(f"127.0.0.1:{first.grpc_port}") as ch:
            info = pb_grpc.OccupancyServiceStub(ch).GetModelInfo(pb.GetModelInfoRequest(), timeout=10)
        assert (info.runtime, info.precision) == (m["runtime"], m["precision"])
        with Client(first.url) as c:
            assert c.predict(sample_req).labels.shape == (40, 40, 4)
    assert any("auto: chosen" in line for line in first.stderr_lines)
    with Server(ck, env=env) as second:  # same weights, machine and code: the cached choice, nothing timed
        again = httpx.get(second.url + "/v1/model").json()
    assert again["runtime_choice"]["how"] == "cached" and again["runtime"] == m["runtime"]
    shutil.rmtree(tmp_path / "cache")


def test_model_info_probes_and_docs(server):
    m = httpx.get(server.url + "/v1/model").json()
    assert m["camera_names"][3] == "CAM_BACK" and m["frame"] == "lidar" and m["grid_shape"] == [40, 40, 4]
    assert httpx.get(server.url + "/healthz").status_code == 200
    assert httpx.get(server.url + "/readyz").json()["ready"] is True
    assert httpx.get(server.url + "/v2/health/live").json() == {"live": True}
    assert httpx.get(server.url + "/v2/health/ready").status_code == 200
    assert httpx.get(server.url + "/v2").json()["name"] == "m2occ-serve"
    assert httpx.get(server.url + "/v2/models/m2occ").json()["outputs"][0]["shape"] == [40, 40, 4]
    spec = httpx.get(server.url + "/openapi.json").json()
    assert "LiDAR frame" in spec["paths"]["/v1/occupancy"]["post"]["description"]
    assert "multipart/form-data" in spec["paths"]["/v1/occupancy"]["post"]["requestBody"]["content"]
    assert httpx.get(server.url + "/docs").status_code == 200
    with grpc.insecure_channel(server.grpc_target) as ch:
        h = health_pb2_grpc.HealthStub(ch).Check(health_pb2.HealthCheckRequest(service="m2occ.v1.OccupancyService"))
        assert h.status == health_pb2.HealthCheckResponse.SERVING
        info = pb_grpc.OccupancyServiceStub(ch).GetModelInfo(pb.GetModelInfoRequest())
        assert list(info.grid_shape) == [40, 40, 4]


def test_the_images_healthcheck_asks_the_port_the_service_listens_on(server):
    """deploy/Dockerfile's HEALTHCHECK command, run as the container runs it, against a real server on another
    port than 8080 (M2OCC_HTTP_PORT set at run time): healthy; a port nothing listens on: unhealthy."""
    text = (Path(__file__).resolve().parents[2] / "deploy" / "Dockerfile").read_text()
    cmd = re.search(r"^HEALTHCHECK .*?\\\n\s*CMD (.+)$", text, re.M).group(1)
    env = {**os.environ, "M2OCC_HTTP_PORT": str(server.http_port)}
    assert subprocess.run(["sh", "-c", cmd], env=env, capture_output=True, timeout=30).returncode == 0
    env["M2OCC_HTTP_PORT"] = str(free_port())
    assert subprocess.run(["sh", "-c", cmd], env=env, capture_output=True, timeout=30).returncode != 0


def test_grpc_reflection_lists_the_services(server):
    from grpc_reflection.v1alpha import reflection_pb2, reflection_pb2_grpc

    with grpc.insecure_channel(server.grpc_target) as ch:
        stub = reflection_pb2_grpc.ServerReflectionStub(ch)
        resp = next(stub.ServerReflectionInfo(iter([reflection_pb2.ServerReflectionRequest(list_services="")])))
        names = {s.name for s in resp.list_services_response.service}
    assert {"m2occ.v1.OccupancyService", "grpc.health.v1.Health"} <= names


def test_predict_stream_answers_in_order(server, sample_req):
    reqs = []
    for i in range(3):
        r = copy.deepcopy(sample_req)
        r.frame_id = f"frame-{i}"
        r.request_id = f"req-{i}"
        reqs.append(r)
    with Client(grpc=server.grpc_target) as c:
        out = c.predict_stream(reqs)
    assert [o.request_id for o in out] == ["req-0", "req-1", "req-2"]


def test_metrics_count_requests_and_missing_views(server, sample_json):
    post(server, sample_json)
    text = httpx.get(server.url + "/metrics").text
    assert 'm2occ_missing_views_total{camera="CAM_BACK"}' in text
    assert 'm2occ_reconstructed_views_total{camera="CAM_BACK"}' in text
    assert 'm2occ_requests_total{route="/v1/occupancy",status="200"}' in text
    assert "m2occ_request_latency_seconds_bucket" in text and "m2occ_inference_seconds_count" in text
    assert "m2occ_queue_depth" in text


def test_logs_are_json_with_the_request_id(server, sample_json):
    post(server, sample_json, headers={"x-request-id": "log-me-42"})

    def logged() -> bool:
        lines = [json.loads(x) for x in list(server.stderr_lines) if x.startswith("{")]
        return any(x.get("request_id") == "log-me-42" and x["msg"] == "predicted" for x in lines)

    end = time.time() + 10  # the log line is written before the reply; the reader thread may lag behind
    while not logged() and time.time() < end:
        time.sleep(0.02)
    assert logged()


# ---- bad input: a clear 4xx naming the field, never a 500 --------------------------------------------------
def _corrupt(sample_json, mutate):
    body = copy.deepcopy(sample_json)
    mutate(body)
    return body


def _png(w: int, h: int) -> str:
    buf = io.BytesIO()
    Image.new("RGB", (w, h), (10, 20, 30)).save(buf, format="PNG")
    return base64.b64encode(buf.getvalue()).decode()


def _bomb() -> str:
    buf = io.BytesIO()
    Image.new("L", (9000, 9000), 0).save(buf, format="PNG")  # 81 Mpx, compresses to ~80 kB
    return base64.b64encode(buf.getvalue()).decode()


def _zero_pixel_png() -> str:
    import struct
    import zlib

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    raw = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 0, 0, 8, 2, 0, 0, 0)) + chunk(
        b"IDAT", zlib.compress(b"")) + chunk(b"IEND", b"")
    return base64.b64encode(raw).decode()


def _set(path, value):
    def f(body):
        cams = body["cameras"]
        i, key = path
        cams[i][key] = value(cams[i]) if callable(value) else value

    return f


BAD_INPUTS = {
    "invalid_base64": (_set((0, "image"), "not base64 !!!"), "cameras[0].image", "base64"),
    "corrupt_jpeg": (_set((0, "image"), base64.b64encode(b"\xff\xd8\xff\xe0garbage" * 20).decode()),
                     "cameras[0].image", "JPEG or PNG"),
    "truncated_jpeg": (_set((0, "image"), lambda c: base64.b64encode(base64.b64decode(c["image"])[:5000]).decode()),
                       "cameras[0].image", "decodable"),
    "zero_pixel_image": (_set((0, "image"), _zero_pixel_png()), "cameras[0].image", "JPEG or PNG"),
    "decompression_bomb": (_set((0, "image"), _bomb()), "cameras[0].image", "limit"),
    "wrong_matrix_shape": (_set((1, "intrinsics"), [[1, 0], [0, 1]]), "cameras[1].intrinsics", "3x3"),
    "nan_in_matrix": (_set((1, "intrinsics"), [[float("nan"), 0, 800], [0, 1200, 450], [0, 0, 1]]),
                      "cameras[1].intrinsics", "NaN"),
    "singular_intrinsics": (_set((1, "intrinsics"), [[0, 0, 800], [0, 1200, 450], [0, 0, 1]]),
                            "cameras[1].intrinsics", "singular"),
    "not_a_rotation": (_set((2, "sensor2lidar"), [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]),
                       "cameras[2].sensor2lidar", "not a rotation"),
    "unknown_camera": (_set((0, "name"), "CAM_ROOF"), "cameras[0].name", "unknown camera"),
    "duplicated_camera": (_set((1, "name"), "CAM_FRONT"), "cameras[1].name", "twice"),
    "no_image_at_all": (lambda b: [c.update(image=None) for c in b["cameras"]], "cameras", "no camera has an image"),
    "unknown_encoding": (lambda b: b.update(encoding="gzip"), "encoding", "should be 'zstd', 'lz4'"),
    "bad_vehicle_id": (lambda b: b.update(vehicle_id="fleet/**"), "vehicle_id", "letters"),
    "unknown_field": (lambda b: b.update(path="/etc/passwd"), "path", "extra inputs are not permitted"),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUTS))
def test_bad_input_rest(server, sample_json, case):
    mutate, field, words = BAD_INPUTS[case]
    r = httpx.post(server.url + "/v1/occupancy", content=json.dumps(_corrupt(sample_json, mutate)),
                   headers={"content-type": "application/json"}, timeout=60)
    assert 400 <= r.status_code < 500, (r.status_code, r.text)
    err = r.json()["error"]
    assert err["field"] == field, err
    assert words.lower() in err["message"].lower(), err


@pytest.mark.parametrize("case", ["corrupt_jpeg", "singular_intrinsics", "unknown_camera", "no_image_at_all"])
def test_bad_input_grpc(server, sample_req, sample_json, case):
    from google.protobuf import json_format  # noqa: F401  (protobuf is there; build the message by hand)

    mutate, field, _ = BAD_INPUTS[case]
    body = _corrupt(sample_json, mutate)
    req = pb.PredictRequest(vehicle_id=body["vehicle_id"])
    for c in body["cameras"]:
        req.cameras.add(name=c["name"], image=base64.b64decode(c["image"]) if c["image"] else b"",
                        width=c.get("width", 0), height=c.get("height", 0),
                        intrinsics=np.asarray(c["intrinsics"]).ravel().tolist(),
                        sensor2lidar=np.asarray(c["sensor2lidar"]).ravel().tolist())
    with Client(grpc=server.grpc_target) as c, pytest.raises(InvalidArgument) as e:
        c.predict(req)
    assert e.value.status == "INVALID_ARGUMENT" and e.value.field == field


def test_malformed_json_and_protobuf_are_400(server):
    r = httpx.post(server.url + "/v1/occupancy", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 400 and r.json()["error"]["field"] == "body"
    r = httpx.post(server.url + "/v1/occupancy", content=b"\xff\xff\xff\x07garbage",
                   headers={"content-type": "application/x-protobuf"})
    assert r.status_code == 400


def test_body_over_the_limit_is_413(server):
    r = httpx.post(server.url + "/v1/occupancy", content=b"{" + b" " * (5 * 1024 * 1024) + b"}",
                   headers={"content-type": "application/json"}, timeout=60)
    assert r.status_code == 413 and r.json()["error"]["code"] == "payload_too_large"


def test_wrong_content_type_is_415(server):
    r = httpx.post(server.url + "/v1/occupancy", content=b"hello", headers={"content-type": "text/plain"})
    assert r.status_code == 415 and r.json()["error"]["field"] == "content-type"


def test_deadline_gives_504_and_deadline_exceeded(server, sample_json, sample_req):
    r = post(server, sample_json, headers={"x-deadline-ms": "1"})
    assert r.status_code == 504, r.text
    with grpc.insecure_channel(server.grpc_target) as ch, pytest.raises(grpc.RpcError) as e:
        pb_grpc.OccupancyServiceStub(ch).Predict(sample_req, timeout=0.001)
    assert e.value.code() == grpc.StatusCode.DEADLINE_EXCEEDED
    assert post(server, sample_json).status_code == 200  # and the server still works


def test_fuzz_over_the_request_schema_never_5xx(server, sample_json):
    """Bounded hypothesis fuzz of request bodies shaped by the OpenAPI schema; then the server still answers."""
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    matrix = st.one_of(st.none(), st.lists(st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
                                           max_size=5))
    cam = st.fixed_dictionaries({"name": st.sampled_from(["CAM_FRONT", "CAM_BACK", "X", ""])},
                                optional={"image": st.one_of(st.none(), st.text(max_size=20),
                                                             st.just(sample_json["cameras"][0]["image"])),
                                          "width": st.integers(-5, 70000), "height": st.integers(-5, 70000),
                                          "intrinsics": matrix, "sensor2lidar": matrix, "lidar2img": matrix})
    body = st.fixed_dictionaries({"cameras": st.lists(cam, max_size=4)},
                                 optional={"encoding": st.text(max_size=8), "rig": st.one_of(st.none(), st.text(max_size=8)),
                                           "vehicle_id": st.text(max_size=10), "timestamp_us": st.integers(),
                                           "return_confidence": st.booleans()})
    seen = set()

    @settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck), database=None)
    @given(body)
    def run(b):
        r = httpx.post(server.url + "/v1/occupancy", content=json.dumps(b), headers={"content-type": "application/json"},
                       timeout=60)
        seen.add(r.status_code)
        assert r.status_code < 500, (b, r.text)

    run()
    assert seen  # it ran
    assert httpx.get(server.url + "/healthz").status_code == 200
    assert post(server, sample_json).status_code == 200


# ---- concurrency ---------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def slow_server(small_ckpt):
    """The small config with random weights (a few hundred ms a frame), a queue of 2."""
    with Server(small_ckpt, "--queue-size", "2") as s:
        yield s


def _wait_busy(server, depth: int = 1, timeout: float = 30) -> dict:
    """Wait until the server reports ``depth`` admitted requests (a condition, not a sleep); its /healthz."""
    end = time.time() + timeout
    while time.time() < end:
        h = httpx.get(server.url + "/healthz", timeout=5).json()
        if h["queue_depth"] >= depth:
            return h
    raise AssertionError("the server never reported a request in flight")


def test_health_answers_while_an_inference_runs(slow_server, sample_json):
    with concurrent.futures.ThreadPoolExecutor(3) as pool:
        futs = [pool.submit(post, slow_server, sample_json) for _ in range(2)]
        busy = _wait_busy(slow_server)  # answered while an inference was in flight
        with grpc.insecure_channel(slow_server.grpc_target) as ch:
            g = health_pb2_grpc.HealthStub(ch).Check(health_pb2.HealthCheckRequest(), timeout=5)
        results = [f.result() for f in futs]
    assert busy["queue_depth"] >= 1 and g.status == health_pb2.HealthCheckResponse.SERVING
    assert all(r.status_code == 200 for r in results)


def test_overload_gives_429_then_recovers(slow_server, sample_json, sample_req):
    with concurrent.futures.ThreadPoolExecutor(6) as pool:
        futs = [pool.submit(post, slow_server, sample_json) for _ in range(6)]
        codes = [f.result() for f in futs]
    statuses = sorted(r.status_code for r in codes)
    assert 429 in statuses and 200 in statuses, statuses
    refused = next(r for r in codes if r.status_code == 429)
    assert int(refused.headers["retry-after"]) >= 1 and refused.json()["error"]["code"] == "overloaded"
    # gRPC: RESOURCE_EXHAUSTED as typed SDK error (retries off, to see it)
    with Client(grpc=slow_server.grpc_target, retry=None) as c, concurrent.futures.ThreadPoolExecutor(6) as pool:
        futs = [pool.submit(c.predict, sample_req) for _ in range(6)]
        errors = []
        for f in futs:
            try:
                f.result()
            except Overloaded as exc:
                errors.append(exc)
    assert errors and errors[0].status == "RESOURCE_EXHAUSTED" and errors[0].retry_after_s >= 1
    assert post(slow_server, sample_json).status_code == 200  # recovered


def test_a_full_queue_refuses_without_reading_the_body(slow_server, sample_json):
    """Admission on the headers: with the queue full, a ~1 MB request gets 429 and its body is never read.

    The signal is the server's own count of body bytes read, not a timing. The queue is full while the
    two admitted requests are in flight; a try whose refused request arrived after one of them ended
    (and was therefore admitted) is repeated.
    """
    body = json.dumps(sample_json).encode()
    assert len(body) > 900_000  # five JPEGs of the real sample, base64
    series = 'm2occ_request_body_bytes_total{route="/v1/occupancy"}'
    for _attempt in range(5):
        base = metric(slow_server.url, series, 0.0)
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            futs = [pool.submit(post, slow_server, sample_json) for _ in range(2)]  # fill the queue of 2
            end = time.time() + 30
            while time.time() < end and not (
                    metric(slow_server.url, series, 0.0) >= base + 1.8 * len(body)
                    and httpx.get(slow_server.url + "/healthz", timeout=5).json()["queue_depth"] == 2):
                pass
            before = metric(slow_server.url, series, 0.0)  # both admitted bodies read
            r = httpx.post(slow_server.url + "/v1/occupancy", content=body, headers={"content-type": "application/json"},
                           timeout=60)
            after = metric(slow_server.url, series, 0.0)
            done = [f.result() for f in futs]
        assert all(d.status_code == 200 for d in done)
        if r.status_code == 429:
            break
    assert r.status_code == 429 and int(r.headers["retry-after"]) >= 1, r.status_code
    assert after == before  # not a byte of the refused body was read
    # Content-Length over the limit: 413 from the headers alone, whatever the queue holds.
    r = httpx.post(slow_server.url + "/v1/occupancy", content=b"x" * 9 * 1024 * 1024,
                   headers={"content-type": "application/json"}, timeout=30)
    assert r.status_code == 413 and r.json()["error"]["field"] == "body"


def test_sdk_retries_an_overloaded_server_until_it_succeeds(slow_server, sample_req):
    from m2occ.client import RetryPolicy

    policy = RetryPolicy(attempts=10, initial_backoff_s=0.05, max_backoff_s=0.5)
    for kw in ({"url": slow_server.url}, {"grpc": slow_server.grpc_target}):
        with Client(**kw, retry=policy, timeout=120) as c, concurrent.futures.ThreadPoolExecutor(5) as pool:
            results = [f.result() for f in [pool.submit(c.predict, sample_req) for _ in range(5)]]
        assert all(r.labels.shape for r in results)  # all five eventually answered, queue of 2


def test_sdk_honours_retry_after_and_bounds_its_attempts():
    """Against a real HTTP server that always answers 429 Retry-After: 1: 3 attempts, >= 2 s apart in total."""
    import threading
    from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

    from m2occ.client import RetryPolicy

    calls: list[float] = []

    class Always429(BaseHTTPRequestHandler):
        def do_POST(self):  # noqa: N802 - http.server's naming
            calls.append(time.monotonic())
            self.rfile.read(int(self.headers["content-length"]))
            body = b'{"error": {"code": "overloaded", "field": "", "message": "full"}, "request_id": ""}'
            self.send_response(429)
            self.send_header("retry-after", "1")
            self.send_header("content-length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args):
            pass

    srv = ThreadingHTTPServer(("127.0.0.1", 0), Always429)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    try:
        with Client(f"http://127.0.0.1:{srv.server_address[1]}", retry=RetryPolicy(attempts=3, initial_backoff_s=0.01,
                                                                                   max_backoff_s=0.02)) as c:
            with pytest.raises(Overloaded):
                c.predict(pb.PredictRequest(vehicle_id="v"))
    finally:
        srv.shutdown()
    assert len(calls) == 3  # bounded: the first try and two retries, then the last error is raised
    assert all(b - a >= 0.99 for a, b in zip(calls, calls[1:], strict=False))  # never sooner than Retry-After


def test_405_carries_allow(server):
    r = httpx.put(server.url + "/v1/occupancy", timeout=10)
    assert r.status_code == 405 and r.headers["allow"] == "POST"
    r = httpx.post(server.url + "/readyz", timeout=10)
    assert r.status_code == 405 and r.headers["allow"] == "GET"


def test_sigterm_drains_in_flight_requests(small_ckpt, sample_json):
    s = Server(small_ckpt)
    try:
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            futs = [pool.submit(post, s, sample_json) for _ in range(2)]
            _wait_busy(s, depth=2)
            rc = s.terminate()
            results = [f.result() for f in futs]
        assert rc == 0
        assert [r.status_code for r in results] == [200, 200]
        with pytest.raises(httpx.HTTPError):
            httpx.get(s.url + "/healthz", timeout=2)
    finally:
        s.kill()


def test_sigterm_drains_in_flight_grpc_calls(small_ckpt, sample_req):
    s = Server(small_ckpt)
    try:
        with grpc.insecure_channel(s.grpc_target) as ch, concurrent.futures.ThreadPoolExecutor(2) as pool:
            stub = pb_grpc.OccupancyServiceStub(ch)
            futs = [pool.submit(stub.Predict, sample_req, timeout=60) for _ in range(2)]
            _wait_busy(s, depth=2)  # both messages in and admitted
            rc = s.terminate()
            replies = [f.result() for f in futs]  # a 503/UNAVAILABLE would raise here
        assert rc == 0
        assert [r.vehicle_id for r in replies] == ["veh-1", "veh-1"] and all(r.grid.data for r in replies)
    finally:
        s.kill()


def test_a_request_admitted_before_sigterm_whose_body_comes_during_the_drain_is_answered(small_ckpt, sample_json):
    """Admission is on the headers: a request admitted, SIGTERM, then its body — still 200, not 503."""
    body = json.dumps(sample_json).encode()
    s = Server(small_ckpt)
    try:
        with socket.create_connection(("127.0.0.1", s.http_port), timeout=60) as sock:
            sock.sendall(b"POST /v1/occupancy HTTP/1.1\r\nhost: 127.0.0.1\r\ncontent-type: application/json\r\n"
                         b"content-length: %d\r\n\r\n" % len(body))
            _wait_busy(s)  # admitted on its headers, body not sent yet
            s.proc.send_signal(signal.SIGTERM)
            end = time.time() + 30
            while time.time() < end:  # the drain has begun once the listener is closed
                try:
                    httpx.get(s.url + "/healthz", timeout=2)
                except (httpx.ConnectError, httpx.RemoteProtocolError, httpx.ReadError):
                    # refused, or (the race a loaded machine shows) accepted just before the listener closed and
                    # then closed unanswered by the draining server: either way it takes no new request
                    break
            else:
                raise AssertionError("the server never stopped listening after SIGTERM")
            sock.sendall(body)
            head = sock.recv(65536).split(b"\r\n", 1)[0]
        assert head == b"HTTP/1.1 200 OK"
        assert s.proc.wait(60) == 0
    finally:
        s.kill()


def test_not_ready_until_loaded_and_refuses_a_corrupt_checkpoint(ckpt_dir, tmp_path):
    import shutil
    import subprocess
    import sys

    ck = make_checkpoint(ckpt_dir, "tiny")
    bad = tmp_path / "bad.safetensors"
    shutil.copy(ck, bad)
    shutil.copy(ck.with_suffix(".json"), bad.with_suffix(".json"))
    data = bytearray(bad.read_bytes())
    data[-3] ^= 0x55
    bad.write_bytes(bytes(data))
    sha = json.loads(bad.with_suffix(".json").read_text())["sha256"]
    out = subprocess.run([sys.executable, "-m", "m2occ.cli", "serve", "--checkpoint", str(bad), "--http-port", "0",
                          "--grpc-port", "0", "--no-zenoh"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2
    assert str(bad) in out.stderr and sha in out.stderr
    missing = tmp_path / "gone.safetensors"
    shutil.copy(ck.with_suffix(".json"), missing.with_suffix(".json"))
    out = subprocess.run([sys.executable, "-m", "m2occ.cli", "serve", "--checkpoint", str(missing), "--http-port", "0",
                          "--grpc-port", "0", "--no-zenoh"], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "gone.safetensors" in out.stderr and sha in out.stderr


# ---- security ----------------------------------------------------------------------------------------------
def test_bearer_token_on_rest_and_grpc(tiny_ckpt, sample_json, sample_req):
    with Server(tiny_ckpt, env={"M2OCC_AUTH_TOKEN": "s3cret"}) as s:
        assert post(s, sample_json).status_code == 401
        assert post(s, sample_json, headers={"authorization": "Bearer nope"}).status_code == 401
        assert post(s, sample_json, headers={"authorization": "Bearer s3cret"}).status_code == 200
        assert httpx.get(s.url + "/healthz").status_code == 200  # probes stay open
        with Client(grpc=s.grpc_target) as c, pytest.raises(Unauthenticated):
            c.predict(sample_req)
        with Client(grpc=s.grpc_target, token="s3cret") as c:
            assert c.predict(sample_req).labels.shape == (40, 40, 4)


def _self_signed(tmp_path):
    import datetime
    import ipaddress

    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    key = ec.generate_private_key(ec.SECP256R1())
    name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "127.0.0.1")])
    now = datetime.datetime.now(datetime.UTC)
    cert = (x509.CertificateBuilder().subject_name(name).issuer_name(name).public_key(key.public_key())
            .serial_number(x509.random_serial_number()).not_valid_before(now - datetime.timedelta(minutes=5))
            .not_valid_after(now + datetime.timedelta(days=1))
            .add_extension(x509.SubjectAlternativeName([x509.IPAddress(ipaddress.ip_address("127.0.0.1")),
                                                        x509.DNSName("localhost")]), critical=False)
            .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
            .sign(key, hashes.SHA256()))
    cert_path, key_path = tmp_path / "cert.pem", tmp_path / "key.pem"
    cert_path.write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    key_path.write_bytes(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                           serialization.NoEncryption()))
    return cert_path, key_path


def test_tls_on_rest_and_grpc(tiny_ckpt, sample_req, tmp_path):
    cert, key = _self_signed(tmp_path)
    s = Server(tiny_ckpt, "--tls-cert", str(cert), "--tls-key", str(key), wait_ready=False)
    try:
        assert s.scheme == "https"
        s.wait_ready(verify=str(cert))
        with Client(s.url, tls_ca=str(cert)) as c:
            assert c.predict(sample_req).views["CAM_BACK"] == "reconstructed"
        with Client(grpc=s.grpc_target, tls_ca=str(cert)) as c:
            assert c.predict(sample_req).labels.shape == (40, 40, 4)
        with pytest.raises(httpx.HTTPError):  # plain HTTP is not served
            httpx.get(f"http://127.0.0.1:{s.http_port}/healthz", timeout=3)
    finally:
        s.kill()


def test_async_client_rest_and_grpc(server, sample_req):
    import asyncio

    from m2occ.client import AsyncClient

    async def go():
        async with AsyncClient(server.url) as a, AsyncClient(grpc=server.grpc_target) as b:
            ra, rb = await asyncio.gather(a.predict(sample_req), b.predict(sample_req))
        return ra, rb

    ra, rb = asyncio.run(go())
    assert np.array_equal(ra.labels, rb.labels) and ra.views["CAM_BACK"] == "reconstructed"


def test_sdk_errors_carry_the_server_message(server, sample_req):
    bad = copy.deepcopy(sample_req)
    bad.cameras[0].name = "CAM_ROOF"
    with Client(server.url) as c, pytest.raises(InvalidArgument) as e:
        c.predict(bad)
    assert e.value.status == 422 and e.value.field == "cameras[0].name" and "CAM_ROOF" in e.value.message
