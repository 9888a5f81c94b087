"""End to end on the tiny config: synth -> train (resumable) -> checkpoint -> eval -> render."""

import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch

from m2occ.cli import main
from m2occ.model.inference import checkpoint
from m2occ.model.network.config import CLASS_NAMES
from m2occ.model.network.m2occ import M2Occ

CAMS = ["CAM_FRONT", "CAM_FRONT_RIGHT", "CAM_FRONT_LEFT", "CAM_BACK", "CAM_BACK_LEFT", "CAM_BACK_RIGHT"]


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    d = tmp_path_factory.mktemp("synth")
    assert main(["synth", "--n", "3", "--split", "train", "--out", str(d), "--width", "128", "--height", "72",
                 "--workers", "1"]) == 0
    assert main(["synth", "--n", "2", "--split", "val", "--out", str(d), "--width", "128", "--height", "72",
                 "--workers", "1"]) == 0
    return d


@pytest.mark.slow
def test_train_resume_checkpoint_eval_render(dataset, tmp_path):
    run = tmp_path / "run"
    common = ["train", "--config", "tiny", "--data", str(dataset), "--out", str(run), "--batch-size", "1",
              "--warmup", "1", "--save-every", "1", "--no-progress", "--variant", "mmr_fmm", "--keep-every", "2"]
    assert main([*common, "--steps", "2"]) == 0
    first = checkpoint.load(run / "model.safetensors")
    # resume to 4 steps: continues from step 2, the CSV has one row per step
    assert main([*common, "--steps", "4"]) == 0
    rows = list(csv.DictReader(open(run / "losses.csv")))
    assert [int(r["step"]) for r in rows] == [1, 2, 3, 4]
    assert (run / "loss_curve.png").stat().st_size > 1000
    ck = checkpoint.load(run / "model.safetensors")
    assert ck.meta["training"]["steps"] == 4 and ck.variant == "mmr_fmm"
    assert not checkpoint.state_equal(first.model, ck.model)
    # --keep-every 2: the weights at steps 2 and 4 kept as checkpoints of their own, across the resume
    kept = sorted(p.name for p in (run / "snapshots").glob("*.safetensors"))
    assert kept == ["step-000002.safetensors", "step-000004.safetensors"]
    assert checkpoint.state_equal(checkpoint.load(run / "snapshots" / kept[0]).model, first.model)
    assert checkpoint.state_equal(checkpoint.load(run / "snapshots" / kept[1]).model, ck.model)
    # ... which scripts/mmr_regions.py follows over training
    regions = tmp_path / "regions"
    subprocess.run([sys.executable, str(Path(__file__).resolve().parents[2] / "scripts" / "mmr_regions.py"),
                    "--over-steps", str(run), "--data", str(dataset), "--scenes", "1", "--out", str(regions)],
                   check=True, capture_output=True)
    measured = json.loads((regions / "over_steps.json").read_text())["steps"]
    assert set(measured) == {"2", "4"}
    assert (regions / "over_steps.png").stat().st_size > 1000
    # a later call (the run carried to another machine without its early snapshots) keeps what was measured
    (run / "snapshots" / kept[0]).unlink()
    subprocess.run([sys.executable, str(Path(__file__).resolve().parents[2] / "scripts" / "mmr_regions.py"),
                    "--over-steps", str(run), "--data", str(dataset), "--scenes", "1", "--out", str(regions)],
                   check=True, capture_output=True)
    assert json.loads((regions / "over_steps.json").read_text())["steps"] == measured
    # a resume in another precision than the run trained in is refused (exit 2), nothing written
    state = (run / "state.json").read_text()
    assert json.loads(state)["amp"] == "off"
    assert main([*common, "--steps", "5", "--amp", "bf16"]) == 2
    assert (run / "state.json").read_text() == state and len(list(csv.DictReader(open(run / "losses.csv")))) == 4

    out = tmp_path / "eval"
    assert main(["eval", "--checkpoint", str(run / "model.safetensors"), "--data", str(dataset), "--protocol",
                 "paper", "--out", str(out), "--no-progress"]) == 0
    res = json.loads((out / "results.json").read_text())
    names = [s["name"] for s in res["settings"]]
    assert names == ["full", *[f"missing:{c}" for c in CAMS], *[f"dropout:{k}" for k in range(1, 6)], "dropout:6"]
    floor = next(s for s in res["settings"] if s["name"] == "dropout:6")  # no camera at all: the prior alone
    assert floor["missing"] == [] and floor["k"] == 6 and 0 <= floor["iou"] <= 100
    assert "dropout:6" in (out / "results.md").read_text() and "dropout:6" in (out / "results.csv").read_text()
    back = next(s for s in res["settings"] if s["name"] == "missing:CAM_BACK")
    assert back["missing"] == ["CAM_BACK"]
    assert set(back["per_class"]) == set(CLASS_NAMES[1:])
    assert 0 <= back["iou"] <= 100 and res["checkpoint"].endswith("model.safetensors")
    md = (out / "results.md").read_text()
    assert "| setting | IoU | mIoU | barrier |" in md and "missing:CAM_BACK" in md
    assert (out / "results.csv").read_text().startswith("setting,IoU,mIoU,barrier")
    assert (out / "iou_vs_missing.png").stat().st_size > 1000
    # --device: the CPU named explicitly gives the very numbers of the default (auto = CPU without CUDA)
    on_cpu = tmp_path / "eval-cpu"
    assert main(["eval", "--checkpoint", str(run / "model.safetensors"), "--data", str(dataset), "--protocol",
                 "paper", "--out", str(on_cpu), "--no-progress", "--device", "cpu"]) == 0
    assert json.loads((on_cpu / "results.json").read_text())["settings"] == res["settings"]
    if not torch.cuda.is_available():  # asked for a GPU that is not there: one line, exit 2
        assert main(["eval", "--checkpoint", str(run / "model.safetensors"), "--data", str(dataset), "--out",
                     str(tmp_path / "eval-cuda"), "--no-progress", "--device", "cuda"]) == 2

    png = tmp_path / "strip.png"
    assert main(["render", "--strip", "--data", str(dataset), "--index", "0", "--missing", "CAM_BACK",
                 "--checkpoints", str(run / "model.safetensors"), "--out", str(png)]) == 0
    assert png.stat().st_size > 1000


