"""One compute budget per process (m2occ.model.inference.capabilities.cpu_budget and compute_threads): the cores it
is given by its affinity and cgroup quota; the background compile in the CPU's spare time; auto's tie rule."""

from __future__ import annotations

import logging
import os
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import torch

from m2occ.model.inference.autoselect import TIE, make_runtime, pick
from m2occ.model.inference.capabilities import cgroup_quota, compute_threads, cpu_budget
from m2occ.model.inference.runtime import spare_time_priority, wait_for_background_compiles
from m2occ.model.network.config import get_config
from m2occ.model.network.m2occ import M2Occ

REPO = Path(__file__).resolve().parents[2]
LINUX = sys.platform.startswith("linux")
SCHED_IDLE = 5  # Linux's policy number, /proc/PID/task/TID/stat field 41


def _cgroup(tmp_path: Path, membership: str, files: dict[str, str]) -> tuple[Path, Path]:
    root = tmp_path / "cgroup"
    for rel, text in files.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    (tmp_path / "self-cgroup").write_text(membership)
    return root, tmp_path / "self-cgroup"


def test_a_cgroup_v2_quota_counts_on_the_processes_own_cgroup_and_every_one_above_it(tmp_path):
    root, proc = _cgroup(tmp_path, "0::/kubepods/pod1/c1\n", {
        "kubepods/pod1/c1/cpu.max": "max 100000\n", "kubepods/pod1/cpu.max": "150000 100000\n",
        "kubepods/cpu.max": "400000 100000\n"})
    assert cgroup_quota(root, proc) == 1.5
    assert cpu_budget(root, proc) == 1  # rounded down: two threads on 1.5 cores would be throttled mid-layer


def test_a_cgroup_v1_quota_and_no_quota(tmp_path):
    root, proc = _cgroup(tmp_path, "4:memory:/x\n3:cpu,cpuacct:/docker/abc\n", {
        "cpu,cpuacct/docker/abc/cpu.cfs_quota_us": "200000\n", "cpu,cpuacct/docker/abc/cpu.cfs_period_us": "100000\n"})
    assert cgroup_quota(root, proc) == 2.0
    root, proc = _cgroup(tmp_path / "none", "0::/\n", {"cpu.max": "max 100000\n"})
    assert cgroup_quota(root, proc) is None
    assert cgroup_quota(tmp_path / "absent", tmp_path / "absent-file") is None
    assert cpu_budget(root, proc) == len(os.sched_getaffinity(0)) if LINUX else True


def test_an_explicit_thread_count_wins_and_the_default_never_exceeds_the_budget_or_torch():
    assert compute_threads(3) == 3
    assert 1 <= compute_threads() <= min(cpu_budget(), torch.get_num_threads())


@pytest.mark.skipif(not LINUX or len(os.sched_getaffinity(0)) < 2, reason="needs CPU affinity and two CPUs")
def test_the_budget_follows_the_cpu_affinity_not_the_cpu_count():
    """A process pinned to one CPU computes with one torch thread however many the machine has (os.cpu_count)."""
    code = ("import os, torch; torch.set_num_threads(2); os.sched_setaffinity(0, {min(os.sched_getaffinity(0))}); "
            "from m2occ.model.inference.autoselect import make_runtime; from m2occ.model.network.config import "
            "get_config; from m2occ.model.network.m2occ import M2Occ; "
            "make_runtime(M2Occ(get_config('tiny')).eval(), 'cpu', 'eager', 'fp32'); "
            "print(os.cpu_count(), torch.get_num_threads())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=REPO)
    assert out.returncode == 0, out.stderr[-2000:]
    cpus, threads = map(int, out.stdout.split()[-2:])
    assert cpus >= 2 and threads == 1


def _policy(tid: int) -> int:
    stat = Path(f"/proc/self/task/{tid}/stat").read_text()
    return int(stat[stat.rindex(")") + 2:].split()[38])


@pytest.mark.skipif(not LINUX, reason="SCHED_IDLE is a Linux policy")
def test_spare_time_priority_is_sched_idle_for_the_calling_thread_only():
    seen = {}

    def run() -> None:
        seen["how"] = spare_time_priority()
        seen["policy"] = _policy(threading.get_native_id())

    t = threading.Thread(target=run)
    t.start()
    t.join()
    assert seen == {"how": "SCHED_IDLE", "policy": SCHED_IDLE}
    assert _policy(threading.get_native_id()) == 0  # the caller (SCHED_OTHER) unchanged


@pytest.mark.skipif(not LINUX, reason="SCHED_IDLE is a Linux policy")
def test_the_background_compile_runs_in_spare_time_and_auto_waits_for_it(caplog):
    caplog.set_level(logging.INFO, logger="m2occ.runtime")
    rt, _ = make_runtime(M2Occ(get_config("tiny")).eval(), "cpu", "openvino", "fp32", 1)
    wait_for_background_compiles()
    assert rt.stages.specialised.is_set()
    done = [r for r in caplog.records if "static graphs for every view count ready" in r.getMessage()]
    assert done and done[-1].priority == "SCHED_IDLE"


def test_candidates_within_the_tie_go_to_the_most_exact_precision():
    pool = [("eager", "fp32"), ("openvino", "fp32"), ("openvino", "int8")]
    assert pick(pool, [500.0, 300.0, 300.0 * (1 + TIE / 2)]) == 1  # int8 a hair slower or faster: fp32 serves
    assert pick(pool, [500.0, 300.0 * (1 + TIE / 2), 300.0]) == 1
    assert pick(pool, [500.0, 300.0, 300.0 / (1 + 2 * TIE)]) == 2  # beyond the tie the faster serves
    assert pick([("openvino", "int8"), ("openvino", "bf16")], [100.0, 101.0]) == 1


def test_auto_times_its_candidates_only_after_a_running_background_compile(monkeypatch, tmp_path):
    """A background compile beside auto's timing would decide the choice and the cached table."""
    from m2occ.model.inference import autoselect

    model = M2Occ(get_config("tiny")).eval()
    earlier, _ = make_runtime(model, "cpu", "openvino", "fp32", 1)  # specialises in the background now
    seen = []
    timing = autoselect.time_interleaved

    def watched(runtimes, frames, *args):
        seen.append(earlier.stages.specialised.is_set())
        return timing(runtimes, frames, *args)

    monkeypatch.setattr(autoselect, "time_interleaved", watched)
    record = {"sha256": "0" * 64, "scenes": autoselect.MIN_SCENES,
              "rows": {"openvino/fp32": {"max_abs_diou": 0.0, "max_abs_dmiou": 0.0}}}
    autoselect.choose(model, "cpu", "auto", "auto", 1, None, record, tmp_path, "0" * 64)
    assert seen == [True]
