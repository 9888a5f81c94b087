import json

import pytest
import torch

from m2occ.model.errors import CheckpointError
from m2occ.model.inference import checkpoint
from m2occ.model.network.config import get_config, variant_config
from m2occ.model.network.m2occ import M2Occ


def test_roundtrip_keeps_weights_and_prototypes(tmp_path):
    cfg = variant_config(get_config("tiny"), "mmr_fmm_multi")
    model = M2Occ(cfg)
    model.fmm_volumes[0].prototypes.add_(1.5)
    meta = checkpoint.save(model, tmp_path / "m.safetensors", "mmr_fmm_multi", {"steps": 3})
    assert meta["steps"] == 3 and len(meta["sha256"]) == 64
    side = json.loads((tmp_path / "m.json").read_text())
    assert side["classes"][4] == "car" and side["variant"] == "mmr_fmm_multi"
    loaded = checkpoint.load(tmp_path / "m.safetensors", expect_config=cfg)
    assert checkpoint.state_equal(model, loaded.model)
    assert loaded.config == cfg and not loaded.model.training


def test_refuses_wrong_checksum(tmp_path):
    model = M2Occ(get_config("tiny"))
    path = tmp_path / "m.safetensors"
    meta = checkpoint.save(model, path, "mmr_fmm")
    data = bytearray(path.read_bytes())
    data[-10] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(CheckpointError, match=f"expected {meta['sha256']}"):
        checkpoint.load(path)


def test_refuses_missing_file_naming_it(tmp_path):
    model = M2Occ(get_config("tiny"))
    path = tmp_path / "m.safetensors"
    checkpoint.save(model, path, "mmr_fmm")
    path.unlink()
    with pytest.raises(CheckpointError, match="m.safetensors: weights file is missing"):
        checkpoint.load(path)
    (tmp_path / "m.json").unlink()
    with pytest.raises(CheckpointError, match="sidecar"):
        checkpoint.load(path)


def test_refuses_mismatched_config(tmp_path):
    model = M2Occ(get_config("tiny"))
    path = tmp_path / "m.safetensors"
    checkpoint.save(model, path, "mmr_fmm")
    with pytest.raises(CheckpointError, match="use_fmm"):
        checkpoint.load(path, expect_config=variant_config(get_config("tiny"), "mmr"))


def test_refuses_sidecar_that_lies_about_the_config(tmp_path):
    model = M2Occ(get_config("tiny"))
    path = tmp_path / "m.safetensors"
    checkpoint.save(model, path, "mmr_fmm")
    side = json.loads((tmp_path / "m.json").read_text())
    side["config"]["use_fmm"] = False
    (tmp_path / "m.json").write_text(json.dumps(side))
    with pytest.raises(CheckpointError, match="header"):
        checkpoint.load(path)


def test_never_unpickles(tmp_path):
    # A pickle renamed to .safetensors with a matching checksum must still be refused.
    path = tmp_path / "evil.safetensors"
    torch.save({"x": torch.zeros(1)}, path)
    side = {"sha256": checkpoint.sha256_file(path), "config": get_config("tiny").to_dict()}
    (tmp_path / "evil.json").write_text(json.dumps(side))
    with pytest.raises(CheckpointError, match="safetensors"):
        checkpoint.load(path)