def test_eval_settings_are_deterministic_and_shared():
    from m2occ.model.evaluation.evaluate import Setting, setting_mask, settings_for

    s = settings_for("dropout", CAMS)
    assert [x.name for x in s] == ["full", *[f"dropout:{k}" for k in range(1, 6)], "dropout:6"]
    m1 = setting_mask(Setting.dropout(3), CAMS, 7)
    m2 = setting_mask(Setting.dropout(3), CAMS, 7)
    assert torch.equal(m1, m2) and int((~m1).sum()) == 3
    assert not torch.equal(m1, setting_mask(Setting.dropout(3), CAMS, 8))


def test_feature_reuse_equals_separate_runs():
    from m2occ.model.evaluation.evaluate import predict_settings
    from m2occ.model.network.config import get_config
    from m2occ.model.network.m2occ import M2Occ
    from m2occ.model.network.rig import Rig

    cfg = get_config("tiny")
    model = M2Occ(cfg).eval()
    images = torch.randn(6, 3, *cfg.image_size)
    l2i = Rig.nuscenes().lidar2img(cfg.image_size)
    masks = [torch.tensor([True] * 6), torch.tensor([True, True, True, False, True, True]),
             torch.tensor([False, True, False, True, True, False])]
    shared = predict_settings(model, images, l2i, masks)
    for m, p in zip(masks, shared, strict=True):
        with torch.no_grad():
            alone = model(images[None], l2i[None], m[None])["logits"][0].argmax(0).to(torch.uint8)
        assert torch.equal(alone, p)


@pytest.mark.slow
@pytest.mark.skipif(not os.environ.get("M2OCC_TEST_COMPILE"),
                    reason="inductor compiles the tiny model's training for ~3 minutes cold on 2 cores; set "
                    "M2OCC_TEST_COMPILE=1 to run it (the static slots it trains on are tested in test_network.py)")
