"""``--runtime auto`` / ``--precision auto``: serve the fastest runtime x precision that keeps the accuracy bound.

The accuracy bound (docs/architecture.md ("The model")): on the paper protocol over >= 50 val scenes of the benchmark, IoU
and mIoU
within 0.2 of fp32 eager in every setting. ``m2occ accuracy`` (``m2occ.model.evaluation.accuracy``) measures it per checkpoint
and stores it beside the weights (``CHECKPOINT.accuracy.json``, read by ``load_accuracy``). At start-up
``choose``:

1. lists the combinations this machine can run (``m2occ.model.inference.capabilities.runnable_here``: bf16 only where it is
   native, int8 only with the checkpoint's quantised graph, compile only when named) that the request allows
   (``auto`` or the named one) and whose stored accuracy is within the bound; fp32 eager, the reference, is
   always one;
2. times each on the warm-up frames, one per number of missing views in ``TRAFFIC_MIX`` (a full frame, CAM_BACK
   missing, three missing: the staged graphs' cost falls with the views missing, and by how much differs between
   runtimes), all candidates built, then ``ROUNDS`` rounds in which they take turns, each turn an untimed frame and
   a timed pass over every frame (a candidate ``OUT_OF_RACE`` behind the best after a round is not timed again);
   per frame the median over the rounds, and the candidate's cost is the mean over the frames weighted by
   ``TRAFFIC_MIX``; it serves the cheapest (``pick``: candidates within ``TIE`` of it are a tie, decided for the
   most exact precision, so that two starts on one machine choose alike). Nothing else of the process computes
   meanwhile: a background compile of an earlier runtime is waited for first. The table (each k and the weighted mean) and the
   choice are logged and shown in ``/v1/model``;
3. caches the choice per (weights sha256, CPU model and flags, library versions, code, threads, what was
   asked) in ``CACHE/auto/``, so a later start builds only the chosen runtime; exported graphs are cached in
   ``CACHE/graphs/`` (or read from the checkpoint's ``NAME.graphs/``, exported ahead of time by ``m2occ export
   --stages``, as the container image does at build time) and OpenVINO's compiled models in
   ``CACHE/openvino/``. ``CACHE`` is ``M2OCC_CACHE_DIR``, else ``$XDG_CACHE_HOME/m2occ``, else ``~/.cache/m2occ``;
   a cache that cannot be written is skipped.

A record without labels (``EAGER_BOUND``: a converted checkpoint's, written by ``m2occ convert``) qualifies a
candidate whose grids are within 0.2 IoU / mIoU points of eager's own on real frames. Without a record (a
checkpoint nobody measured) only fp32 eager qualifies, and the log says how to make one.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import torch

from m2occ.model.inference import checkpoint
from m2occ.model.inference.capabilities import (
    check_runnable,
    compute_threads,
    cpu_flags,
    cpu_model,
    resolve_precision,
    resolve_runtime,
    runnable_here,
    use_compute_threads,
    versions,
)
from m2occ.model.inference.runtime import Runtime, build_runtime, wait_for_background_compiles
from m2occ.model.network.m2occ import M2Occ

log = logging.getLogger("m2occ.runtime")

BOUND = 0.2  # |dIoU| and |dmIoU| against fp32 eager, in every setting of the paper protocol
MIN_SCENES = 50  # a record measured on fewer val scenes does not qualify a candidate
# Without labels (a converted checkpoint: ``m2occ convert``, ``m2occ accuracy --frames``): the candidate's grids
# scored against fp32 eager's own, IoU and mIoU >= 100 - EAGER_BOUND in every setting auto times, on >= MIN_FRAMES
# real frames (each 640k voxels at the paper grid; ``m2occ.model.evaluation.accuracy``).
EAGER_BOUND = 0.2
MIN_FRAMES = 1
# Rounds of auto's timing, and how much slower than the best a candidate may be and still be timed again. Two
# rounds (the mean of two turns per frame) rank candidates that differ by more than a few per cent; closer ones
# are near ties, where either choice serves as fast. A first start's time to ready is mostly these frames
# (the target: ready <= 30 s in the container, scripts/image_check.sh), so a candidate 25 % behind after a round
# is not timed again.
ROUNDS = 2
OUT_OF_RACE = 1.25
REFERENCE = ("eager", "fp32")
# The traffic auto weighs its timings by: (missing views k, share of frames). A fleet's frames are mostly complete,
# a single camera out is the common failure and several at once the rare one; the weights say so without
# letting the full frame decide alone (where runtimes differ most at k >= 1, results/runtimes/README.md). Missing views per k:
# BENCH_MISSING's first k (CAM_BACK first, the view every benchmark of this project drops).
TRAFFIC_MIX = ((0, 0.6), (1, 0.3), (3, 0.1))
BENCH_MISSING = ("CAM_BACK", "CAM_FRONT_LEFT", "CAM_BACK_RIGHT")
# Candidates whose weighted cost is within TIE of the fastest are a tie: the timing cannot rank them (two starts
# would each pick another, and serve at another speed), and whichever serves is as fast. A tie goes to the most
# exact precision (EXACTNESS order), then to the faster.
TIE = 0.05
EXACTNESS = ("fp32", "bf16", "int8")


@dataclass
class Selection:
    """What ``choose`` decided: the chosen pair, how ("measured", "cached", "only candidate"), the timings."""

    runtime: str
    precision: str
    how: str
    table: list[dict]  # {"runtime", "precision", "ms"} per candidate timed (cached: the original table)
    seconds: float  # the choice's own time at start-up (timing and building)


def within_bound(record: dict | None, runtime: str, precision: str, int8_sha: str | None = None) -> bool:
    """Whether ``record`` holds ``runtime/precision`` within ``BOUND`` on >= ``MIN_SCENES`` scenes, or (a record
    without labels) within ``EAGER_BOUND`` of eager's own grids on >= ``MIN_FRAMES`` frames (fp32 eager: always).
    An int8 row counts only for the quantised graph it measured (``int8_sha``)."""
    if (runtime, precision) == REFERENCE:
        return True
    row = (record or {}).get("rows", {}).get(f"{runtime}/{precision}")
    if record is None or row is None:
        return False
    if precision == "int8" and row.get("int8_sha256") != int8_sha:
        return False
    if record.get("against") == "eager/fp32":
        return (record.get("frames", 0) >= MIN_FRAMES and row["min_iou"] >= 100 - EAGER_BOUND
                and row["min_miou"] >= 100 - EAGER_BOUND)
    if record.get("scenes", 0) < MIN_SCENES:
        return False
    return row["max_abs_diou"] <= BOUND and row["max_abs_dmiou"] <= BOUND


def warmup_frames(model: M2Occ) -> list[tuple[torch.Tensor, torch.Tensor, torch.Tensor]]:
    """(images uint8 [1, N, 3, H, W], lidar2img [1, N, 4, 4], view_mask [1, N]) per k of ``TRAFFIC_MIX``, in its
    order: the first k of ``BENCH_MISSING`` missing (cameras the rig lacks replaced by its middle ones), nuScenes
    calibration, fixed pseudo-random pixels."""
    from m2occ.model.inference.export import rig_lidar2img

    cfg = model.cfg
    n = len(cfg.camera_names)
    g = torch.Generator().manual_seed(0)
    images = torch.randint(0, 256, (1, n, 3, *cfg.image_size), generator=g, dtype=torch.uint8)
    l2i = rig_lidar2img(model).unsqueeze(0)
    names = list(cfg.camera_names)
    order = [names.index(c) for c in BENCH_MISSING if c in names]
    order += [i for i in (n // 2, n // 2 + 1, n // 2 - 1, *range(n)) if i not in order]
    frames = []
    for k, _ in TRAFFIC_MIX:
        mask = torch.ones(1, n, dtype=torch.bool)
        mask[0, order[:k]] = False
        frames.append((images, l2i, mask))
    return frames


def time_interleaved(runtimes: list[Runtime], frames: list, rounds: int = ROUNDS) -> list[list[float]]:
    """Per runtime, per frame the median latency (ms) over its rounds; the runtimes take turns in every round, so
    that the machine's drift hits them alike, and each turn starts with an untimed frame: the previous runtime's
    worker threads (OpenMP, TBB) may still be spinning, and a switch costs what serving one runtime never pays (one
    frame absorbs it; the whole set again cost a fifth of a first start's time to ready). The last frame (the one
    with most views missing, the cheapest) is the untimed one. After each round a runtime more than ``OUT_OF_RACE``
    times the best (``weighted_ms`` so far) stops being timed: it cannot win, and on a first start its frames are
    time to ready; once one runtime is left, the timing ends."""
    times: list[list[list[float]]] = [[[] for _ in frames] for _ in runtimes]
    racing = list(range(len(runtimes)))
    for _ in range(rounds):
        for i in racing:
            rt = runtimes[i]
            images, l2i, mask = frames[-1]
            rt.run(images, l2i, mask, False)
            for j, (images, l2i, mask) in enumerate(frames):
                t = time.perf_counter()
                rt.run(images, l2i, mask, False)
                times[i][j].append((time.perf_counter() - t) * 1e3)
        cost = {i: weighted_ms([statistics.median(ts) for ts in times[i]]) for i in racing}
        best = min(cost.values())
        racing = [i for i in racing if cost[i] <= OUT_OF_RACE * best]
        if len(racing) == 1:  # the others cannot win: another round of the winner alone ranks nothing
            break
    return [[statistics.median(ts) for ts in per_frame] for per_frame in times]


def pick(pool: list[tuple[str, str]], ms: list[float]) -> int:
    """The index in ``pool`` (runtime, precision) of the candidate to serve, given each one's weighted cost ``ms``:
    the fastest, or among those within ``TIE`` of it the most exact (``EXACTNESS``), then the faster."""
    best = min(ms)
    near = [i for i, t in enumerate(ms) if t <= best * (1 + TIE)]
    return min(near, key=lambda i: (EXACTNESS.index(pool[i][1]), ms[i]))


def weighted_ms(per_frame: list[float]) -> float:
    """The traffic-weighted mean latency (ms) of one runtime's per-frame medians (in ``TRAFFIC_MIX``'s order)."""
    total = sum(w for _, w in TRAFFIC_MIX)
    return sum(ms * w for ms, (_, w) in zip(per_frame, TRAFFIC_MIX, strict=True)) / total


def timing_markdown(table: list[dict], chosen: tuple[str, str]) -> str:
    """auto's timing (``Selection.table``) as a Markdown table: seconds per number of missing views, the weighted
    mean, and each candidate's full frame against fp32 eager's of the same rounds (one process); ``chosen`` in bold."""
    ks = [str(k) for k, _ in TRAFFIC_MIX]
    ref = next((r for r in table if (r["runtime"], r["precision"]) == REFERENCE), None)
    head = ["runtime/precision", *(f"k = {k}" for k in ks), "weighted", "full frame vs eager"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table:
        k0 = r["ms_by_missing"].get("0")
        ratio = f"{ref['ms_by_missing']['0'] / k0:.2f}x" if ref and k0 else "-"
        cells = [f"{r['runtime']}/{r['precision']}", *(f"{r['ms_by_missing'][k] / 1e3:.1f} s" for k in ks),
                 f"{r['ms'] / 1e3:.1f} s", ratio]
        if (r["runtime"], r["precision"]) == chosen:
            cells = [f"**{c}**" for c in cells]
            cells[0] += " (chosen)"
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def cache_root(cache_dir: Path | None = None) -> Path:
    if cache_dir is not None:
        return Path(cache_dir)
    if os.environ.get("M2OCC_CACHE_DIR"):
        return Path(os.environ["M2OCC_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "m2occ"


@lru_cache(maxsize=1)
def code_hash() -> str:
    """sha256 over the model package's Python sources: an exported graph is only as current as the code."""
    h = hashlib.sha256()
    root = Path(__file__).resolve().parents[1]  # model/, not this room
    for p in sorted(root.rglob("*.py")):
        h.update(p.relative_to(root).as_posix().encode())
        h.update(p.read_bytes())
    return h.hexdigest()


