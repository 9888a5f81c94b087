"""Foxglove end to end: ``m2occ predict --mcap`` and ``m2occ score --mcap`` recordings read back by the stock reader,
a live instance (``--foxglove``) seen by ``@foxglove/ws-protocol``'s client, a viewer that never reads, bad input."""

from __future__ import annotations

import base64
import hashlib
import json
import pickle
import select
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from websockets.sync.client import connect

from m2occ.cli import main
from m2occ.client import Client, request_from_folder
from m2occ.model.data import synth
from m2occ.viz.foxglove import GRID_TOPIC, GROUND_TRUTH_TOPIC, VIEWS_TOPIC, calibration_topic, grid_arrays, read_recording
from tests.integration.server_helpers import Server, metric

pytestmark = pytest.mark.timeout(300)
ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT.parent / "shared" / "data" / "nuscenes-sample" / "scene-0916_b5989651_mini-val"
NODE = ROOT / "tests" / "node"
needs_node = pytest.mark.skipif(shutil.which("node") is None or not (NODE / "node_modules" / "@foxglove").is_dir(),
                                reason="node or tests/node/node_modules (scripts/setup.sh: npm ci) not installed")


@pytest.fixture(scope="module")
def server(tiny_ckpt):
    with Server(tiny_ckpt, "--foxglove", "127.0.0.1:0", "--foxglove-queue", "2") as s:
        assert s.foxglove_port
        yield s


def test_predict_mcap_holds_the_reply_and_the_requests_calibration(server, tmp_path):
    out, npy = tmp_path / "frame.mcap", tmp_path / "frame.npy"
    assert main(["predict", "--server", server.url, "--folder", str(SAMPLE), "--drop", "CAM_BACK", "--confidence",
                 "--out", str(npy), "--mcap", str(out), "--mcap-color", "confidence"]) == 0
    msgs = list(read_recording(out))
    by = {m.topic: m.message for m in msgs}
    labels = np.load(npy)
    assert np.array_equal(grid_arrays(by[GRID_TOPIC])["label"], labels)
    cells = grid_arrays(by[GRID_TOPIC])
    occupied = cells["alpha"] > 0  # coloured by confidence: red (unsure) through yellow to green (certain)
    c = cells["confidence"][occupied].astype(int)
    assert occupied.any() and (cells["green"][occupied] == np.clip(2 * c, 0, 255)).all()
    assert (cells["red"][occupied] == np.clip(510 - 2 * c, 0, 255)).all()
    views = {v["name"]: v["status"] for v in by[VIEWS_TOPIC]["views"]}
    assert views["CAM_BACK"] == "reconstructed" and sum(s == "present" for s in views.values()) == 5
    cal = json.loads((SAMPLE / "calibration.json").read_text())
    assert by[VIEWS_TOPIC]["frame_id"] == cal["sample_token"]
    assert {m.log_time_ns for m in msgs} == {cal["timestamp_us"] * 1000}  # the frame's own time
    for name, c in cal["cameras"].items():
        got = by[calibration_topic(name)]
        assert np.allclose(np.reshape(got.K, (3, 3)), c["intrinsic_3x3"]) and (got.width, got.height) == (c["width"],
                                                                                                         c["height"])
    assert "/CAM_BACK/image/compressed" not in by
    assert by["/CAM_FRONT/image/compressed"].data == (SAMPLE / cal["cameras"]["CAM_FRONT"]["file"]).read_bytes()


def test_predict_refuses_an_unwritable_mcap_before_sending(server, tmp_path, capsys):
    before = metric(server.url, 'm2occ_requests_total{route="/v1/occupancy",status="200"}')
    (tmp_path / "file").write_text("x")
    for bad, why in ((tmp_path / "file" / "x.mcap", "no folder"), (tmp_path, "is a folder")):
        assert main(["predict", "--server", server.url, "--folder", str(SAMPLE), "--mcap", str(bad)]) == 2
        assert why in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file"]
    assert metric(server.url, 'm2occ_requests_total{route="/v1/occupancy",status="200"}') == before


