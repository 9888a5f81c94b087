"""Batch scoring of recorded datasets, sharded and resumable: ``m2occ score`` and ``m2occ score-merge``.

A run scores every sample of a dataset (SurroundOcc/nuScenes layout or the synthetic benchmark)
under a list of settings (``--drop CAM,...`` = one setting; or a protocol of ``m2occ.model.evaluation.evaluate``, whose
masks it reproduces exactly, so the merged numbers equal ``m2occ eval``'s). Sample ``i`` belongs to
shard ``i % n``; ``--shard i/n`` defaults to Kubernetes' ``JOB_COMPLETION_INDEX`` and
``M2OCC_SHARDS`` (set it to the Job's completions), so an Indexed Job needs no per-pod arguments.

Outputs, all written atomically (temp file + fsync + rename; a pod killed at any moment leaves either
the old state or the new, never half a file):

* ``OUT/samples/<setting>/<token>.json`` — per sample and setting: the encoded grid (zstd, base64) and
  its sha256, per-view statuses, and, when the sample has ground truth, its confusion counts.
* ``OUT/index-<i>-of-<n>.json`` — per shard: the checkpoint, the settings, every sample's state
  (``ok`` / ``error`` with the message) and the summed counts per setting.

Resuming: a (sample, setting) whose output exists and verifies (JSON parses, grid decodes to its sha256,
same checkpoint and setting) is not scored again; its counts are read back. A bad sample (unreadable
image, corrupt label file, missing path) is recorded as an error in the index and the run goes on.

``score(opts, remote=...)`` sends the same images and calibration to a running service instead of
running the model in-process; the grids are the same. The remote backend is an argument (any object
with the ``RemoteBackend`` protocol); ``m2occ score --server URL | --grpc HOST:PORT`` takes the SDK's
(found through the ``m2occ.remote`` entry point, so this package never imports the SDK). It retries
overload with backoff; a sample is recorded as failed only once its retries are spent.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np
import torch
from tqdm import tqdm

from m2occ.model.data.atomic import TMP_SUFFIX, atomic_write_json
from m2occ.model.data.nuscenes import OccupancyDataset, SampleInfo, load_infos
from m2occ.model.data.provenance import recorded_path
from m2occ.model.errors import ConfigError, DataError, M2OccError
from m2occ.model.evaluation.evaluate import Setting, results_dict, sample_predictor, setting_mask, settings_for, write_reports
from m2occ.model.inference import checkpoint
from m2occ.model.jobs.options import ScoreOptions
from m2occ.model.network.config import ModelConfig
from m2occ.model.network.metrics import OccupancyMetrics
from m2occ.proto.codec import CodecError, encode, grid_from_json, grid_to_json


def parse_shard(spec: str) -> tuple[int, int]:
    if not spec:
        idx = os.environ.get("JOB_COMPLETION_INDEX")
        n = os.environ.get("M2OCC_SHARDS") or os.environ.get("JOB_COMPLETIONS")
        if idx is None:
            return 0, 1
        spec = f"{idx}/{n or 1}"
    try:
        i, n = (int(x) for x in spec.split("/"))
    except ValueError as exc:
        raise ConfigError("shard", f"expected i/n, got {spec!r}") from exc
    if n < 1 or not 0 <= i < n:
        raise ConfigError("shard", f"need 0 <= i < n, got {i}/{n}")
    return i, n


def run_settings(opts: ScoreOptions, cameras: list[str]) -> list[Setting]:
    if opts.drop and opts.protocol:
        raise ConfigError("drop", "give --drop or --protocol, not both")
    if opts.protocol:
        return settings_for(opts.protocol, cameras)
    drop = [c for c in opts.drop.split(",") if c]
    for c in drop:
        if c not in cameras:
            raise ConfigError("drop", f"unknown camera {c!r}; the model's rig is {cameras}")
    if not drop:
        return [Setting.full()]
    if len(drop) == 1:
        return [Setting.missing(drop[0])]
    return [Setting.drop(drop)]


def _safe(name: str) -> str:
    return name.replace(":", "_").replace("+", "-")


def _grid(labels: np.ndarray) -> dict:
    """A scored grid in the one JSON form of ``m2occ.proto.codec`` (zstd), with its sha256 to verify it by."""
    labels = np.ascontiguousarray(labels)
    return grid_to_json(encode(labels, "zstd"), labels.shape, "zstd",
                        sha256=hashlib.sha256(labels.tobytes()).hexdigest())


def read_verified(path: Path, sha: str, setting: str) -> dict | None:
    """The sample output at ``path`` if it is complete and belongs to this run, else None."""
    try:
        d = json.loads(path.read_text())
        g = d["grid"]
        grid = grid_from_json(g)
        if hashlib.sha256(grid.tobytes()).hexdigest() != g["sha256"]:
            return None
        if d["checkpoint_sha256"] != sha or d["setting"] != setting:
            return None
        return d
    except (OSError, ValueError, KeyError, TypeError, CodecError):
        return None


class _InProcess:
    def __init__(self, ckpt: checkpoint.LoadedCheckpoint, device: str, runtime: str, precision: str) -> None:
        self._predict, _, _ = sample_predictor(ckpt, device, runtime, precision)
        self.cfg = ckpt.config

    def predict(self, sample: dict, info: SampleInfo, masks: list[torch.Tensor]) -> list[tuple[np.ndarray, list]]:
        from m2occ.model.inference.predictor import view_results

        preds = self._predict(sample, masks)
        out = []
        for m, (labels, recon) in zip(masks, preds, strict=True):
            views = view_results(self.cfg, m.tolist(), recon.tolist(), sample["lidar2img"])
            out.append((labels.numpy(), [{"name": v.name, "status": v.status} for v in views]))
        return out

    def close(self) -> None:
        pass


@dataclass
class FrameCamera:
    """One camera of a frame sent to a remote service: the file's bytes (None = missing) and its calibration."""

    name: str
    image: bytes | None
    intrinsics: np.ndarray  # [3, 3]
    sensor2lidar: np.ndarray  # [4, 4]
    width: int
    height: int


