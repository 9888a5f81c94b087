"""``m2occ score`` / ``score-merge``: sharding equals one run, kill + resume, server mode, bad samples."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from m2occ.cli import main
from m2occ.model.data import synth
from m2occ.model.evaluation.evaluate import evaluate, settings_for
from m2occ.model.network.config import get_config
from tests.integration.server_helpers import Server

pytestmark = pytest.mark.timeout(600)


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    d = tmp_path_factory.mktemp("scoredata")
    synth.generate(d, 6, "val", width=128, height=72, workers=1, progress=False)
    return d


@pytest.fixture(scope="module")
def ckpt(tiny_ckpt):
    return tiny_ckpt


def _run(*args: str) -> int:
    return main(["score", "--no-progress", *args])


def _grids(out: Path) -> dict[str, str]:
    return {str(p.relative_to(out)): json.loads(p.read_text())["grid"]["sha256"]
            for p in sorted((out / "samples").rglob("*.json"))}


def test_two_shards_merge_to_the_unsharded_run_and_to_eval(data, ckpt, tmp_path):
    one, two = tmp_path / "one", tmp_path / "two"
    common = ["--data", str(data), "--checkpoint", str(ckpt), "--protocol", "paper"]
    assert _run(*common, "--out", str(one)) == 0
    assert _run(*common, "--out", str(two), "--shard", "0/2") == 0
    assert _run(*common, "--out", str(two), "--shard", "1/2") == 0
    assert main(["score-merge", "--out", str(one)]) == 0
    assert main(["score-merge", "--out", str(two)]) == 0
    a = json.loads((one / "results.json").read_text())
    b = json.loads((two / "results.json").read_text())
    assert [s["counts"] for s in a["settings"]] == [s["counts"] for s in b["settings"]]
    assert [(s["iou"], s["miou"]) for s in a["settings"]] == [(s["iou"], s["miou"]) for s in b["settings"]]
    assert _grids(one) == _grids(two)
    # the same numbers as m2occ eval
    ev = evaluate(ckpt, data, "paper", progress=False)
    assert [s["counts"] for s in ev["settings"]] == [s["counts"] for s in a["settings"]]
    idx = json.loads((two / "index-1-of-2.json").read_text())
    assert idx["complete"] and sorted(r["index"] for r in idx["samples"].values()) == [1, 3, 5]
    for f in ("results.md", "results.csv", "iou_vs_missing.png"):
        assert (two / f).is_file()


def test_merge_refuses_missing_shards(data, ckpt, tmp_path):
    out = tmp_path / "partial"
    assert _run("--data", str(data), "--checkpoint", str(ckpt), "--out", str(out), "--shard", "0/3") == 0
    from m2occ.model.errors import DataError
    from m2occ.model.evaluation.score import merge

    with pytest.raises(DataError, match="shards present"):
        merge(out)


def test_shard_defaults_from_kubernetes_env(monkeypatch):
    from m2occ.model.evaluation.score import parse_shard

    monkeypatch.setenv("JOB_COMPLETION_INDEX", "2")
    monkeypatch.setenv("M2OCC_SHARDS", "5")
    assert parse_shard("") == (2, 5)
    monkeypatch.delenv("JOB_COMPLETION_INDEX")
    assert parse_shard("") == (0, 1)
    assert parse_shard("1/4") == (1, 4)


def test_sigkill_mid_run_then_resume_scores_nothing_twice(data, ckpt, tmp_path):
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "m2occ.cli", "score", "--data", str(data), "--checkpoint", str(ckpt), "--out",
           str(out), "--protocol", "paper", "--no-progress", "--workers", "1"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    end = time.time() + 120
    while time.time() < end:
        if (out / "samples").exists() and len(list((out / "samples").rglob("*.json"))) >= 14:
            break
        time.sleep(0.05)
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    partial = list((out / "samples").rglob("*.json"))
    n_settings = len(settings_for("paper", list(get_config("tiny").camera_names)))
    assert 0 < len(partial) < 6 * n_settings  # killed in the middle
    for q in partial:  # every output that exists is whole (temp file + rename); a kill leaves at most temp files
        assert json.loads(q.read_text())["grid"]["sha256"]
    before = {str(q): q.stat().st_mtime_ns for q in partial}
    assert subprocess.run(cmd, capture_output=True).returncode == 0
    after = list((out / "samples").rglob("*.json"))
    assert len(after) == 6 * n_settings
    assert not list(out.rglob("*.tmp")), "the resume removes the killed run's temp files"
    idx = json.loads((out / "index-0-of-1.json").read_text())
    assert idx["complete"] and all(r["status"] == "ok" for r in idx["samples"].values())
    # nothing was scored twice: every output that existed before the resume is untouched
    for f, mtime in before.items():
        assert Path(f).stat().st_mtime_ns == mtime, f
    # and the totals equal a clean run
    clean = tmp_path / "clean"
    assert _run("--data", str(data), "--checkpoint", str(ckpt), "--out", str(clean), "--protocol", "paper") == 0
    assert json.loads((clean / "index-0-of-1.json").read_text())["counts"] == idx["counts"]


def test_server_mode_gives_the_same_grids(data, ckpt, tmp_path):
    local, remote, remote_grpc = tmp_path / "local", tmp_path / "remote", tmp_path / "grpc"
    common = ["--data", str(data), "--checkpoint", str(ckpt), "--drop", "CAM_BACK"]
    assert _run(*common, "--out", str(local)) == 0
    with Server(ckpt) as s:
        assert _run(*common, "--out", str(remote), "--server", s.url) == 0
        assert _run(*common, "--out", str(remote_grpc), "--grpc", s.grpc_target) == 0
    assert _grids(local) == _grids(remote) == _grids(remote_grpc)
    d = json.loads(next((remote / "samples").rglob("*.json")).read_text())
    assert {v["name"]: v["status"] for v in d["views"]}["CAM_BACK"] == "reconstructed"
    assert d["missing"] == ["CAM_BACK"]
    # a --drop run merges to its one setting; no k axis, so no plot (it once failed on the missing "full")
    assert main(["score-merge", "--out", str(remote)]) == 0
    names = [r["name"] for r in json.loads((remote / "results.json").read_text())["settings"]]
    assert names == ["missing:CAM_BACK"] and not (remote / "iou_vs_missing.png").exists()


def test_bad_samples_are_recorded_and_the_run_continues(data, ckpt, tmp_path):
    broken = tmp_path / "broken"
    shutil.copytree(data, broken)
    import pickle

    infos = pickle.loads((broken / "infos_val.pkl").read_bytes())
    tok0, tok1, tok2 = (infos["infos"][i]["token"] for i in range(3))
    (broken / "samples" / "CAM_FRONT" / f"{tok0}.jpg").unlink()  # missing image
    (broken / "occ" / f"{tok1}.npz").write_bytes(b"corrupt")  # corrupt label file
    (broken / "samples" / "CAM_BACK" / f"{tok2}.jpg").write_bytes(b"\xff\xd8\xff junk")  # corrupt JPEG
    out = tmp_path / "out"
    assert _run("--data", str(broken), "--checkpoint", str(ckpt), "--out", str(out)) == 0
    idx = json.loads((out / "index-0-of-1.json").read_text())
    st = {t: r["status"] for t, r in idx["samples"].items()}
    assert st[tok0] == st[tok1] == st[tok2] == "error"
    assert sum(1 for v in st.values() if v == "ok") == 3
    assert "CAM_FRONT" in idx["samples"][tok0]["error"] or tok0 in idx["samples"][tok0]["error"]
    assert str(broken / "occ") in idx["samples"][tok1]["error"]
    assert main(["score-merge", "--out", str(out)]) == 0
    assert set(json.loads((out / "results.json").read_text())["errors"]) == {tok0, tok1, tok2}


def test_bad_dataset_path_is_a_clear_error(ckpt, tmp_path, capsys):
    assert _run("--data", str(tmp_path / "nope"), "--checkpoint", str(ckpt), "--out", str(tmp_path / "o")) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("m2occ score: --data: ") and "no infos_val.pkl" in err and "\n" not in err


def test_outputs_verify(data, ckpt, tmp_path):
    from m2occ.model.evaluation.score import read_verified

    out = tmp_path / "v"
    assert _run("--data", str(data), "--checkpoint", str(ckpt), "--out", str(out)) == 0
    f = next((out / "samples").rglob("*.json"))
    sha = json.loads(f.read_text())["checkpoint_sha256"]
    assert read_verified(f, sha, "full") is not None
    f.write_text(f.read_text()[:-20])  # a truncated file does not verify
    assert read_verified(f, sha, "full") is None


def test_the_console_command_ends_once_written_and_loses_nothing(data, ckpt, tmp_path):
    """``m2occ score`` ends its process as soon as it has returned (m2occ.cli.run, os._exit): every output is there,
    as the in-process run writes it."""
    import subprocess
    import sys

    out, ref = tmp_path / "console", tmp_path / "inprocess"
    common = ["--data", str(data), "--checkpoint", str(ckpt), "--drop", "CAM_BACK"]
    proc = subprocess.run([sys.executable, "-m", "m2occ.cli", "score", "--no-progress", *common, "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "wrote" in proc.stdout  # stdout flushed before the process ended
    assert _run(*common, "--out", str(ref)) == 0
    assert _grids(out) == _grids(ref) and _grids(out)
    index = json.loads(next(out.glob("index-*-of-*.json")).read_text())
    assert index["complete"]
