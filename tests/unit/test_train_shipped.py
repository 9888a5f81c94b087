"""scripts/train_shipped.sh's parking: a long run's resumable state carried in git from one machine to the next."""

import json
import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
STATE = {"state.safetensors": b"weights and moments", "state.json": b'{"step": 1234}', "losses.csv": b"step\n1\n",
         "init.json": b"{}"}


def _park(mode: str, runs: Path, results: Path, *jobs: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PARK": mode, "STEPS": "2400", "RESULTS": str(results)}
    return subprocess.run(["bash", str(REPO / "scripts" / "train_shipped.sh"), str(runs / "data"), str(runs), *jobs],
                          env=env, capture_output=True, text=True, timeout=60)


def test_an_unfinished_run_is_parked_and_restored_byte_for_byte_and_a_finished_one_is_not(tmp_path):
    runs, results = tmp_path / "runs", tmp_path / "results"
    for name in ("c", "g"):
        (runs / f"warm2400-{name}").mkdir(parents=True)
        for f, data in STATE.items():
            (runs / f"warm2400-{name}" / f).write_bytes(data)
        (runs / f"warm2400-{name}" / "snapshots").mkdir()  # stays behind
    (runs / "warm2400-g" / "model.json").write_text(json.dumps({"training": {"steps": 2400, "target_steps": 2400}}))
    out = _park("out", runs, results, "c=mmr@both+skip", "g=baseline_rvm@both", "a=baseline@rvm")
    assert out.returncode == 0, out.stderr
    parked = results / "warm2400" / "parked"
    assert sorted(p.name for p in parked.iterdir()) == ["c"]  # g finished, a never started: nothing to carry
    assert {p.name: p.read_bytes() for p in (parked / "c").iterdir()} == STATE
    assert "c: parked at step 1234" in out.stdout

    fresh = tmp_path / "fresh-machine"
    out = _park("in", fresh, results, "c=mmr@both+skip", "a=baseline@rvm")
    assert out.returncode == 0, out.stderr
    assert {p.name: p.read_bytes() for p in (fresh / "warm2400-c").iterdir()} == STATE
    assert not (fresh / "warm2400-a").exists()
    # a run's own state at a later step is kept; an older one gives way to the parked one
    (fresh / "warm2400-c" / "state.json").write_bytes(b'{"step": 1300}')
    assert _park("in", fresh, results, "c=mmr@both+skip").returncode == 0
    assert (fresh / "warm2400-c" / "state.json").read_bytes() == b'{"step": 1300}'
    (fresh / "warm2400-c" / "state.json").write_bytes(b'{"step": 100}')
    out = _park("in", fresh, results, "c=mmr@both+skip")
    assert out.returncode == 0 and "resumed from" in out.stdout and "(step 1234)" in out.stdout
    assert {p.name: p.read_bytes() for p in (fresh / "warm2400-c").iterdir()} == STATE


def test_an_unknown_park_mode_is_refused():
    out = _park("sideways", Path("/nonexistent"), Path("/nonexistent"), "c=mmr@both")
    assert out.returncode == 2 and "PARK must be out or in" in out.stderr