@dataclass
class Frame:
    frame_id: str
    vehicle_id: str
    cameras: list[FrameCamera]


class RemoteBackend(Protocol):
    """What scoring through a running service needs; the SDK's ``m2occ.client.scoring.RemoteScorer`` is one.

    ``predict(frame)`` returns the labels uint8 [X, Y, Z] and the views as ``[{"name", "status"}]``; it
    retries overload itself and raises only once its retries are spent (the sample is then an error).
    """

    def predict(self, frame: Frame) -> tuple[np.ndarray, list[dict[str, str]]]: ...

    def close(self) -> None: ...


REMOTE_GROUP = "m2occ.remote"


def remote_backend(server: str | None = None, grpc: str | None = None, token: str | None = None) -> RemoteBackend:
    """The installed remote backend (entry point ``m2occ.remote`` / ``sdk``), talking REST or gRPC."""
    from importlib.metadata import entry_points

    eps = {ep.name: ep for ep in entry_points(group=REMOTE_GROUP)}
    if "sdk" not in eps:
        raise ConfigError("server", "scoring through a service needs the SDK: pip install m2occ-client")
    return eps["sdk"].load()(server=server, grpc=grpc, token=token)


class _Remote:
    """The same frames through a running service, ``batch_size`` requests in flight."""

    def __init__(self, backend: RemoteBackend, cfg: ModelConfig, batch_size: int) -> None:
        self.backend = backend
        self.cfg = cfg
        self.pool = ThreadPoolExecutor(max(1, batch_size))

    def predict(self, sample: dict, info: SampleInfo, masks: list[torch.Tensor]) -> list[tuple[np.ndarray, list]]:
        data = {}
        for name in self.cfg.camera_names:
            try:
                data[name] = Path(info.image_paths[name]).read_bytes()
            except (OSError, KeyError) as exc:
                raise DataError(f"{info.token}.{name}", f"cannot read image ({exc})") from exc

        def one(mask: torch.Tensor):
            cams = []
            for name, present in zip(self.cfg.camera_names, mask.tolist(), strict=True):
                c = info.rig.camera(name)
                cams.append(FrameCamera(name, data[name] if present else None, c.intrinsics, c.sensor2lidar,
                                        c.width, c.height))
            return self.backend.predict(Frame(info.token, "score", cams))

        return list(self.pool.map(one, masks))

    def close(self) -> None:
        self.pool.shutdown()
        self.backend.close()


def _remove_stale_temps(out: Path, settings: list[Setting], tokens: set[str]) -> None:
    """Delete temp files a killed run left for this shard's samples (no other shard writes those tokens)."""
    for s in settings:
        folder = out / "samples" / _safe(s.name)
        if not folder.is_dir():
            continue
        for p in folder.iterdir():
            if p.name.endswith(TMP_SUFFIX) and p.name.split(".json.", 1)[0] in tokens:
                p.unlink(missing_ok=True)


def _samples(ds: OccupancyDataset, indices: list[int], workers: int) -> Iterator[tuple[int, dict | Exception]]:
    """Load samples ahead in ``workers`` threads; a failing sample yields its exception."""

    def load(i: int):
        try:
            return i, ds.load(i)
        except (M2OccError, OSError, ValueError) as exc:
            return i, exc

    with ThreadPoolExecutor(max(1, workers)) as pool:
        futures = [pool.submit(load, i) for i in indices[: max(1, workers) * 2]]
        nxt = len(futures)
        k = 0
        while k < len(futures):
            yield futures[k].result()
            futures[k] = None  # free the sample
            if nxt < len(indices):
                futures.append(pool.submit(load, indices[nxt]))
                nxt += 1
            k += 1