@needs_node
def test_ws_protocol_client_receives_the_grid_of_a_request_it_then_sends(server):
    node = subprocess.Popen(["node", str(NODE / "live_grid.cjs"), f"ws://127.0.0.1:{server.foxglove_port}",
                             GRID_TOPIC], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert node.stdout.readline().strip() == "subscribed"
        # "subscribed" is printed when the client sent its subscription: the same frame is sent again until the
        # server has it (the grid of one frame is the same every time)
        with Client(url=server.url) as c:
            req = request_from_folder(SAMPLE, drop=["CAM_FRONT"])
            for _ in range(20):
                res = c.predict(req)
                if select.select([node.stdout], [], [], 1.0)[0]:
                    break
        got = json.loads(node.stdout.readline())
        assert node.wait(30) == 0, node.stderr.read()
    finally:
        node.kill()
    label = np.frombuffer(base64.b64decode(got["message"]["fields"]["label"]), np.uint8)
    assert np.array_equal(label.reshape(res.labels.shape[::-1]).transpose(2, 1, 0), res.labels)
    cal = json.loads((SAMPLE / "calibration.json").read_text())
    assert int(got["timestamp"]) == cal["timestamp_us"] * 1000


def test_a_viewer_that_never_reads_costs_its_frames_not_requests(server):
    with connect(f"ws://127.0.0.1:{server.foxglove_port}", subprotocols=["foxglove.websocket.v1"],
                 max_size=None) as ws:
        json.loads(ws.recv())
        channels = json.loads(ws.recv())["channels"]
        ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": i, "channelId": c["id"]}
                                                                 for i, c in enumerate(channels)]}))
        dropped0 = metric(server.url, 'm2occ_foxglove_frames_total{outcome="dropped"}')
        req = request_from_folder(SAMPLE)
        sent = 0
        with Client(url=server.url) as c:
            # frames of ~1 MB (six nuScenes JPEGs) fill the socket buffers, then the viewer's queue of 2
            while metric(server.url, 'm2occ_foxglove_frames_total{outcome="dropped"}') == dropped0:
                assert c.predict(req).labels.size > 0
                sent += 1
                assert sent < 200, "no frame dropped for a viewer that never reads"
        assert server.proc.poll() is None
        # and it does not hold the drain: SIGTERM with the stalled viewer still connected ends in exit 0 (this is the
        # module's last test of the server)
        assert server.terminate(timeout=30) == 0


