"""Compare our ``paper`` network with SurroundOcc's own code on the same random weights and the real samples.

    .venv/bin/python scripts/reference/compare_surroundocc.py --seed 0

1. SurroundOcc's side (``surroundocc_oracle.py``, in the reference environment of ``surroundocc_env.sh``): its
   published config built by its own code, random weights seeded by ``--seed``, saved in its checkpoint format, run
   in eval mode on both real nuScenes samples of ``../shared/data``; its four outputs and the decoded images saved.
2. Ours (this venv): ``m2occ convert surroundocc`` of that checkpoint, loaded as the service loads it, run on the same
   decoded pixels and calibration.
3. For each sample and output level: max |ours - theirs|, that as a share of max |their logit| (target <= 1e-3), and
   the argmax agreement over voxels (target >= 99.9 %), beside the noise floor: SurroundOcc's code against itself
   with 1e-5 of noise on its input, same weights (a comparison cannot be sharper than that; ours should sit at
   it). Exit 1 when a target is missed.

Which DCNv2 SurroundOcc's side ran is read from the oracle's own ``oracle.json``: mmcv-full's compiled op, or
torchvision's shim only when asked (``--dcn torchvision``; with the shim the DCN is equal on both sides by
construction, so the table says so); an oracle folder made with the shim is refused without it.

``--served`` then runs our side as a user does, for each runtime ``auto`` serves a converted checkpoint from on a CPU
without native bf16 (``SERVED``: fp32 eager, OpenVINO and ONNX Runtime; ``--served-runtimes`` narrows it): ``m2occ
serve --checkpoint
CONVERTED`` on 127.0.0.1, each sample's JPEG files and calibration sent by the SDK (``m2occ.client``), so the frame
goes through the service's own decoder, ``network_image`` and padding; the served labels against SurroundOcc's
finest level (argmax), beside its noise floor's labels against it.

``--fixture`` runs the same at the CI fixture's reduced size (a ResNet-50 of width 16, fewer layers, a 40x40x8 grid,
the images scaled by 0.2) and writes it under ``tests/fixtures/surroundocc_small/`` (the weights in SurroundOcc's
format, our config, the inputs and its outputs), plus the published config's key/shape manifest
``tests/fixtures/surroundocc_manifest.json``: what ``tests/unit/test_surroundocc_convert.py`` checks without the
reference environment.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from m2occ.model.data.nuscenes import normalize_and_pad
from m2occ.model.inference import checkpoint
from m2occ.model.inference.convert import convert_surroundocc
from m2occ.model.network.config import MMRConfig, ModelConfig, get_config

ROOT = Path(__file__).resolve().parents[2]

SAMPLES = ("scene-0061_ca9a282c_mmdet3d-demo", "scene-0916_b5989651_mini-val")
FIXTURE = ROOT / "tests" / "fixtures" / "surroundocc_small"
MANIFEST = ROOT / "tests" / "fixtures" / "surroundocc_manifest.json"
FIXTURE_SCALE = 0.2
MAX_REL = 1e-3
MIN_AGREEMENT = 0.999


def fixture_config() -> ModelConfig:
    """Our side of the oracle's reduced network (``surroundocc_oracle.model_config(reduced=True)``)."""
    return ModelConfig(
        name="surroundocc-fixture", backbone_style="surroundocc", lifting_style="surroundocc", input_fit="pad",
        image_height=192, image_width=320, backbone_depth=50, backbone_width=16, fpn_channels=64,
        volume_sizes=((20, 20, 4), (10, 10, 2), (5, 5, 1)), volume_dims=(32, 64, 128), encoder_layers=(2, 1, 1),
        num_points=(8, 2, 4), num_heads=8, out_dim=16, mmr=MMRConfig(dim=32, blocks=1, heads=2, mlp_ratio=2.0))


def network_inputs(inputs: dict[str, np.ndarray], image_size: tuple[int, int]) -> tuple[torch.Tensor, torch.Tensor]:
    """The oracle's decoded BGR images [N, h, w, 3] -> our input [1, N, 3, H, W] (ImageNet-normalised RGB, padded
    at the bottom/right with 0, as ``input_fit="pad"``), and lidar2img [1, N, 4, 4]."""
    rgb = torch.from_numpy(np.ascontiguousarray(inputs["images_bgr"][..., ::-1])).permute(0, 3, 1, 2)
    return normalize_and_pad(rgb, image_size)[None], torch.from_numpy(inputs["lidar2img"]).float()[None]


