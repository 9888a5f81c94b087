"""scripts/report.py's comparison.json: every finished row of every schedule, the strip-skip rows included."""

import importlib.util
import json
import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _report():
    spec = importlib.util.spec_from_file_location("report", REPO / "scripts" / "report.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _row(folder: Path, variant: str, iou: float, steps: int, skip: bool) -> None:
    """A finished row: full views at ``iou`` / ``iou / 2``, CAM_BACK missing at ``iou - 3`` / ``iou / 3``, k missing
    views at ``iou - k`` / ``iou / (k + 1)``."""
    folder.mkdir(parents=True)
    settings = [{"name": "full", "iou": iou, "miou": iou / 2}, {"name": "missing:CAM_BACK", "iou": iou - 3, "miou": iou / 3}]
    settings += [{"name": f"dropout:{k}", "iou": iou - k, "miou": iou / (k + 1)} for k in range(1, 7)]
    (folder / "results.json").write_text(json.dumps({"variant": variant, "settings": settings}))
    (folder / "training.json").write_text(json.dumps({"recipe": "both", "steps": steps, "amp": "bf16", "lr": 2e-4,
                                                      "mmr_strip_skip": skip, "init": {"sha256": "df49"}}))


def test_comparison_has_every_schedules_rows_with_their_letters_and_strip_skip(tmp_path):
    report = _report()
    _row(tmp_path / "warm600" / "mmr-both", "mmr", 40.0, 600, False)
    _row(tmp_path / "warm2400" / "mmr-both-skip", "mmr", 42.0, 2400, True)
    _row(tmp_path / "warm2400" / "baseline_rvm-both", "baseline_rvm", 41.0, 2400, False)
    (tmp_path / "warm2400" / "mmr_fmm-both-skip").mkdir()  # not finished: no results.json, no row
    rows = json.loads(report.write_comparison(tmp_path).read_text())["rows"]
    got = [(r["schedule"], r["row"], r["job"], r["steps"], r["strip_skip"]) for r in rows]
    assert got == [("warm600", "C", "mmr-both", 600, False), ("warm2400", "C", "mmr-both-skip", 2400, True),
                   ("warm2400", "G", "baseline_rvm-both", 2400, False)]
    assert rows[1]["settings"]["dropout:3"] == {"iou": 39.0, "miou": 10.5}
    assert report.job_folders(tmp_path / "warm2400", "mmr-both") == ["mmr-both-skip"]


def test_a_schedule_other_than_the_shipped_ones_gets_its_own_readme_and_leaves_the_stable_paths(tmp_path, monkeypatch):
    report = _report()
    _row(tmp_path / "warm2400" / "baseline_rvm-both", "baseline_rvm", 41.0, 2400, False)
    (tmp_path / "warm2400" / "parked" / "mmr-both-skip").mkdir(parents=True)  # train_shipped.sh PARK=out
    (tmp_path / "warm2400" / "parked" / "mmr-both-skip" / "state.json").write_text('{"step": 700}')
    monkeypatch.setattr(report, "shipped_steps", lambda: 600)
    monkeypatch.setattr("sys.argv", ["report.py", str(tmp_path), str(tmp_path / "data"), str(tmp_path / "runs"),
                                     "--steps", "2400"])
    report.main()
    md = (tmp_path / "warm2400" / "README.md").read_text()
    assert "| G `baseline_rvm-both` | baseline with masking (no MMR), recipe both | 2400 |" in md
    assert "| C `mmr-both-skip` | MMR only, recipe both, MMR strip skip | in progress: 700 (parked) |" in md
    assert "mmr_fmm-split" not in md  # a row this schedule never ran is not listed
    assert not (tmp_path / "README.md").exists() and not (tmp_path / "ablation").exists()
    assert [r["job"] for r in json.loads((tmp_path / "comparison.json").read_text())["rows"]] == ["baseline_rvm-both"]


def test_a_schedule_with_c_and_g_only_reports_mmrs_gain_against_its_targets_in_its_own_folder(tmp_path, monkeypatch):
    report = _report()
    _row(tmp_path / "warm2400" / "mmr-both-skip", "mmr", 42.0, 2400, True)
    _row(tmp_path / "warm2400" / "baseline_rvm-both", "baseline_rvm", 41.5, 2400, False)
    monkeypatch.setattr(report, "shipped_steps", lambda: 600)
    monkeypatch.setattr("sys.argv", ["report.py", str(tmp_path), str(tmp_path / "data"), str(tmp_path / "runs"),
                                     "--steps", "2400"])
    report.main()
    md = (tmp_path / "warm2400" / "README.md").read_text()
    # C − G: +0.50 IoU at k = 3 (below +1.0), 42/6 − 41.5/6 = +0.08 mIoU at k = 5 (below +0.5)
    assert "C − G): +0.50 IoU at k = 3 (target ≥ +1.0): **missed**; +0.08 mIoU at k = 5 (target ≥ +0.5): **missed**" in md
    assert "| setting | C IoU | C mIoU | G IoU | G mIoU |" in md and "| dropout:3 | 39.00 | 10.50 | 38.50 | 10.38 |" in md
    assert "| C MMR only, recipe both, MMR strip skip | 42.00 | 21.00 |" in md
    assert (tmp_path / "warm2400" / "iou_vs_missing.png").is_file() and not (tmp_path / "iou_vs_missing.png").exists()
    assert "## Targets of the warm-started comparison" not in md  # no A and B on this schedule yet


def test_the_shipped_schedule_writes_the_stable_paths_and_drops_variants_it_has_no_row_for(tmp_path, monkeypatch):
    report = _report()
    for job, variant, iou in (("baseline", "baseline", 40.0), ("mmr_fmm-both-skip", "mmr_fmm", 44.0)):
        _row(tmp_path / "warm2400" / job, variant, iou, 2400, job.endswith("-skip"))
    _row(tmp_path / "warm600" / "mmr_fmm_multi-both", "mmr_fmm_multi", 43.0, 600, False)
    stale = tmp_path / "ablation" / "mmr_fmm_multi"  # the 600-step row, copied when 600 was shipped
    stale.mkdir(parents=True)
    (stale / "results.json").write_text("{}")
    monkeypatch.setattr(report, "shipped_steps", lambda: 2400)
    readme = tmp_path / "PROJECT_README.md"
    readme.write_text(f"intro\n{report.README_BEGIN}\nold table\n{report.README_END}\nafter\n")
    monkeypatch.setattr("sys.argv", ["report.py", str(tmp_path), str(tmp_path / "data"), str(tmp_path / "runs"),
                                     "--readme", str(readme)])
    report.main()  # --steps defaults to the shipped pair's
    md = (tmp_path / "README.md").read_text()
    assert json.loads((tmp_path / "mmr_fmm" / "results.json").read_text())["settings"][0]["iou"] == 44.0
    assert (tmp_path / "ablation" / "baseline" / "results.json").is_file() and not stale.exists()
    # stored once: the stable paths are relative links to the rows' folders
    assert os.readlink(tmp_path / "mmr_fmm") == "warm2400/mmr_fmm-both-skip"
    assert os.readlink(tmp_path / "ablation" / "baseline") == "../warm2400/baseline"
    text = readme.read_text()
    assert text.startswith("intro\n") and text.endswith("after\n") and "old table" not in text
    assert "| full | 40.00 | 20.00 | 44.00 | 22.00 |" in text
    assert "finished on another schedule: F (`warm600/`)." in md and "pending" not in md
    assert "## Targets of the warm-started comparison" in md and not (tmp_path / "warm2400" / "README.md").exists()


def test_the_readmes_results_table_is_the_one_report_writes_from_the_committed_rows():
    report = _report()
    warm = REPO / "results" / "synth-small" / f"warm{report.shipped_steps()}"
    folder, res, _ = report.load_rows(warm)
    table = report.readme_table(report._by(res["baseline"]), report._by(res["mmr_fmm-both"]))
    text = (REPO / "README.md").read_text()
    assert report.with_readme_table(text, table) == text, "README's results table differs: run scripts/report.py"