def test_a_foxglove_port_in_use_stops_the_start_with_its_flag(tiny_ckpt):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        done = subprocess.run([sys.executable, "-m", "m2occ.cli", "serve", "--checkpoint", str(tiny_ckpt), "--no-zenoh",
                               "--http-port", "0", "--grpc-port", "0", "--foxglove", f"127.0.0.1:{port}"],
                              capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert f"--foxglove: 127.0.0.1:{port}: cannot listen" in done.stderr


@pytest.fixture(scope="module")
def scenes(tmp_path_factory) -> Path:
    """Six synthetic samples as two scenes of three, their times out of order in the info file."""
    d = tmp_path_factory.mktemp("scenes")
    synth.generate(d, 6, "val", width=128, height=72, workers=1, progress=False)
    info = pickle.loads((d / "infos_val.pkl").read_bytes())
    for k, e in enumerate(info["infos"]):
        e["scene_token"] = f"scene-{'ab'[k % 2]}"
        e["timestamp"] = 1_600_000_000_000_000 + (10 - k) * 500_000
    (d / "infos_val.pkl").write_bytes(pickle.dumps(info))
    return d


def test_score_mcap_one_whole_recording_per_scene_in_time_order(scenes, tiny_ckpt, tmp_path):
    out, rec = tmp_path / "out", tmp_path / "rec"
    common = ["score", "--no-progress", "--data", str(scenes), "--checkpoint", str(tiny_ckpt), "--out", str(out),
              "--drop", "CAM_BACK", "--mcap", str(rec)]
    assert main([*common, "--shard", "0/2"]) == 0
    assert main([*common, "--shard", "1/2"]) == 0
    files = sorted(p.relative_to(rec).as_posix() for p in rec.rglob("*") if p.is_file())
    assert files == ["missing_CAM_BACK/scene-a.mcap", "missing_CAM_BACK/scene-b.mcap"]
    idx = [json.loads((out / f"index-{i}-of-2.json").read_text()) for i in range(2)]
    assert [d["recordings"]["written"] for d in idx] == [1, 1] and all(d["shard_by"] == "scene" for d in idx)
    msgs = list(read_recording(rec / "missing_CAM_BACK" / "scene-a.mcap"))
    views = [m for m in msgs if m.topic == VIEWS_TOPIC]
    assert [m.log_time_ns for m in views] == sorted(m.log_time_ns for m in views) and len(views) == 3
    tokens = [m.message["frame_id"] for m in views]
    info = pickle.loads((scenes / "infos_val.pkl").read_bytes())["infos"]
    assert tokens == [info[k]["token"] for k in (4, 2, 0)]  # the scene's samples by time, not by file order
    grids = [grid_arrays(m.message)["label"] for m in msgs if m.topic == GRID_TOPIC]
    for tok, grid in zip(tokens, grids, strict=True):
        d = json.loads((out / "samples" / "missing_CAM_BACK" / f"{tok}.json").read_text())
        assert d["grid"]["sha256"] == hashlib.sha256(grid.tobytes()).hexdigest()
    assert len([m for m in msgs if m.topic == GROUND_TRUTH_TOPIC]) == 3
    assert main(["score-merge", "--out", str(out)]) == 0
    # a rerun after a kill: the partial file goes, the recording is written whole, the others stay untouched
    partial = rec / "missing_CAM_BACK" / "scene-a.mcap.partial-4242"
    (rec / "missing_CAM_BACK" / "scene-a.mcap").rename(partial)
    kept = (rec / "missing_CAM_BACK" / "scene-b.mcap").stat().st_mtime_ns
    assert main([*common, "--shard", "0/2"]) == 0
    assert not partial.exists() and len(list(read_recording(rec / "missing_CAM_BACK" / "scene-a.mcap"))) == len(msgs)
    assert (rec / "missing_CAM_BACK" / "scene-b.mcap").stat().st_mtime_ns == kept


def test_score_mcap_on_a_file_is_refused(scenes, tiny_ckpt, tmp_path, capsys):
    (tmp_path / "afile").write_text("x")
    assert main(["score", "--no-progress", "--data", str(scenes), "--checkpoint", str(tiny_ckpt), "--out",
                 str(tmp_path / "out"), "--mcap", str(tmp_path / "afile")]) == 2
    assert "--mcap" in capsys.readouterr().err and not (tmp_path / "out").exists()


def test_score_mcap_skips_a_scene_whose_files_went_away_and_says_why(scenes, tiny_ckpt, tmp_path):
    data = tmp_path / "data"
    shutil.copytree(scenes, data)
    out, rec = tmp_path / "out", tmp_path / "rec"
    common = ["score", "--no-progress", "--data", str(data), "--checkpoint", str(tiny_ckpt), "--out", str(out),
              "--mcap", str(rec)]
    assert main([*common, "--mcap", str(tmp_path / "first")]) == 0  # scored, recorded elsewhere
    info = pickle.loads((data / "infos_val.pkl").read_bytes())["infos"]
    (data / info[1]["occ_path"]).unlink()  # scene-b's labels gone after scoring
    assert main(common) == 0
    idx = json.loads((out / "index-0-of-1.json").read_text())
    assert idx["recordings"]["written"] == 1 and list(idx["recordings"]["skipped"]) == ["full/scene-b.mcap"]
    assert sorted(p.name for p in (rec / "full").iterdir()) == ["scene-a.mcap"]  # no partial file left
