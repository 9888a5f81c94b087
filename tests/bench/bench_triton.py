"""Benchmark: our service against a real Triton Inference Server, same model, same runtime, same frame, same client.

Triton is NVIDIA's ``tritonserver`` as ``nvidia-pytriton`` bundles it (Python backend, dynamic batcher),
running ``m2occ export``'s ONNX graph in ONNX Runtime fp32 (``--batch`` requests batched per call, the
batcher waiting up to ``--batch-wait-us``); ours is ``m2occ serve --runtime onnxruntime`` on the same
graph. Both are driven over the Open Inference Protocol (HTTP, binary tensors) by the same stock
``tritonclient`` with the real nuScenes frame (images UINT8 [6,3,H,W] at the model's input size, its
lidar2img, CAM_BACK missing): 1-client latency (median of --requests) and goodput with 16 clients
(successful inferences per second over --seconds; a refused request is retried after its Retry-After).
Reported, never asserted. Needs scripts/setup_triton.sh (.venv-triton, made with /usr/bin/python3.11:
PyTriton's Python-backend stub links Debian's libpython3.11) and .venv-oip (scripts/setup.sh).

    .venv/bin/python -m tests.bench.bench_triton [--seconds 20] [--threads 2]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

TRITON_SERVER = r"""
import sys, numpy as np, onnxruntime as ort
from pytriton.decorators import batch
from pytriton.model_config import DynamicBatcher, ModelConfig, Tensor
from pytriton.triton import Triton, TritonConfig
onnx, http_port, grpc_port, threads, max_batch, wait_us = sys.argv[1], *map(int, sys.argv[2:7])
opts = ort.SessionOptions(); opts.intra_op_num_threads = threads; opts.log_severity_level = 3  # noqa: E702
sess = ort.InferenceSession(onnx, opts, providers=["CPUExecutionProvider"])
shapes = {i.name: i.shape[1:] for i in sess.get_inputs()}
out_shape = sess.get_outputs()[0].shape[1:]

@batch
def infer(images, lidar2img, view_mask):
    labels, conf = sess.run(None, {"images": images, "lidar2img": lidar2img, "view_mask": view_mask})
    return {"labels": labels, "confidence": conf}

cfg = TritonConfig(http_port=http_port, grpc_port=grpc_port, metrics_port=0, log_verbose=0)
with Triton(config=cfg) as triton:
    triton.bind(model_name="m2occ", infer_func=infer,
                inputs=[Tensor(name="images", dtype=np.uint8, shape=tuple(shapes["images"])),
                        Tensor(name="lidar2img", dtype=np.float32, shape=tuple(shapes["lidar2img"])),
                        Tensor(name="view_mask", dtype=np.bool_, shape=tuple(shapes["view_mask"]))],
                outputs=[Tensor(name="labels", dtype=np.uint8, shape=tuple(out_shape)),
                         Tensor(name="confidence", dtype=np.uint8, shape=tuple(out_shape))],
                config=ModelConfig(max_batch_size=max_batch,
                                   batcher=DynamicBatcher(max_queue_delay_microseconds=wait_us)),
                strict=True)
    print("TRITON READY", flush=True)
    triton.serve()
"""

CLIENT = r"""
import json, sys, threading, time, numpy as np
import tritonclient.http as http
url, frame, requests, clients, seconds = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
batched = sys.argv[6] == "1"  # Triton with max_batch_size > 0 takes [1, ...]; our OIP metadata has no batch dimension
z = {k: (v if batched else v[0]) for k, v in np.load(frame).items()}
def call(c):
    ins = []
    for name, dt in (("images", "UINT8"), ("lidar2img", "FP32"), ("view_mask", "BOOL")):
        t = http.InferInput(name, list(z[name].shape), dt); t.set_data_from_numpy(z[name], binary_data=True); ins.append(t)
    outs = [http.InferRequestedOutput("labels", binary_data=True)]
    while True:
        try:
            return c.infer("m2occ", ins, outputs=outs).as_numpy("labels")
        except Exception as exc:  # overload: our service answers 429; wait a little and try again
            if "429" in str(exc) or "503" in str(exc) or "Retry" in str(exc):
                time.sleep(0.05); continue
            raise
c = http.InferenceServerClient(url, concurrency=1, network_timeout=300)
labels = call(c)
ts = []
for _ in range(requests):
    t = time.perf_counter(); call(c); ts.append(time.perf_counter() - t)
ts.sort()
done = [0] * clients
stop = time.perf_counter() + seconds
def worker(i):
    cc = http.InferenceServerClient(url, concurrency=1, network_timeout=300)
    while time.perf_counter() < stop:
        call(cc); done[i] += 1