def level_agreement(a: torch.Tensor, t: torch.Tensor) -> dict:
    """One output level [C, X, Y, Z] against theirs ``t``: max |delta|, max |their logit|, their ratio, argmax
    agreement over voxels."""
    assert a.shape == t.shape, f"{tuple(a.shape)} against their {tuple(t.shape)}"
    delta, peak = float((a - t).abs().max()), float(t.abs().max())
    return {"shape": list(t.shape), "max_abs_delta": delta, "max_abs_logit": peak, "rel": delta / peak,
            "argmax_agreement": float((a.argmax(0) == t.argmax(0)).float().mean())}


def compare(model: torch.nn.Module, cfg: ModelConfig, inputs: dict, theirs: dict,
            noisy: dict | None = None) -> list[dict]:
    """Per output level (coarse to fine): ours against theirs (``level_agreement``), and beside it under "floor"
    their noise-floor run against theirs (``noisy``: the oracle's ``outputs_noisy_*``; None: not measured)."""
    images, l2i = network_inputs(inputs, cfg.image_size)
    assert tuple(inputs["padded_shape"]) == cfg.image_size, (inputs["padded_shape"], cfg.image_size)
    with torch.no_grad():
        ours = model(images, l2i, torch.ones(1, len(cfg.camera_names), dtype=torch.bool))["aux_logits"]
    rows = []
    for i, o in enumerate(ours):
        t = torch.from_numpy(theirs[f"level{i}"])
        row = {"level": i, **level_agreement(o[0], t)}
        if noisy is not None:
            row["floor"] = level_agreement(torch.from_numpy(noisy[f"level{i}"]), t)
        rows.append(row)
    return rows


def oracle_dcn(work: Path, shim_asked: bool) -> str:
    """Which DCNv2 the oracle ran (its ``oracle.json``); exits 2 on an oracle folder without that record, or one
    made with the shim when the shim was not asked for."""
    record = work / "oracle.json"
    if not record.is_file():
        sys.exit(f"compare: {work} has no oracle.json (an older oracle's output): run the oracle again")
    info = json.loads(record.read_text())
    if info["shim"] and not shim_asked:
        sys.exit(f"compare: the oracle in {work} ran torchvision's DCN shim ({info['dcn']}), which makes the DCN "
                 "equal on both sides by construction; pass --dcn torchvision to accept that")
    return info["dcn"]


def cpu_name() -> str:
    from m2occ.model.inference.capabilities import cpu_model

    return cpu_model()


def markdown(report: list[dict], args: argparse.Namespace, cpu: str, day: str, dcn: str) -> str:
    """The comparison as a Markdown table (what ``results/surroundocc/README.md`` holds)."""
    size = "the CI fixture's reduced network" if args.fixture else "the published config (ResNet-101-DCN, 200x200x16)"
    lines = [f"SurroundOcc's own code vs ours after `m2occ convert surroundocc`, {size}, random weights seeded {args.seed} "
             f"(DCNv2 on its side, as its oracle.json says: {dcn}), fp32, eval mode, both real nuScenes samples; {cpu}, "
             f"{day}. Targets: max |d| <= {MAX_REL:g} x max |their logit|, argmax agreement >= "
             f"{100 * MIN_AGREEMENT:g} %. The floor: SurroundOcc's code against itself with 1e-5 input noise.", "",
             "| sample | level | shape | max abs delta | max abs logit | ratio | argmax agreement | floor: ratio | "
             "floor: agreement |", "|---|---|---|---|---|---|---|---|---|"]
    for r in report:
        for lv in r["levels"]:
            fl = lv.get("floor")
            floor = f"{fl['rel']:.1e} | {100 * fl['argmax_agreement']:.4f} %" if fl else "- | -"
            lines.append(f"| {r['sample']} | {lv['level']} | {tuple(lv['shape'])} | {lv['max_abs_delta']:.2e} | "
                         f"{lv['max_abs_logit']:.3f} | {lv['rel']:.1e} | {100 * lv['argmax_agreement']:.4f} % | "
                         f"{floor} |")
    cmd = "scripts/reference/compare_surroundocc.py --seed " + str(args.seed) + (" --fixture" if args.fixture else "")
    return "\n".join(lines) + f"\n\nMade by `.venv/bin/python {cmd}`.\n"


SERVED = ("eager", "openvino", "onnxruntime")  # fp32 each: what auto chooses from for a converted checkpoint


