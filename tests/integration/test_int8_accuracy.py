"""``m2occ export --int8`` (NNCF, checked before it writes) and ``m2occ accuracy`` (the record auto reads).

The commands run as a user runs them, in their own process (NNCF and OpenVINO's thread pools are kept out of
the test process, which has run gRPC, Zenoh and torch.distributed by then).
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import torch

from m2occ.cli import main
from m2occ.model.inference import checkpoint
from m2occ.model.inference.checkpoint import accuracy_path, int8_for, int8_graphs, int8_path, load_accuracy
from m2occ.model.network.config import get_config, variant_config
from m2occ.model.network.m2occ import M2Occ


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("int8")
    for split, n in (("train", 2), ("val", 2)):
        assert main(["synth", "--n", str(n), "--split", split, "--out", str(d / "data"), "--width", "128",
                     "--height", "72", "--workers", "1", "--no-progress"]) == 0
    torch.manual_seed(0)
    ck = d / "tiny.safetensors"
    checkpoint.save(M2Occ(variant_config(get_config("tiny"), "mmr_fmm")).eval(), ck, "mmr_fmm")
    return ck, d / "data"


def m2occ(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "m2occ.cli", *args], capture_output=True, text=True, timeout=600)


def test_int8_export_refuses_past_its_bound_and_writes_beside_the_checkpoint(tiny):
    ck, data = tiny
    common = ["export", "--int8", "--checkpoint", str(ck), "--calibration-data", str(data), "--calibration-limit",
              "1", "--check-limit", "1"]
    bad = m2occ(*common, "--max-delta", "-1")  # no graph can pass: refused, nothing written
    assert bad.returncode == 2 and "nothing written" in bad.stderr and not int8_path(ck).exists()
    ok = m2occ(*common, "--max-delta", "100")  # untrained weights: near-tied logits, the bound is not the point
    assert ok.returncode == 0, ok.stderr[-2000:]
    assert "check on 1 scenes x 3 view masks" in ok.stdout
    record = int8_path(ck)
    graphs = int8_graphs(record)
    assert record.name == "tiny.int8.json" and list(graphs) == ["backbone", "mmr", "decoder"]
    for xml in graphs.values():  # one IR per stage the runtimes serve, beside the record that names them
        assert xml.is_file() and xml.with_suffix(".bin").stat().st_size > 10_000
    sha = checkpoint.load(ck).sha256
    meta = json.loads(record.read_text())
    assert int8_for(ck, sha) == record and meta["weights_sha256"] == sha
    assert meta["graphs"] == {s: p.name for s, p in graphs.items()}
    assert meta["calibration"]["view_masks"] == 3  # the all-missing mask has no staged run (eager serves it)
    assert int8_for(ck, "f" * 64) is None  # graphs of other weights are never run
    decoder_bin = graphs["decoder"].with_suffix(".bin")
    kept = decoder_bin.read_bytes()
    decoder_bin.write_bytes(kept[:-1] + bytes([kept[-1] ^ 1]))  # one changed byte: not the graph it checked
    assert int8_for(ck, sha) is None
    decoder_bin.write_bytes(kept)
    assert int8_for(ck, sha) == record
    assert m2occ("export", "--int8", "--checkpoint", str(ck), "--out", "x.onnx", "--calibration-data",
                 str(data)).returncode == 2  # the int8 graphs are named by their record, NAME.int8.json


def test_onnx_export_is_checked_against_eager_and_writes_nothing_below_the_bound(tiny, tmp_path):
    ck, data = tiny
    out = tmp_path / "m.onnx"
    common = ["export", "--checkpoint", str(ck), "--out", str(out), "--check-data", str(data), "--check-limit", "1"]
    bad = m2occ(*common, "--min-agreement", "1.01")  # no graph can agree on more than every voxel
    assert bad.returncode == 2 and bad.stderr.startswith("m2occ export: --min-agreement:") and not out.exists()
    assert list(tmp_path.iterdir()) == []  # nothing staged left behind either
    ok = m2occ(*common)
    assert ok.returncode == 0, ok.stderr[-2000:]
    assert "% of voxels equal to eager on 1 scenes" in ok.stdout and out.stat().st_size > 10_000


def test_accuracy_record_holds_each_candidate_and_the_int8_graph_it_measured(tiny):
    ck, data = tiny
    if not int8_path(ck).is_file():
        assert m2occ("export", "--int8", "--checkpoint", str(ck), "--calibration-data", str(data),
                     "--calibration-limit", "1", "--check-limit", "1", "--max-delta", "100").returncode == 0
    run = m2occ("accuracy", "--checkpoint", str(ck), "--data", str(data), "--scenes", "2", "--candidates",
                "openvino/fp32,openvino/int8", "--no-progress")
    assert run.returncode == 0, run.stderr[-2000:]
    rec = json.loads(accuracy_path(ck).read_text())
    assert rec["sha256"] == checkpoint.load(ck).sha256 and rec["scenes"] == 2 and rec["settings"] == 13
    assert set(rec["rows"]) == {"eager/fp32", "openvino/fp32", "openvino/int8"}
    assert rec["rows"]["eager/fp32"]["max_abs_diou"] == 0 and rec["rows"]["eager/fp32"]["agreement"] == 1
    assert rec["rows"]["openvino/fp32"]["max_abs_diou"] < 0.05 and rec["rows"]["openvino/int8"]["int8_sha256"]
    # a second run with another candidate adds its row to the same record
    assert m2occ("accuracy", "--checkpoint", str(ck), "--data", str(data), "--scenes", "2", "--candidates",
                 "onnxruntime/fp32", "--no-progress").returncode == 0
    assert "openvino/int8" in load_accuracy(ck, rec["sha256"])["rows"]
    refused = m2occ("accuracy", "--checkpoint", str(ck), "--data", str(data), "--candidates", "onnxruntime/int8")
    assert refused.returncode == 2 and "--candidates" in refused.stderr
    # 2 scenes are fewer than auto accepts: it serves the reference, and says how it decided; int8 asked, int8 runs
    code = ("import json, sys; from m2occ.model.predictor import Predictor; "
            "p = Predictor.load(sys.argv[1], runtime='auto', precision='auto', threads=2); "
            "q = Predictor.load(sys.argv[1], runtime='openvino', precision='int8', threads=2); "
            "print(json.dumps([p.info()['runtime'], p.info()['precision'], p.info()['runtime_choice'], "
            "q.info()['runtime'], q.info()['precision'], q.info()['runtime_choice']]))")
    out = subprocess.run([sys.executable, "-c", code, str(ck)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    rt, prec, choice, qrt, qprec, qchoice = json.loads(out.stdout.strip().splitlines()[-1])
    assert (rt, prec) == ("eager", "fp32") and choice["asked"] == "auto/auto"
    assert (qrt, qprec) == ("openvino", "int8") and qchoice["how"] == "asked"