t0 = time.perf_counter()
th = [threading.Thread(target=worker, args=(i,)) for i in range(clients)]
[t.start() for t in th]; [t.join() for t in th]
elapsed = time.perf_counter() - t0
np.save(frame + ".labels.npy", labels.reshape(labels.shape[-3:]))
print(json.dumps({"latency_ms": ts[len(ts) // 2] * 1e3, "p90_ms": ts[int(len(ts) * 0.9)] * 1e3,
                  "goodput": sum(done) / elapsed, "clients": clients}))
"""


def _wait_line(proc: subprocess.Popen, marker: str, timeout: float) -> None:
    end = time.time() + timeout
    while time.time() < end:
        line = proc.stdout.readline()
        if marker in line:
            return
        if not line and proc.poll() is not None:
            raise RuntimeError(f"exited {proc.returncode} before {marker!r}")
    raise RuntimeError(f"no {marker!r} within {timeout} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=20)
    ap.add_argument("--requests", type=int, default=15)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--batch", type=int, default=4)
    ap.add_argument("--batch-wait-us", type=int, default=2000)
    ap.add_argument("--json", help="also write the rows here")
    args = ap.parse_args()
    import numpy as np

    from m2occ.model.inference.export import export_onnx
    from m2occ.model.predictor import Predictor
    from tests.bench.real_frame import real_frame
    from tests.integration.server_helpers import Server, free_port

    triton_py, oip_py = REPO / ".venv-triton" / "bin" / "python", REPO / ".venv-oip" / "bin" / "python"
    for py, how in ((triton_py, "bash scripts/setup_triton.sh"), (oip_py, "bash scripts/setup.sh")):
        if not py.is_file():
            sys.exit(f"bench_triton: {py} is missing ({how})")
    p = Predictor.load()
    images, l2i, names = real_frame(p)
    mask = np.ones((1, len(names)), bool)
    mask[0, names.index("CAM_BACK")] = False
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        frame = Path(tmp) / "frame.npz"
        np.savez(frame, images=images.numpy(), lidar2img=l2i.numpy(), view_mask=mask)
        onnx = export_onnx(p.model, Path(tmp) / "m2occ.onnx")

        def drive(url: str, batched: bool) -> dict:
            out = subprocess.run([str(oip_py), "-c", CLIENT, url, str(frame), str(args.requests), "16",
                                  str(args.seconds), "1" if batched else "0"], capture_output=True, text=True)
            if out.returncode != 0:
                raise RuntimeError(f"client failed: {out.stderr.strip()[-1500:]}")
            return json.loads(out.stdout.strip().splitlines()[-1])

        http_port, grpc_port = free_port(), free_port()
        env = {**os.environ, "OMP_NUM_THREADS": str(args.threads)}
        triton = subprocess.Popen([str(triton_py), "-c", TRITON_SERVER, str(onnx), str(http_port), str(grpc_port),
                                   str(args.threads), str(args.batch), str(args.batch_wait_us)],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        try:
            _wait_line(triton, "TRITON READY", 180)
            time.sleep(2)  # PyTriton prints before tritonserver has loaded the model: the client retries too
            r = drive(f"127.0.0.1:{http_port}", True)
            rows.append({"server": f"Triton (PyTriton {args.batch}-batch, ONNX Runtime)", **r})
            triton_labels = np.load(str(frame) + ".labels.npy")
        finally:
            triton.terminate()
            triton.wait(30)
        with Server(None, "--runtime", "onnxruntime", "--threads", str(args.threads), "--queue-size", "16") as ours:
            r = drive(ours.url.removeprefix("http://"), False)
            rows.append({"server": "m2occ serve (ONNX Runtime)", **r})
            ours_labels = np.load(str(frame) + ".labels.npy")
    agree = float((triton_labels == ours_labels).mean())
    print(f"\nreal nuScenes frame (CAM_BACK missing), {args.threads} threads each, same tritonclient (HTTP, binary)\n")
    print("| server | 1-client latency ms (median) | p90 ms | goodput, 16 clients (frames/s) |")
    print("|---|---|---|---|")
    for r in rows:
        print(f"| {r['server']} | {r['latency_ms']:.0f} | {r['p90_ms']:.0f} | {r['goodput']:.2f} |")
    print(f"\nours / Triton: latency {rows[1]['latency_ms'] / rows[0]['latency_ms']:.2f}x, "
          f"goodput {rows[1]['goodput'] / rows[0]['goodput']:.2f}x; labels equal on {100 * agree:.2f} % of voxels")
    if args.json:
        Path(args.json).write_text(json.dumps({"rows": rows, "agreement": agree}, indent=1))


if __name__ == "__main__":
    main()
