"""``m2occ export --int8`` (NNCF, checked before it writes) and ``m2occ accuracy`` (the record auto reads)."""

from __future__ import annotations

import json

import pytest
import torch
from m2occ.cli import main

from model import checkpoint
from model.autoselect import accuracy_path, int8_for, int8_path, load_accuracy
from model.config import get_config, variant_config
from model.network import M2Occ
from model.predictor import Predictor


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


def test_int8_export_refuses_past_its_bound_and_writes_beside_the_checkpoint(tiny, capsys):
    ck, data = tiny
    common = ["export", "--int8", "--checkpoint", str(ck), "--calibration-data", str(data), "--calibration-limit",
              "1", "--check-limit", "1"]
    assert main([*common, "--max-delta", "-1"]) == 2  # no graph can pass: refused, nothing written
    assert "nothing written" in capsys.readouterr().err and not int8_path(ck).exists()
    assert main([*common, "--max-delta", "100"]) == 0  # untrained weights: near-tied logits, the bound is not the point
    out = capsys.readouterr().out
    assert "check on 1 scenes x 4 view masks" in out
    ir = int8_path(ck)
    assert ir.is_file() and ir.with_suffix(".bin").stat().st_size > 10_000
    sha = checkpoint.load(ck).sha256
    assert int8_for(ck, sha) == ir and json.loads(ir.with_suffix(".json").read_text())["weights_sha256"] == sha
    assert int8_for(ck, "f" * 64) is None  # a graph of other weights is never run
    assert main(["export", "--int8", "--checkpoint", str(ck), "--out", "x.onnx", "--calibration-data",
                 str(data)]) == 2  # an IR is an .xml


def test_accuracy_record_holds_each_candidate_and_the_int8_graph_it_measured(tiny):
    ck, data = tiny
    if not int8_path(ck).is_file():
        assert main(["export", "--int8", "--checkpoint", str(ck), "--calibration-data", str(data),
                     "--calibration-limit", "1", "--check-limit", "1", "--max-delta", "100"]) == 0
    assert main(["accuracy", "--checkpoint", str(ck), "--data", str(data), "--scenes", "2", "--candidates",
                 "openvino/fp32,openvino/int8", "--no-progress"]) == 0
    rec = json.loads(accuracy_path(ck).read_text())
    assert rec["sha256"] == checkpoint.load(ck).sha256 and rec["scenes"] == 2 and rec["settings"] == 13
    assert set(rec["rows"]) == {"eager/fp32", "openvino/fp32", "openvino/int8"}
    assert rec["rows"]["eager/fp32"]["max_abs_diou"] == 0 and rec["rows"]["eager/fp32"]["agreement"] == 1
    assert rec["rows"]["openvino/fp32"]["max_abs_diou"] < 0.05 and rec["rows"]["openvino/int8"]["int8_sha256"]
    # a second run with another candidate adds its row to the same record
    assert main(["accuracy", "--checkpoint", str(ck), "--data", str(data), "--scenes", "2", "--candidates",
                 "onnxruntime/fp32", "--no-progress"]) == 0
    assert "openvino/int8" in load_accuracy(ck, rec["sha256"])["rows"]
    assert main(["accuracy", "--checkpoint", str(ck), "--data", str(data), "--candidates", "onnxruntime/int8"]) == 2
    # 2 scenes are fewer than auto accepts: it serves the reference, and says how it decided
    p = Predictor.load(ck, runtime="auto", precision="auto", threads=2)
    assert (p.runtime.name, p.runtime.precision) == ("eager", "fp32")
    assert p.info()["runtime_choice"]["asked"] == "auto/auto"
    q = Predictor.load(ck, runtime="openvino", precision="int8", threads=2)
    assert (q.runtime.name, q.runtime.precision) == ("openvino", "int8") and q.info()["runtime_choice"]["how"] == "asked"