def serve(ckpt: Path, runtime: str, precision: str, work: Path) -> tuple[subprocess.Popen, str]:
    """``m2occ serve`` of ``ckpt`` on 127.0.0.1 (free ports, Zenoh off, its cache in ``work``), once ready; its URL."""
    import httpx

    log = work / f"serve-{runtime}-{precision}.log"
    cmd = [sys.executable, "-m", "m2occ.cli", "serve", "--checkpoint", str(ckpt), "--runtime", runtime, "--precision",
           precision, "--host", "127.0.0.1", "--http-port", "0", "--grpc-port", "0", "--no-zenoh"]
    proc = subprocess.Popen(cmd, stdout=log.open("w"), stderr=subprocess.STDOUT,
                            env={**os.environ, "M2OCC_CACHE_DIR": str(work / "cache")})
    deadline = time.time() + 1800
    url = ""
    while time.time() < deadline and proc.poll() is None:
        m = re.search(r"m2occ serve: http (http://127\.0\.0\.1:\d+)", log.read_text())
        if m:
            url = m.group(1)
            try:
                if httpx.get(url + "/readyz", timeout=5).status_code == 200:
                    return proc, url
            except httpx.HTTPError:
                pass
        time.sleep(1)
    proc.kill()
    sys.exit(f"compare: m2occ serve --runtime {runtime} did not get ready: {log.read_text()[-2000:]}")


def served(ckpt: Path, args: argparse.Namespace, work: Path) -> list[dict]:
    """Per runtime of ``--served-runtimes`` and sample: the served labels against SurroundOcc's finest level, and its noise
    floor's labels against it (argmax agreement over voxels)."""
    from m2occ.client import Client, request_from_folder

    # their finest level's labels and their noise floor's, per sample: read once for every runtime
    labels = {s: (np.load(work / f"outputs_{s}.npz")["level3"].argmax(0),
                  np.load(work / f"outputs_noisy_{s}.npz")["level3"].argmax(0)) for s in SAMPLES}
    rows = []
    precision = "fp32"
    for runtime in args.served_runtimes:
        t0 = time.perf_counter()
        proc, url = serve(ckpt, runtime, precision, work)
        ready_s = time.perf_counter() - t0
        try:
            with Client(url, timeout=1800, retry=None) as client:
                for s in SAMPLES:
                    theirs, floor = labels[s]
                    t = time.perf_counter()
                    got = client.predict(request_from_folder(Path(args.data) / s, vehicle_id="compare"))
                    rows.append({"sample": s, "runtime": f"{runtime}/{precision}", "ready_s": ready_s,
                                 "request_s": time.perf_counter() - t,
                                 "agreement": float((got.labels == theirs).mean()),
                                 "floor": float((floor == theirs).mean())})
                    r = rows[-1]
                    print(f"  served {r['runtime']} {s}: {100 * r['agreement']:.4f} % of SurroundOcc's labels "
                          f"(its floor {100 * r['floor']:.4f} %), {r['request_s']:.0f} s", flush=True)
        finally:
            proc.terminate()
            proc.wait(120)
    return rows


def served_markdown(rows: list[dict]) -> str:
    lines = ["Served: `m2occ serve --checkpoint CONVERTED` and the SDK, each sample's JPEGs and calibration as a user "
             "sends them; the labels against SurroundOcc's finest level.", "",
             "| sample | served by | agreement with SurroundOcc's labels | its noise floor | below the floor | "
             "request s |", "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['sample']} | {r['runtime']} | {100 * r['agreement']:.4f} % | {100 * r['floor']:.4f} % | "
                     f"{100 * (r['floor'] - r['agreement']):.4f} % | {r['request_s']:.0f} |")
    return "\n".join(lines) + "\n"