def test_compiled_training_is_the_eager_training(dataset, tmp_path):
    """``--compile`` (inductor, the lifting on static slots) trains what eager trains, up to float rounding: the
    same losses step by step and the same weights after, and its record says it was compiled."""
    runs = {}
    for which in ("eager", "compile"):
        run = tmp_path / which
        assert main(["train", "--config", "tiny", "--data", str(dataset), "--out", str(run), "--batch-size", "2",
                     "--warmup", "1", "--steps", "2", "--no-progress", "--variant", "mmr_fmm", "--recipe", "both",
                     "--threads", "2", *(["--compile"] if which == "compile" else [])]) == 0
        runs[which] = ([float(r["loss"]) for r in csv.DictReader(open(run / "losses.csv"))],
                       checkpoint.load(run / "model.safetensors"))
    (eager_loss, eager), (comp_loss, comp) = runs["eager"], runs["compile"]
    assert len(comp_loss) == 2
    assert comp_loss == pytest.approx(eager_loss, rel=1e-4)
    assert comp.meta["training"]["compile"] is True and eager.meta["training"]["compile"] is False
    a, b = eager.model.state_dict(), comp.model.state_dict()
    assert a.keys() == b.keys()  # compiled in place: the checkpoint has an eager run's names
    # What the two steps changed, compared over all weights at once: AdamW moves a weight by about lr a step
    # whatever the size of its gradient, so the gradients that round to the other side of zero (a few per cent
    # of them here) move their weights the other way; elementwise bounds would be either loose or flaky.
    torch.manual_seed(0)  # the runs' init (seed 0)
    init = M2Occ(eager.model.cfg).state_dict()
    floats = [n for n, _ in eager.model.named_parameters()]  # the buffers (FMM's prototypes) move by EMA, not lr
    de = torch.cat([(a[n] - init[n]).flatten() for n in floats])
    dc = torch.cat([(b[n] - init[n]).flatten() for n in floats])
    assert 0 < float(de.abs().max()) < 10 * 2e-4  # two AdamW steps at lr 2e-4 from that init
    assert float((dc - de).norm() / de.norm()) < 0.05  # 1e-3 measured


@pytest.mark.slow
def test_sigterm_saves_the_finished_steps_and_the_run_resumes_from_them(dataset, tmp_path):
    """A pre-empted run (SIGTERM) finishes its step, saves resumably and exits 0; the rerun continues there."""
    run = tmp_path / "run"
    common = [sys.executable, "-m", "m2occ.cli", "train", "--config", "tiny", "--data", str(dataset), "--out",
              str(run), "--batch-size", "1", "--warmup", "1", "--save-every", "100000", "--no-progress",
              "--variant", "mmr_fmm", "--threads", "1"]
    proc = subprocess.Popen([*common, "--steps", "100000"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.monotonic() + 300
        while not ((run / "losses.csv").is_file() and len((run / "losses.csv").read_text().splitlines()) > 2):
            assert proc.poll() is None and time.monotonic() < deadline, "training did not start"
            time.sleep(0.2)  # polling a file the run writes: no event to wait on across processes
        proc.send_signal(15)
        out, _ = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 0, out
    assert "SIGTERM: stopping at step" in out
    step = json.loads((run / "state.json").read_text())["step"]
    rows = list(csv.DictReader(open(run / "losses.csv")))
    assert step >= 2 and len(rows) == step  # every finished step was saved: the save every 100000 never came
    assert checkpoint.load(run / "model.safetensors").meta["training"]["stopped_early"] is True
    assert main(["train", "--config", "tiny", "--data", str(dataset), "--out", str(run), "--batch-size", "1",
                 "--warmup", "1", "--no-progress", "--variant", "mmr_fmm", "--steps", str(step + 1)]) == 0
    rows = list(csv.DictReader(open(run / "losses.csv")))
    assert [int(r["step"]) for r in rows] == list(range(1, step + 2))