def _resume(out: Path, infos: list[SampleInfo], mine: list[int], settings: list[Setting], sha: str,
            counts: dict[str, OccupancyMetrics]) -> tuple[dict[str, dict], dict[int, list[Setting]]]:
    """What a rerun keeps, per sample and setting: an output that exists and verifies is kept and its counts are
    read back into ``counts``. Returns (the records of the samples done, sample -> the settings it still needs)."""
    records: dict[str, dict] = {}
    pending: dict[int, list[Setting]] = {}
    for i in mine:
        tok = infos[i].token
        left = []
        for s in settings:
            d = read_verified(out / "samples" / _safe(s.name) / f"{tok}.json", sha, s.name)
            if d is None:
                left.append(s)
            elif d.get("counts"):
                counts[s.name].merge(OccupancyMetrics.from_state(d["counts"]))
        if left:
            pending[i] = left
        else:
            records[tok] = {"index": i, "status": "ok", "resumed": True}
    return records, pending


def _write_output(out: Path, s: Setting, i: int, tok: str, cams: list[str], mask: torch.Tensor, labels: np.ndarray,
                  views: list[dict], gt: torch.Tensor | None, sha: str, counts: dict[str, OccupancyMetrics]) -> None:
    """One sample's output under one setting (atomic), its confusion counts added to ``counts`` where it has labels."""
    per = None
    if gt is not None:
        met = OccupancyMetrics()
        met.update(labels, gt)
        counts[s.name].merge(met)
        per = met.state()
    atomic_write_json(out / "samples" / _safe(s.name) / f"{tok}.json", {
        "token": tok, "index": i, "setting": s.name,
        "missing": [c for c, x in zip(cams, mask.tolist(), strict=True) if not x],
        "views": views, "checkpoint_sha256": sha, "counts": per, "grid": _grid(labels),
    })


def score(opts: ScoreOptions, remote: RemoteBackend | None = None) -> Path:
    """Score one shard; returns the index path. With ``remote`` the frames go through a running service."""
    from m2occ.model.inference.predictor import default_checkpoint

    shard, n_shards = parse_shard(opts.shard)
    ck_path = Path(opts.checkpoint) if opts.checkpoint else default_checkpoint()
    ck = checkpoint.load(ck_path)
    cfg = ck.config
    cams = list(cfg.camera_names)
    settings = run_settings(opts, cams)
    data = Path(opts.data)
    info_path = data / f"infos_{opts.split}.pkl"
    if not info_path.is_file():
        raise DataError("data", f"{info_path}: no info file (expected the SurroundOcc layout)")
    infos = load_infos(info_path, data)
    ds = OccupancyDataset(infos, cfg)
    out = Path(opts.out)
    if opts.mcap:  # before any work: a bad folder is refused at once; shards then score whole scenes
        from m2occ.model.evaluation.recording import check_folder, scene_shards

        check_folder(opts.mcap)
        owner = scene_shards(infos, n_shards)
    else:
        owner = [i % n_shards for i in range(len(infos))]
    mine = [i for i in range(len(infos)) if owner[i] == shard]
    backend = (_Remote(remote, cfg, opts.batch_size) if remote is not None
               else _InProcess(ck, opts.device, opts.runtime, opts.precision))
    recordings: dict | None = None
    scoring_s = 0.0
    counts = {s.name: OccupancyMetrics() for s in settings}
    records, pending = _resume(out, infos, mine, settings, ck.sha256, counts)
    todo = list(pending)
    index_path = out / f"index-{shard}-of-{n_shards}.json"
    _remove_stale_temps(out, settings, {infos[i].token for i in mine})
    t0 = time.perf_counter()
    bar = tqdm(total=len(mine), initial=len(mine) - len(todo), desc=f"score shard {shard}/{n_shards}",
               unit="sample", disable=not opts.progress)
    try:
        for i, sample in _samples(ds, todo, opts.workers):
            tok = infos[i].token
            if isinstance(sample, Exception):
                records[tok] = {"index": i, "status": "error", "error": str(sample)}
                bar.update()
                continue
            todo_settings = pending[i]
            try:
                masks = [setting_mask(s, cams, i, opts.seed) for s in todo_settings]
                preds = backend.predict(sample, infos[i], masks)
            except Exception as exc:  # one bad sample (or one failed request) must not stop the run
                records[tok] = {"index": i, "status": "error", "error": f"{type(exc).__name__}: {exc}"}
                bar.update()
                continue
            for s, m, (labels, views) in zip(todo_settings, masks, preds, strict=True):
                _write_output(out, s, i, tok, cams, m, labels, views, sample.get("labels"), ck.sha256, counts)
            records[tok] = {"index": i, "status": "ok"}
            bar.update()
            elapsed = time.perf_counter() - t0
            bar.set_postfix(rate=f"{(len(records)) / max(elapsed, 1e-9):.2f}/s")
        bar.close()
        scoring_s = time.perf_counter() - t0
        if opts.mcap:
            recordings = _record(opts, ds, mine, settings, out, ck, ck_path)
    finally:
        bar.close()
        backend.close()
        atomic_write_json(index_path, {
            "shard": shard, "shards": n_shards, "checkpoint": recorded_path(ck_path), "checkpoint_sha256": ck.sha256,
            "variant": ck.variant, "config": cfg.name, "model_config": cfg.to_dict(), "data": recorded_path(data),
            "split": opts.split,
            "settings": [s.__dict__ for s in settings], "n_samples": len(infos), "seed": opts.seed,
            "samples": dict(sorted(records.items(), key=lambda kv: kv[1]["index"])),
            "counts": {k: v.state() for k, v in counts.items()},
            "complete": len(records) == len(mine), "shard_by": "scene" if opts.mcap else "sample",
            "scoring_seconds": round(scoring_s, 3), "recordings": recordings,
        })
    return index_path


