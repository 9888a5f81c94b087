"""Warm start (m2occ.model.training.warm_start, ``m2occ train --init``): what loads, what is new, what is refused."""

import json

import pytest
import torch

from m2occ.cli import main
from m2occ.model.data.provenance import recorded_path
from m2occ.model.errors import ConfigError
from m2occ.model.inference import checkpoint
from m2occ.model.network.config import get_config, variant_config
from m2occ.model.network.m2occ import M2Occ
from m2occ.model.network.rig import Rig
from m2occ.model.training.warm_start import fmm_class_means, load_matching, modules


def _model(config: str, variant: str, seed: int) -> M2Occ:
    torch.manual_seed(seed)
    return M2Occ(variant_config(get_config(config), variant))


def _inputs(cfg, seed=0):
    g = torch.Generator().manual_seed(seed)
    images = torch.randn(1, len(cfg.camera_names), 3, *cfg.image_size, generator=g)
    return images, Rig.nuscenes().lidar2img(cfg.image_size).unsqueeze(0)


@pytest.fixture
def tiny_baseline(tmp_path):
    path = tmp_path / "base.safetensors"
    checkpoint.save(_model("tiny", "baseline", 1).eval(), path, "baseline")
    return path


def test_baseline_into_mm2occ_loads_the_shared_network_and_starts_as_the_baseline(tiny_baseline):
    base = checkpoint.load(tiny_baseline).model
    model = _model("tiny", "mmr_fmm", 7)
    fresh_mmr = {k: v.clone() for k, v in model.state_dict().items() if k.startswith("mmr.")}
    report = load_matching(model, tiny_baseline)
    assert set(report.loaded) == set(base.state_dict())
    assert report.dropped == [] and report.config_differences == []
    assert set(modules(report.new)) == {"mmr", "fmm_volumes.0", "fmm_volumes.1"}
    assert report.fmm_prototypes == "zero"
    own = model.state_dict()
    assert all(torch.equal(own[k], v) for k, v in base.state_dict().items())
    assert all(torch.equal(own[k], v) for k, v in fresh_mmr.items())  # what the init lacks stays fresh
    # zero prototypes: FMM is the identity, so on full views the warm-started M²-Occ is the baseline
    images, l2i = _inputs(model.cfg)
    mask = torch.ones(1, 6, dtype=torch.bool)
    with torch.no_grad():
        assert torch.allclose(model.eval()(images, l2i, mask)["logits"], base(images, l2i, mask)["logits"],
                              atol=1e-5)
    summary = report.summary()
    assert summary["loaded"] == len(base.state_dict()) and summary["new_modules"] == modules(report.new)


def test_m2occ_into_baseline_drops_what_the_baseline_has_no_place_for(tmp_path):
    path = tmp_path / "m2occ.safetensors"
    checkpoint.save(_model("tiny", "mmr_fmm", 2).eval(), path, "mmr_fmm")
    report = load_matching(_model("tiny", "baseline", 3), path)
    assert report.new == [] and set(modules(report.dropped)) == {"mmr", "fmm_volumes.0", "fmm_volumes.1"}
    assert report.fmm_prototypes == ""


def test_another_config_is_refused_naming_a_tensor_and_loads_nothing(tmp_path):
    path = tmp_path / "small.safetensors"
    checkpoint.save(_model("small", "baseline", 0).eval(), path, "baseline")
    model = _model("tiny", "baseline", 5)
    before = {k: v.clone() for k, v in model.state_dict().items()}
    with pytest.raises(ConfigError) as err:
        load_matching(model, path)
    assert err.value.field == "--init" and "differ in shape" in str(err.value) and "tiny" in str(err.value)
    assert all(torch.equal(model.state_dict()[k], v) for k, v in before.items())


def test_class_means_set_each_memory_to_its_full_view_class_means(tiny_baseline):
    model = _model("tiny", "mmr_fmm", 4)
    load_matching(model, tiny_baseline)
    images, l2i = _inputs(model.cfg)
    labels = torch.randint(0, 17, (1, *model.cfg.grid_size))
    labels[0, :2] = 255
    assert fmm_class_means(model, [{"images": images, "lidar2img": l2i, "labels": labels}]) == 1
    for fmm, (sums, counts) in zip(model.fmm_volumes, model.fmm_class_sums(images, l2i, labels), strict=True):
        seen = counts > 0
        assert seen.sum() > 5
        protos = fmm.prototypes.view(-1, fmm.prototypes.shape[-1])
        assert torch.allclose(protos[seen], sums[seen] / counts[seen, None], atol=1e-5)
        assert torch.all(protos[~seen] == 0)


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory):
    d = tmp_path_factory.mktemp("synth")
    assert main(["synth", "--n", "2", "--split", "train", "--out", str(d), "--width", "128", "--height", "72",
                 "--workers", "1", "--no-progress"]) == 0
    return d


def test_train_init_records_what_it_loaded_and_a_config_clash_writes_nothing(tiny_data, tiny_baseline, tmp_path,
                                                                             capsys):
    run = tmp_path / "run"
    common = ["train", "--config", "tiny", "--data", str(tiny_data), "--batch-size", "1", "--warmup", "1",
              "--no-progress", "--variant", "mmr_fmm", "--recipe", "both", "--steps", "1"]
    assert main([*common, "--out", str(run), "--init", str(tiny_baseline), "--fmm-init", "class-means",
                 "--fmm-init-scenes", "2"]) == 0
    assert "init from" in capsys.readouterr().out
    rec = json.loads((run / "model.json").read_text())["training"]["init"]
    # named without the machine's folders (m2occ.model.data.provenance), and by its checksum
    assert rec["path"] == recorded_path(tiny_baseline) and rec["fmm_prototypes"] == "class-means (2 scenes)"
    assert not rec["path"].startswith("/")
    assert "mmr" in rec["new_modules"] and rec["dropped"] == 0
    assert json.loads((run / "init.json").read_text())["loaded"]
    # resumed to 2 steps: the record still says where the run started from
    assert main([*common[:-1], "2", "--out", str(run), "--init", str(tiny_baseline)]) == 0
    assert json.loads((run / "model.json").read_text())["training"]["init"] == rec

    small = tmp_path / "small.safetensors"
    checkpoint.save(_model("small", "baseline", 0).eval(), small, "baseline")
    bad = tmp_path / "bad"
    assert main([*common, "--out", str(bad), "--init", str(small)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--init" in err[0] and "differ in shape" in err[0]
    assert not bad.exists()