def _writable(path: Path) -> bool:
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / f".probe-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
        return True
    except OSError:
        return False


def graphs_key(sha256: str) -> str:
    """The folder name of exported stage graphs: the weights' and the code's checksums (an exported graph is only as
    current as both)."""
    return f"{sha256[:16]}-{code_hash()[:16]}"


def usable_cache(cache_dir: Path | None, sha256: str | None) -> Path | None:
    """The cache folder (``cache_root``) when there is a key to cache under (``sha256``) and it can be written."""
    root = cache_root(cache_dir) if sha256 else None
    if root is not None and not _writable(root):
        log.warning("auto: cache folder not writable, nothing cached", extra={"path": str(root)})
        return None
    return root


def cached_graphs(model: M2Occ, sha256: str, root: Path | None, prebuilt: Path | None = None) -> dict[str, Path] | None:
    """The fp32 stage graphs of ``m2occ.model`` ({stage: ONNX file}): from ``prebuilt`` (graphs exported ahead of time,
    ``checkpoint.graphs_dir``; read only) when it holds them for this key, else from the cache, exported into it on
    a miss (None without a cache and prebuilt graphs)."""
    from m2occ.model.inference.stages import export_stages, stages_of

    key = graphs_key(sha256)
    for folder in [f for f in (prebuilt, root and root / "graphs") if f is not None]:
        paths = {s: folder / key / f"{s}.onnx" for s in stages_of(model)}
        if all(p.is_file() for p in paths.values()):
            return paths
    if root is None:
        return None
    return export_stages(model, root / "graphs" / key)