def _record(opts: ScoreOptions, ds: OccupancyDataset, mine: list[int], settings: list[Setting], out: Path,
            ck: checkpoint.LoadedCheckpoint, ck_path: Path) -> dict:
    """This shard's recordings (``m2occ.model.evaluation.recording``), from the outputs it verified."""
    from m2occ.model.evaluation.recording import RecordingJob, scenes_of, write_recordings

    mine_set = set(mine)
    scenes = {s: idx for s, idx in scenes_of(ds.infos).items() if idx[0] in mine_set}
    job = RecordingJob(Path(opts.mcap), out / "samples", ds, ck_path.stem, ck.sha256)

    def read_output(i: int, setting: str) -> dict | None:
        return read_verified(out / "samples" / _safe(setting) / f"{ds.infos[i].token}.json", ck.sha256, setting)

    return write_recordings(job, scenes, [s.name for s in settings], {s.name: _safe(s.name) for s in settings},
                            read_output, opts.progress)


def merge(out: str | Path, dirs: list[str | Path] | None = None) -> tuple[dict, list[str]]:
    """Sum the shard indexes of a run into the results of ``m2occ eval``, written to ``out``: (the results, the
    names of the files written)."""
    out = Path(out)
    paths = sorted(p for d in (dirs or [out]) for p in Path(d).glob("index-*-of-*.json"))
    if not paths:
        raise DataError("out", f"no index-*-of-*.json under {[str(d) for d in (dirs or [out])]}")
    idx = [json.loads(p.read_text()) for p in paths]
    first = idx[0]
    n = first["shards"]
    for d, p in zip(idx, paths, strict=True):
        for key in ("checkpoint_sha256", "shards", "settings", "data", "split", "seed", "shard_by"):
            if d.get(key, "sample") != first.get(key, "sample"):  # indexes from before shard_by split by sample
                raise DataError(str(p), f"{key} differs from {paths[0].name}: not the same run")
    got = sorted(d["shard"] for d in idx)
    if got != list(range(n)):
        raise DataError("out", f"shards present {got}, expected 0..{n - 1}")
    settings = [Setting.from_dict(s) for s in first["settings"]]
    metrics = {s.name: OccupancyMetrics() for s in settings}
    errors = {}
    for d in idx:
        for s in settings:
            metrics[s.name].merge(OccupancyMetrics.from_state(d["counts"][s.name]))
        errors.update({t: r["error"] for t, r in d["samples"].items() if r["status"] == "error"})
    # the index carries the config (its checkpoint is named, not located: m2occ.model.data.provenance); an index written
    # before it did names a checkpoint file to read it from
    if "model_config" in first:
        cfg = ModelConfig.from_dict(first["model_config"])
    else:
        ck = checkpoint.read_sidecar(first["checkpoint"]) if Path(first["checkpoint"]).is_file() else {}
        cfg = ModelConfig.from_dict(ck["config"]) if ck else None
    res = results_dict(first["checkpoint"], first["data"], first["variant"], first["checkpoint_sha256"], settings,
                       metrics, cfg) if cfg else None
    if res is None:
        raise DataError("checkpoint", f"{first['checkpoint']}: needed for the config of the report")
    res["shards"] = n
    res["errors"] = errors
    return res, write_reports(res, out)
