"""``auto`` chooses by measurement within the accuracy record (m2occ.model.inference.autoselect), and caches its choice."""

from __future__ import annotations

import pytest
import torch

from m2occ.model.inference import autoselect
from m2occ.model.inference.autoselect import (
    EAGER_BOUND,
    MIN_FRAMES,
    MIN_SCENES,
    OUT_OF_RACE,
    TRAFFIC_MIX,
    choose,
    make_runtime,
    time_interleaved,
    timing_markdown,
    warmup_frames,
    weighted_ms,
    within_bound,
)
from m2occ.model.inference.stages import stages_of
from m2occ.model.network.config import get_config, variant_config
from m2occ.model.network.m2occ import M2Occ

SHA = "0" * 64


def _model() -> M2Occ:
    torch.manual_seed(0)
    return M2Occ(variant_config(get_config("tiny"), "mmr_fmm")).eval()


def _record(scenes: int, rows: dict[str, float]) -> dict:
    return {"sha256": SHA, "scenes": scenes,
            "rows": {k: {"max_abs_diou": d, "max_abs_dmiou": d, "agreement": 0.99} for k, d in rows.items()}}


def test_within_bound_needs_enough_scenes_and_both_deltas():
    rec = _record(MIN_SCENES, {"openvino/fp32": 0.0, "openvino/bf16": 0.2, "eager/bf16": 0.21})
    assert within_bound(rec, "openvino", "fp32") and within_bound(rec, "openvino", "bf16")
    assert not within_bound(rec, "eager", "bf16") and not within_bound(rec, "onnxruntime", "fp32")
    assert not within_bound(_record(MIN_SCENES - 1, {"openvino/fp32": 0.0}), "openvino", "fp32")
    assert within_bound(None, "eager", "fp32")  # the reference needs no record
    rec["rows"]["openvino/int8"] = {"max_abs_diou": 0.1, "max_abs_dmiou": 0.1, "int8_sha256": "a"}
    assert within_bound(rec, "openvino", "int8", int8_sha="a") and not within_bound(rec, "openvino", "int8", "b")


def test_a_record_without_labels_qualifies_what_scores_within_eager_bound_of_eagers_own_grids():
    def rec(frames: int, **rows: float) -> dict:
        return {"sha256": SHA, "against": "eager/fp32", "frames": frames, "scenes": 0,
                "rows": {k.replace("_", "/"): {"min_iou": v, "min_miou": v, "agreement": 0.999} for k, v in rows.items()}}

    ok, edge, out = 100.0, 100 - EAGER_BOUND, 100 - EAGER_BOUND - 0.01
    r = rec(MIN_FRAMES, openvino_fp32=ok, openvino_bf16=edge, onnxruntime_fp32=out)
    assert within_bound(r, "openvino", "fp32") and within_bound(r, "openvino", "bf16")
    assert not within_bound(r, "onnxruntime", "fp32") and not within_bound(r, "eager", "bf16")
    assert not within_bound(rec(MIN_FRAMES - 1, openvino_fp32=ok), "openvino", "fp32")
    r["rows"]["openvino/fp32"]["min_miou"] = out  # both IoU and mIoU must keep the bound
    assert not within_bound(r, "openvino", "fp32")
    r["rows"]["openvino/int8"] = {"min_iou": ok, "min_miou": ok, "int8_sha256": "a"}
    assert within_bound(r, "openvino", "int8", int8_sha="a") and not within_bound(r, "openvino", "int8", "b")


def test_without_a_record_auto_serves_the_reference(tmp_path):
    rt, sel = choose(_model(), "cpu", "auto", "auto", 2, None, None, tmp_path, SHA)
    assert (rt.name, rt.precision) == ("eager", "fp32") and sel.how == "only candidate"


def test_auto_times_the_candidates_within_the_bound_serves_the_fastest_and_caches_it(tmp_path):
    model = _model()
    rec = _record(MIN_SCENES, {"openvino/fp32": 0.0, "onnxruntime/fp32": 0.5})  # ORT out of the bound
    rt, sel = choose(model, "cpu", "auto", "auto", 2, None, rec, tmp_path, SHA)
    timed = {(r["runtime"], r["precision"]): r["ms"] for r in sel.table}
    assert sel.how == "measured" and set(timed) == {("eager", "fp32"), ("openvino", "fp32")}
    assert (rt.name, rt.precision) == min(timed, key=timed.get)
    for row in sel.table:  # each number of missing views timed, and the cost is their traffic-weighted mean
        by_k = row["ms_by_missing"]
        assert list(by_k) == [str(k) for k, _ in TRAFFIC_MIX] and all(v > 0 for v in by_k.values())
        assert row["ms"] == pytest.approx(weighted_ms(list(by_k.values())), abs=0.2)
    graphs = sorted(p.stem for p in (tmp_path / "graphs").glob("*/*.onnx"))  # every stage, exported once
    assert list((tmp_path / "auto").glob("*.json")) and graphs == sorted(stages_of(model))
    again, again_sel = choose(model, "cpu", "auto", "auto", 2, None, rec, tmp_path, SHA)
    assert again_sel.how == "cached" and (again.name, again.precision) == (rt.name, rt.precision)
    assert again_sel.table == sel.table
    # another question (a named runtime) is another cache entry: openvino's own precisions only
    named, _ = choose(model, "cpu", "openvino", "auto", 2, None, rec, tmp_path, SHA)
    assert named.name == "openvino" and named.precision == "fp32"


