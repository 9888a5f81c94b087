"""``m2occ.viz.foxglove``: a frame's messages read back by the stock readers (Python ``mcap``, node ``@mcap/core``) equal
what went in; recordings are whole files only; the layout names only topics a recording holds."""

from __future__ import annotations

import base64
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from m2occ.model.network.rig import Rig
from m2occ.proto.errors import UsageError
from m2occ.proto.vocab import CLASS_COLORS, NUSCENES_CAMERAS
from m2occ.viz.foxglove import (
    GRID_TOPIC,
    GROUND_TRUTH_TOPIC,
    TF_TOPIC,
    TMP_MARK,
    VIEWS_TOPIC,
    CameraFrame,
    OccupancyFrame,
    Recording,
    calibration_topic,
    grid_arrays,
    grid_message,
    image_topic,
    read_recording,
)

ROOT = Path(__file__).resolve().parents[2]
NODE = ROOT / "tests" / "node"
SAMPLE = ROOT.parent / "shared" / "data" / "nuscenes-sample" / "scene-0916_b5989651_mini-val"


def _frame(ts: int = 1_538_984_233_547_259_000, dropped: str = "CAM_BACK") -> OccupancyFrame:
    rng = np.random.default_rng(ts % 1000)
    labels = rng.integers(0, 17, (20, 24, 4), dtype=np.uint8)
    labels[0, 0, 0] = 0
    gt = labels.copy()
    gt[1, 1, 1] = 255
    conf = rng.integers(0, 256, labels.shape, dtype=np.uint8)
    cams = []
    for cam in Rig.nuscenes().cameras:
        image = None if cam.name == dropped else (SAMPLE / "samples" / cam.name).iterdir().__next__().read_bytes()
        status = "reconstructed" if cam.name == dropped else "present"
        cams.append(CameraFrame(cam.name, status, image, cam.width, cam.height, cam.intrinsics, cam.sensor2lidar))
    return OccupancyFrame(ts, labels, [-40.0, -40.0, -1.0, 40.0, 40.0, 5.4], [4.0, 10 / 3, 1.6], cams, conf, gt,
                          frame_id="tok", vehicle_id="veh-1", request_id="rid", model="m")


@pytest.fixture(scope="module")
def recording(tmp_path_factory) -> tuple[Path, list[OccupancyFrame]]:
    path = tmp_path_factory.mktemp("rec") / "two.mcap"
    frames = [_frame(), _frame(ts=1_538_984_234_047_259_000, dropped="CAM_FRONT")]
    with Recording(path) as rec:
        for f in frames:
            rec.write(f)
    return path, frames


def test_the_stock_reader_gets_back_the_grid_calibration_and_statuses(recording):
    path, frames = recording
    msgs = list(read_recording(path))
    for frame in frames:
        mine = [m for m in msgs if m.log_time_ns == frame.timestamp_ns]
        by = {m.topic: m.message for m in mine}
        grid = grid_arrays(by[GRID_TOPIC])
        assert np.array_equal(grid["label"], frame.labels) and np.array_equal(grid["confidence"], frame.confidence)
        assert np.array_equal(grid_arrays(by[GROUND_TRUTH_TOPIC])["label"], frame.ground_truth)
        g = by[GRID_TOPIC]
        assert (g.frame_id, g.pose.position.x, g.cell_size.y) == ("lidar", -40.0, pytest.approx(10 / 3))
        assert g.timestamp.seconds * 10**9 + g.timestamp.nanos == frame.timestamp_ns
        assert [(v["name"], v["status"]) for v in by[VIEWS_TOPIC]["views"]] == [(c.name, c.status) for c in frame.cameras]
        tf = {t.child_frame_id: t for t in by[TF_TOPIC].transforms}
        for c in frame.cameras:
            cal = by[calibration_topic(c.name)]
            assert np.allclose(np.array(cal.K).reshape(3, 3), c.intrinsics) and (cal.width, cal.height) == (c.width, c.height)
            t = tf[c.name]
            q = np.array([t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z])
            assert np.allclose([t.translation.x, t.translation.y, t.translation.z], c.sensor2lidar[:3, 3])
            assert np.allclose(_rotation(q), c.sensor2lidar[:3, :3], atol=1e-6)  # the rig is orthonormal to ~1e-8
            if c.image is None:
                assert image_topic(c.name) not in by  # a missing camera sends no image; its status says so
            else:
                assert by[image_topic(c.name)].data == c.image and by[image_topic(c.name)].format == "jpeg"


