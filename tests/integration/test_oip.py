"""The Open Inference Protocol v2 with a stock Triton client (tritonclient, http and grpc), unchanged.

tritonclient pins protobuf < 7 (ours is 7), so it runs from its own environment, .venv-oip, which
scripts/setup.sh creates — as a user's client would be: another process, speaking only the protocol.
"""

from __future__ import annotations

import io
import json
import subprocess
from pathlib import Path

import httpx
import numpy as np
import pytest
import zenoh
from PIL import Image

from m2occ.client import Client, camera, request_from_folder
from m2occ.client.request import make_request
from m2occ.fleet.zenoh import zenoh_config
from m2occ.model.network.config import get_config
from m2occ.model.network.rig import Rig
from tests.conftest import SAMPLE_0061
from tests.integration.server_helpers import Server, free_port, wait_for

REPO = Path(__file__).resolve().parents[2]
OIP_PYTHON = REPO / ".venv-oip" / "bin" / "python"
pytestmark = [pytest.mark.timeout(600),
              pytest.mark.skipif(not OIP_PYTHON.is_file(), reason="no .venv-oip (scripts/setup.sh creates it)")]


@pytest.fixture(scope="module")
def tensors(tmp_path_factory):
    """The real sample (CAM_BACK missing) as the model's input tensors: images at the input size, lidar2img for it."""
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    cfg = get_config("tiny")
    h, w = cfg.image_size
    req = request_from_folder(SAMPLE_0061, drop=["CAM_BACK"])
    by = {c.name: c for c in req.cameras}
    names = list(cfg.camera_names)
    rig = Rig.from_calibration(names, [np.reshape(by[n].intrinsics, (3, 3)) for n in names],
                               [np.reshape(by[n].sensor2lidar, (4, 4)) for n in names],
                               [(by[n].width, by[n].height) for n in names])
    images, mask = [], []
    for n in names:
        if by[n].image:
            im = Image.open(io.BytesIO(by[n].image)).convert("RGB").resize((w, h), Image.BILINEAR)
            images.append(np.asarray(im).transpose(2, 0, 1))
        else:
            images.append(np.zeros((3, h, w), np.uint8))
        mask.append(bool(by[n].image))
    out = {"images": np.stack(images).astype(np.uint8), "lidar2img": rig.lidar2img((h, w)).numpy(),
           "view_mask": np.array(mask)}
    path = tmp_path_factory.mktemp("oip") / "in.npz"
    np.savez(path, **out)
    return out, path


def _v1_labels(server: Server, t: dict) -> np.ndarray:
    """The same tensors through /v1/occupancy: lossless PNGs at the input size, calibrated by lidar2img."""
    names = list(get_config("tiny").camera_names)
    h, w = get_config("tiny").image_size
    cams = []
    for i, n in enumerate(names):
        data = None
        if t["view_mask"][i]:
            buf = io.BytesIO()
            Image.fromarray(t["images"][i].transpose(1, 2, 0)).save(buf, format="PNG")
            data = buf.getvalue()
        cams.append(camera(n, data, lidar2img=t["lidar2img"][i], width=w, height=h))
    with Client(server.url) as c:
        return c.predict(make_request(cams, vehicle_id="veh-v1")).labels


def test_stock_triton_client_http_and_grpc(tensors, tiny_ckpt, tmp_path):
    t, path = tensors
    port = free_port()
    with Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{port}", zenoh=True) as s:
        sub = zenoh.open(zenoh_config("peer", [f"tcp/127.0.0.1:{port}"], []))
        views = []
        handle = sub.declare_subscriber("m2occ/fleet/veh-oip/views", lambda x: views.append(json.loads(x.payload.to_string())))
        try:
            expected = _v1_labels(s, t)
            wait_for(lambda: bool(list(sub.info.peers_zid())), 10)
            out = tmp_path / "out.npz"
            run = subprocess.run([str(OIP_PYTHON), str(REPO / "tests/integration/oip_client.py"), s.url, s.grpc_target,
                                  str(path), str(out)], capture_output=True, text=True, timeout=300)
            assert run.returncode == 0, run.stderr[-3000:]
            got = np.load(out)
            report = json.loads(Path(str(out) + ".json").read_text())
            for proto in ("http", "grpc"):
                r = report[proto]
                assert r["live"] and r["ready"] and r["model_ready"] and not r["other_model_ready"]
                assert r["server_metadata"]["name"] == "m2occ-serve"
                assert "binary_tensor_data" in r["server_metadata"]["extensions"]
                assert [i["name"] for i in r["model_metadata"]["inputs"]] == ["images", "lidar2img", "view_mask"]
                assert r["model_metadata"]["inputs"][0]["shape"] == [6, 3, 64, 128]
                assert np.array_equal(got[f"{proto}_labels"], expected), proto  # the same grid as /v1
                assert got[f"{proto}_confidence"].shape == expected.shape
                assert "inputs.images.shape" in r["error"]["message"]  # our message reached the stock client
            assert r["error"]["status"] == "StatusCode.INVALID_ARGUMENT"
            assert report["http"]["error"]["status"] == "422"
            assert np.array_equal(got["http_json_labels"], expected)  # JSON tensors, no binary extension
            # the same events and metrics as /v1
            wait_for(lambda: len(views) >= 2, 10)
            assert {v["frame_id"] for v in views} >= {"http-1", "grpc-1"}
            assert all(v["missing"] == ["CAM_BACK"] and v["reconstructed"] == ["CAM_BACK"] for v in views)
            text = httpx.get(s.url + "/metrics").text
            assert 'm2occ_requests_total{route="/v2/models/{name}/infer",status="200"}' in text
            assert 'm2occ_requests_total{route="grpc:ModelInfer",status="OK"}' in text
        finally:
            handle.undeclare()
            sub.close()


def test_oip_errors_are_the_protocol_shape(tiny_ckpt):
    with Server(tiny_ckpt) as s:
        for method, path, body in (("POST", "/v2/models/m2occ/infer", b"{not json"),
                                   ("POST", "/v2/models/m2occ/infer", json.dumps({"inputs": []}).encode()),
                                   ("POST", "/v2/models/other/infer", b"{}"),
                                   ("GET", "/v2/models/m2occ/versions/nope", None)):
            r = httpx.request(method, s.url + path, content=body, timeout=30)
            assert 400 <= r.status_code < 500, (path, r.status_code)
            assert set(r.json()) == {"error"} and isinstance(r.json()["error"], str) and r.json()["error"]
        r = httpx.post(s.url + "/v2/models/m2occ/infer", content=json.dumps({"inputs": []}), timeout=30)
        assert r.status_code == 422 and "view_mask" in r.json()["error"] or "missing input" in r.json()["error"]