def test_the_warmup_frames_miss_the_views_of_the_traffic_mix_and_its_weights_average():
    frames = warmup_frames(_model())
    names = list(_model().cfg.camera_names)
    assert [int((~mask).sum()) for _, _, mask in frames] == [k for k, _ in TRAFFIC_MIX]
    assert [names[i] for i in (~frames[1][2][0]).nonzero().flatten().tolist()] == ["CAM_BACK"]
    assert weighted_ms([100.0] * len(TRAFFIC_MIX)) == pytest.approx(100.0)
    assert weighted_ms([100.0] + [0.0] * (len(TRAFFIC_MIX) - 1)) == pytest.approx(100 * TRAFFIC_MIX[0][1])


def test_the_timing_table_gives_each_full_frame_against_eagers_and_marks_the_choice():
    by_k = {str(k): 0.0 for k, _ in TRAFFIC_MIX}
    table = [{"runtime": "eager", "precision": "fp32", "ms": 70_000.0, "ms_by_missing": {**by_k, "0": 90_000.0}},
             {"runtime": "onnxruntime", "precision": "fp32", "ms": 20_000.0,
              "ms_by_missing": {**by_k, "0": 30_000.0}}]
    rows = timing_markdown(table, ("onnxruntime", "fp32")).splitlines()
    assert len(rows) == 4 and rows[2].endswith("| 1.00x |")
    assert "**onnxruntime/fp32** (chosen)" in rows[3] and rows[3].endswith("| **3.00x** |")
    assert "**" not in rows[2]


def test_stage_graphs_exported_ahead_of_time_are_read_instead_of_exported(tmp_path):
    from m2occ.cli import main
    from m2occ.model.inference import checkpoint
    from m2occ.model.inference.autoselect import graphs_key

    model = _model()
    ck = tmp_path / "tiny.safetensors"
    checkpoint.save(model, ck, "mmr_fmm")
    sha = checkpoint.load(ck).sha256
    assert main(["export", "--stages", "--checkpoint", str(ck)]) == 0  # beside the checkpoint, as the image does
    prebuilt = checkpoint.graphs_dir(ck)
    files = sorted(p.name for p in (prebuilt / graphs_key(sha)).iterdir())
    assert files == ["backbone.onnx", "decoder.onnx", "mmr.onnx"]
    (prebuilt / graphs_key(sha)).chmod(0o555)  # read-only, as in the image
    rec = _record(MIN_SCENES, {"openvino/fp32": 0.0})
    rt, _ = choose(model, "cpu", "openvino", "fp32", 2, None, rec, tmp_path / "cache", sha, prebuilt)
    assert rt.graphs["decoder"].parent == prebuilt / graphs_key(sha)
    assert not list((tmp_path / "cache").glob("graphs/*/*.onnx"))  # nothing exported again
    other, _ = choose(model, "cpu", "openvino", "fp32", 2, None, rec, tmp_path / "cache", "1" * 64, prebuilt)
    assert other.graphs["decoder"].parent == tmp_path / "cache" / "graphs" / graphs_key("1" * 64)  # another key
    # asked by name (no timing), the same graphs: from the prebuilt folder, or exported once into the cache
    named, sel = make_runtime(model, "cpu", "onnxruntime", "fp32", 2, cache_dir=tmp_path / "cache", sha256=sha,
                              prebuilt=prebuilt)
    assert sel.how == "asked" and named.graphs["backbone"].parent == prebuilt / graphs_key(sha)
    again, _ = make_runtime(model, "cpu", "openvino", "fp32", 2, cache_dir=tmp_path / "cache", sha256="1" * 64)
    assert again.graphs["backbone"].parent == tmp_path / "cache" / "graphs" / graphs_key("1" * 64)


def test_a_candidate_far_behind_after_a_round_is_not_timed_again(monkeypatch):
    clock = [0.0]  # a fake clock the fake runtimes advance: the ranking logic, not this machine's speed
    monkeypatch.setattr(autoselect.time, "perf_counter", lambda: clock[0])

    class Fake:
        def __init__(self, ms: float) -> None:
            self.ms, self.calls = ms, 0

        def run(self, images, l2i, mask, confidence):
            self.calls += 1
            clock[0] += self.ms / 1e3 * (1 + 0.5 * int((~mask).sum()) / 6)  # fewer views, cheaper

    frames = warmup_frames(_model())
    near, best, far = Fake(105.0), Fake(100.0), Fake(100.0 * OUT_OF_RACE * 1.1)
    ms = time_interleaved([near, best, far], frames, rounds=2)
    per_turn = 1 + len(frames)  # an untimed frame, then each frame timed
    assert best.calls == near.calls == 2 * per_turn and far.calls == per_turn  # out after the first round
    assert weighted_ms(ms[1]) < weighted_ms(ms[0]) < weighted_ms(ms[2])
    assert ms[1][0] == pytest.approx(100.0)  # the full frame at the fake cost, as measured
    # once the others are out, the winner is not timed alone again
    alone, out = Fake(100.0), Fake(100.0 * OUT_OF_RACE * 1.1)
    time_interleaved([alone, out], frames, rounds=3)
    assert alone.calls == out.calls == per_turn


@pytest.mark.parametrize("cache", [True, False])
def test_a_named_runtime_without_a_qualifying_record_runs_at_fp32(tmp_path, cache):
    rt, _ = choose(_model(), "cpu", "onnxruntime", "auto", 2, None, None, tmp_path if cache else None,
                   SHA if cache else None)
    assert (rt.name, rt.precision) == ("onnxruntime", "fp32")