def run_oracle(args: argparse.Namespace, out: Path) -> None:
    py = Path(args.env) / "bin" / "python"
    if not py.is_file():
        sys.exit(f"compare: no reference environment at {args.env}: run scripts/reference/surroundocc_env.sh first")
    cmd = [str(py), str(ROOT / "scripts/reference/surroundocc_oracle.py"), "--reference", args.reference,
           "--seed", str(args.seed), "--out", str(out), "--dcn", args.dcn,
           "--samples", *[str(Path(args.data) / s) for s in SAMPLES]]
    if args.fixture:
        cmd += ["--reduced", "--scale", str(FIXTURE_SCALE), "--manifest", str(out / "manifest.json")]
    print("compare: running SurroundOcc's code:", " ".join(cmd[1:3]), "...", flush=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    subprocess.run(cmd, check=True, env=env)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=0, help="seed of SurroundOcc's random weights (any)")
    ap.add_argument("--fixture", action="store_true", help="the reduced network; write the CI fixture and manifest")
    ap.add_argument("--data", default=str(ROOT.parent / "shared/data/nuscenes-sample"))
    ap.add_argument("--reference", default=str(ROOT.parent / "shared/reference/surroundocc"))
    ap.add_argument("--env", default=str(ROOT / ".venv-surroundocc"), help="the reference environment")
    ap.add_argument("--dcn", choices=["mmcv", "torchvision"], default="mmcv",
                    help="SurroundOcc's DCNv2: mmcv-full's compiled op (default; the oracle refuses to run without "
                    "it) or torchvision's shim, only when asked (the DCN is then equal on both sides by construction)")
    ap.add_argument("--served", action="store_true",
                    help="also through m2occ serve and the SDK (fp32 eager, OpenVINO, ONNX Runtime; minutes each)")
    ap.add_argument("--served-runtimes", nargs="+", choices=SERVED, default=list(SERVED),
                    help="the runtimes --served serves, fp32 each (default all three)")
    ap.add_argument("--oracle-out", default=None, help="reuse (or keep) the oracle's files in this folder")
    ap.add_argument("--json", default=None, help="also write the table here")
    ap.add_argument("--markdown", default=None, help="also write the table as Markdown here")
    args = ap.parse_args()
    torch.set_num_threads(os.cpu_count() or 2)
    work = Path(args.oracle_out) if args.oracle_out else Path(tempfile.mkdtemp(prefix="surroundocc-oracle-"))
    if not (work / "surroundocc.pth").is_file():
        run_oracle(args, work)
    dcn = oracle_dcn(work, args.dcn == "torchvision")
    print(f"compare: SurroundOcc's DCNv2 (its oracle.json): {dcn}", flush=True)
    cfg = fixture_config() if args.fixture else get_config("paper")
    t0 = time.perf_counter()
    converted = work / "converted.safetensors"
    meta = convert_surroundocc(work / "surroundocc.pth", converted, cfg, "mmr_fmm")
    loaded = checkpoint.load(converted)
    print(f"compare: converted ({len(meta['keys']['mapped'])} mapped, {len(meta['keys']['dropped'])} dropped, "
          f"{len(meta['keys']['new'])} new) and loaded in {time.perf_counter() - t0:.1f} s", flush=True)
    report, ok = [], True
    for s in SAMPLES:
        inputs = dict(np.load(work / f"inputs_{s}.npz"))
        theirs = dict(np.load(work / f"outputs_{s}.npz"))
        noisy_file = work / f"outputs_noisy_{s}.npz"
        noisy = dict(np.load(noisy_file)) if noisy_file.is_file() else None
        t0 = time.perf_counter()
        rows = compare(loaded.model, cfg, inputs, theirs, noisy)
        print(f"{s} (ours {time.perf_counter() - t0:.1f} s)")
        for r in rows:
            good = r["rel"] <= MAX_REL and r["argmax_agreement"] >= MIN_AGREEMENT
            ok &= good
            floor = r.get("floor")
            beside = (f"  floor: ratio {floor['rel']:.2e} argmax {100 * floor['argmax_agreement']:.4f} %" if floor
                      else "")
            print(f"  level {r['level']} {str(tuple(r['shape'])):22s} max|d| {r['max_abs_delta']:.3e}  "
                  f"max|logit| {r['max_abs_logit']:.3e}  ratio {r['rel']:.2e} (<= {MAX_REL:g})  "
                  f"argmax {100 * r['argmax_agreement']:.4f} % (>= {100 * MIN_AGREEMENT:g})  {'ok' if good else 'MISS'}"
                  f"{beside}")
        report.append({"sample": s, "levels": rows})
    serving = served(converted, args, work) if args.served else []
    if args.json:
        Path(args.json).write_text(json.dumps({"seed": args.seed, "fixture": args.fixture, "dcn": dcn,
                                               "samples": report, "served": serving}, indent=1) + "\n")
    if args.markdown:
        text = markdown(report, args, cpu_name(), time.strftime("%Y-%m-%d"), dcn)
        Path(args.markdown).write_text(text + ("\n" + served_markdown(serving) if serving else ""))
    if args.fixture and ok:
        FIXTURE.mkdir(parents=True, exist_ok=True)
        names = ["surroundocc.pth", "oracle.json"] + [f"{k}_{s}.npz" for s in SAMPLES for k in ("inputs", "outputs")]
        for name in names:
            shutil.copyfile(work / name, FIXTURE / name)
        for s in SAMPLES:  # the noise-floor run's labels alone (what the test compares; a tenth of its logits' size)
            noisy = np.load(work / f"outputs_noisy_{s}.npz")
            np.savez_compressed(FIXTURE / f"floor_labels_{s}.npz",
                                **{k: noisy[k].argmax(0).astype(np.uint8) for k in noisy.files})
        (FIXTURE / "config.json").write_text(json.dumps(cfg.to_dict(), indent=1, sort_keys=True) + "\n")
        shutil.copyfile(work / "manifest.json", MANIFEST)
        size = sum(p.stat().st_size for p in FIXTURE.iterdir())
        print(f"compare: fixture written to {FIXTURE.relative_to(ROOT)} ({size / 1e6:.1f} MB) and "
              f"{MANIFEST.relative_to(ROOT)}")
    print("compare: all levels within the targets" if ok else "compare: a target was missed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