def builder(model: M2Occ, device: str, threads: int, int8_ir: Path | None, sha256: str | None, root: Path | None,
            prebuilt: Path | None) -> Callable[[str, str], Runtime]:
    """``build(runtime, precision) -> Runtime``: ``build_runtime`` with the fp32 stage graphs from ``cached_graphs``
    (looked up once, shared by every graph runtime it builds) and OpenVINO's compiled-model cache under ``root``."""
    graphs: dict[str, Path] | None = None
    ov_cache = root / "openvino" if root else None

    def build(r: str, p: str) -> Runtime:
        nonlocal graphs
        if r in ("openvino", "onnxruntime") and p != "int8" and graphs is None and sha256:
            graphs = cached_graphs(model, sha256, root, prebuilt)
        return build_runtime(model, device, r, p, threads, int8_ir, graphs, ov_cache)

    return build


def choose(model: M2Occ, device: str, runtime: str, precision: str, threads: int, int8_ir: Path | None,
           accuracy: dict | None, cache_dir: Path | None = None, sha256: str | None = None,
           prebuilt: Path | None = None) -> tuple[Runtime, Selection]:
    """The fastest runtime among the candidates (module docstring) and the decision; ``runtime``/``precision``
    "auto" or named. ``sha256``: the weights' checksum, the cache key (None: nothing cached); ``prebuilt``: stage graphs
    exported ahead of time (``cached_graphs``).
    """
    t0 = time.perf_counter()
    int8_sha = checkpoint.int8_sha256(int8_ir) if int8_ir is not None and Path(int8_ir).is_file() else None
    here = runnable_here(device, int8_ir)
    allowed = [(r, p) for r, p in here
               if (r == runtime or (runtime == "auto" and r != "compile")) and (precision in ("auto", p))]
    pool = [c for c in allowed if within_bound(accuracy, *c, int8_sha=int8_sha)]
    if not pool:  # nothing qualifies: the reference of what was asked
        pool = [(runtime if runtime != "auto" else "eager", precision if precision != "auto" else "fp32")]
    if accuracy is None and len(allowed) > 1:
        log.info("auto: no accuracy record for these weights, so only fp32 eager qualifies; make one with "
                 "m2occ accuracy --checkpoint CHECKPOINT --data DATA (labelled scenes) or --frames FOLDER (real "
                 "frames, against eager)")
    root = usable_cache(cache_dir, sha256)
    key = _key(sha256, device, runtime, precision, threads, pool, int8_sha) if root else ""
    build = builder(model, device, threads, int8_ir, sha256, root, prebuilt)

    cached = _read_cached(root, key)
    if cached is not None and tuple(cached["choice"]) in pool:
        rt = build(*cached["choice"])
        sel = Selection(*cached["choice"], "cached", cached["table"], time.perf_counter() - t0)
    elif len(pool) == 1:
        rt = build(*pool[0])
        sel = Selection(*pool[0], "only candidate", [], time.perf_counter() - t0)
    else:
        wait_for_background_compiles()
        frames = warmup_frames(model)
        built = [build(r, p) for r, p in pool]
        per_frame = time_interleaved(built, frames)
        ms = [weighted_ms(f) for f in per_frame]
        table = [{"runtime": r, "precision": p, "ms": round(t, 1),
                  "ms_by_missing": {str(k): round(v, 1) for (k, _), v in zip(TRAFFIC_MIX, f, strict=True)}}
                 for (r, p), t, f in zip(pool, ms, per_frame, strict=True)]
        for row in table:
            log.info("auto: timed", extra={"runtime": row["runtime"], "precision": row["precision"],
                                           "warmup_ms": row["ms"], "ms_by_missing": json.dumps(row["ms_by_missing"])})
        rt = built[pick(pool, ms)]
        del built  # only the chosen one stays
        sel = Selection(rt.name, rt.precision, "measured", table, time.perf_counter() - t0)
        _write_cached(root, key, sel)
    log.info("auto: chosen", extra={"runtime": sel.runtime, "precision": sel.precision, "how": sel.how,
                                    "candidates": ", ".join(f"{r}/{p}" for r, p in pool),
                                    "table": json.dumps(sel.table), "seconds": round(sel.seconds, 1)})
    return rt, sel