def _rotation(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_class_colours_free_voxels_transparent_and_confidence_colouring():
    f = _frame()
    cells = grid_arrays(_decoded(grid_message(f.labels, f.pc_range, f.voxel_size, 0, f.confidence)))
    occupied = (f.labels > 0) & (f.labels < 17)
    assert (cells["alpha"][~occupied] == 0).all() and (cells["alpha"][occupied] == 255).all()
    k = np.argwhere(f.labels == 4)[0]
    assert tuple(int(cells[c][tuple(k)]) for c in ("red", "green", "blue")) == CLASS_COLORS[4]
    by_conf = grid_arrays(_decoded(grid_message(f.labels, f.pc_range, f.voxel_size, 0, f.confidence, "confidence")))
    sure = occupied & (f.confidence == 255)
    assert (by_conf["green"][sure] == 255).all() and (by_conf["red"][sure] == 0).all()
    with pytest.raises(ValueError, match="needs the confidence"):
        grid_message(f.labels, f.pc_range, f.voxel_size, 0, None, "confidence")
    with pytest.raises(ValueError, match="uint8"):
        grid_message(f.labels.astype(np.int32), f.pc_range, f.voxel_size, 0)


def _decoded(msg):
    from mcap.records import Schema
    from mcap_protobuf.decoder import DecoderFactory

    s = type(msg).get_schema()
    schema = Schema(id=1, name=s.name, encoding=s.encoding, data=bytes(s.data))
    return DecoderFactory().decoder_for("protobuf", schema)(msg.encode())


def test_a_recording_is_whole_or_absent(tmp_path):
    target = tmp_path / "x.mcap"
    with pytest.raises(RuntimeError, match="killed"), Recording(target) as rec:
        rec.write(_frame())
        raise RuntimeError("killed mid-recording")
    assert list(tmp_path.iterdir()) == []  # neither the file nor its partial
    rec = Recording(target)
    rec.write(_frame())
    partial = [p.name for p in tmp_path.iterdir()]
    assert partial == [f"x.mcap{TMP_MARK}{rec.tmp.name.rsplit('-', 1)[1]}"] and not target.exists()
    rec.close()
    assert [p.name for p in tmp_path.iterdir()] == ["x.mcap"] and len(list(read_recording(target))) > 10


@pytest.mark.parametrize("where, why", [("folder", "is a folder"), ("nowhere/x.mcap", "no folder"),
                                        ("file/x.mcap", "no folder")])
def test_bad_targets_are_refused_by_name(tmp_path, where, why):
    (tmp_path / "folder").mkdir()
    (tmp_path / "file").write_text("a file, not a folder")
    with pytest.raises(UsageError, match=why) as exc:
        Recording(tmp_path / where, "--mcap")
    assert exc.value.field == "--mcap"


def test_the_layout_is_generated_and_names_only_recorded_topics(recording):
    done = subprocess.run([sys.executable, str(ROOT / "deploy" / "foxglove" / "layout.py"), "--check"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout
    layout = json.loads((ROOT / "deploy" / "foxglove" / "layout.json").read_text())
    named = set()
    for cfg in layout["configById"].values():
        named |= {v for v in (cfg.get("imageMode") or {}).values() if isinstance(v, str)}
        named |= set(cfg.get("topics", {}))
        if "topicPath" in cfg:
            named.add(cfg["topicPath"].split(".")[0])
    recorded = {m.topic for m in read_recording(recording[0])}
    assert named and named <= recorded, named - recorded
    leaves = []

    def walk(node):
        if isinstance(node, str):
            leaves.append(node)
        else:
            walk(node["first"])
            walk(node["second"])

    walk(layout["layout"])
    assert sorted(leaves) == sorted(layout["configById"])  # every panel placed, once
    assert {k.split("!")[1] for k in layout["configById"] if k.startswith("Image!")} == set(NUSCENES_CAMERAS)


@pytest.mark.skipif(shutil.which("node") is None or not (NODE / "node_modules" / "@mcap" / "core").is_dir(),
                    reason="node or tests/node/node_modules (scripts/setup.sh: npm ci) not installed")
def test_node_stock_reader_decodes_every_channel(recording):
    path, frames = recording
    done = subprocess.run(["node", str(NODE / "read_mcap.cjs"), str(path)], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    lines = [json.loads(x) for x in done.stdout.splitlines()]
    assert len(lines) == len(list(read_recording(path)))
    f = frames[0]
    first = {x["topic"]: x["message"] for x in lines if int(x["logTime"]) == f.timestamp_ns}
    grid = first[GRID_TOPIC]
    label = np.frombuffer(base64.b64decode(grid["fields"]["label"]), np.uint8)
    assert np.array_equal(label.reshape(f.labels.shape[::-1]).transpose(2, 1, 0), f.labels)
    assert [(v["name"], v["status"]) for v in first[VIEWS_TOPIC]["views"]] == [(c.name, c.status) for c in f.cameras]
    cam = f.cameras[1]
    assert np.allclose(first[calibration_topic(cam.name)]["K"], cam.intrinsics.reshape(-1))
    assert base64.b64decode(first[image_topic(cam.name)]["data"]) == cam.image


@pytest.mark.parametrize("value, ok", [("127.0.0.1:8765", True), ("[::1]:0", True), ("", True), ("8765", False),
                                       ("localhost:", False), ("127.0.0.1:99999", False)])
def test_the_serve_flag_takes_host_port(value, ok):
    from pydantic import ValidationError

    from m2occ.service.settings import Settings

    if ok:
        assert Settings(foxglove=value).foxglove == value
    else:
        with pytest.raises(ValidationError, match="HOST:PORT"):
            Settings(foxglove=value)