def _key(sha256: str | None, device: str, runtime: str, precision: str, threads: int, pool: list, int8_sha) -> str:
    ident = {"weights": sha256, "int8": int8_sha, "device": device, "cpu": cpu_model(), "flags": sorted(cpu_flags()),
             "versions": versions(), "code": code_hash(), "threads": threads, "asked": [runtime, precision],
             "pool": pool, "mix": TRAFFIC_MIX}
    return hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()


def _read_cached(root: Path | None, key: str) -> dict | None:
    if root is None:
        return None
    path = root / "auto" / f"{key}.json"
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return None


def _write_cached(root: Path | None, key: str, sel: Selection) -> None:
    if root is None:
        return
    from m2occ.model.data.atomic import atomic_write_json

    (root / "auto").mkdir(parents=True, exist_ok=True)
    atomic_write_json(root / "auto" / f"{key}.json", {"choice": [sel.runtime, sel.precision], "table": sel.table,
                                                       "measured_s": round(sel.seconds, 1)})


def make_runtime(model: M2Occ, device: str | torch.device = "cpu", runtime: str = "auto", precision: str = "auto",
                 threads: int | None = None, int8_ir: Path | None = None, accuracy: dict | None = None,
                 cache_dir: Path | None = None, sha256: str | None = None,
                 prebuilt: Path | None = None, wait_specialised: bool = False) -> tuple[Runtime, Selection]:
    """The runtime ``runtime`` (``RUNTIMES``) at ``precision`` (``PRECISIONS``) for an eval-mode ``m2occ.model``, and how it
    was chosen (a named pair: ``Selection(how="asked")``, nothing measured; its exported graphs and OpenVINO's
    compiled models come from the cache and ``prebuilt`` as auto's do).

    With "auto" in either, the fastest measured of the candidates within the accuracy record ``accuracy``
    (``m2occ.model.inference.autoselect.choose``; without a record only fp32 eager qualifies, the reference).
    ``int8_ir``: the checkpoint's int8 record, when it has one; ``sha256``: the weights' checksum, the key
    of the choice's cache (None: nothing cached); ``prebuilt``: the checkpoint's stage graphs exported ahead of
    time (``checkpoint.graphs_dir``), read before the cache. The runtime returned specialises its graphs per view
    count in the background (``OpenVINOGraph.specialise_in_background``); ``wait_specialised``: return only once it
    has (what a measurement of the served graphs wants: ``m2occ accuracy``, the benchmarks).
    """
    device = str(device)
    resolve_runtime(runtime, device)
    resolve_precision(precision)
    model = model.to(device).eval()
    threads = compute_threads(threads)
    use_compute_threads(threads)  # torch computes the eager runtime and the glue between the graphs' stages
    if runtime != "auto" and precision != "auto":  # asked by name: nothing timed, but the graphs still cached
        check_runnable(runtime, precision, device, int8_ir)  # before anything is exported for it
        build = builder(model, device, threads, int8_ir, sha256, usable_cache(cache_dir, sha256), prebuilt)
        rt, sel = build(runtime, precision), Selection(runtime, precision, "asked", [], 0.0)
    else:
        rt, sel = choose(model, device, runtime, precision, threads, int8_ir, accuracy, cache_dir, sha256, prebuilt)
    specialise = getattr(rt, "specialise_in_background", None)
    if specialise is not None:  # the runtime that serves, never the candidates auto only timed
        thread = specialise()
        if wait_specialised:
            thread.join()
    return rt, sel
