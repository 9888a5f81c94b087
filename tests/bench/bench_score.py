"""Benchmark: ``m2occ score`` samples per second in-process vs against a local server (REST and gRPC).

Same dataset, same checkpoint (default: the shipped model), same setting (CAM_BACK missing), one run;
the server is a subprocess on 127.0.0.1 with the same torch thread count.

    .venv/bin/python -m tests.bench.bench_score --data data-cache/synth [--n 30] [--threads 2]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="dataset with infos_val.pkl")
    ap.add_argument("--n", type=int, default=30, help="samples (the first N of the split)")
    ap.add_argument("--checkpoint", default=None)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()

    import pickle

    import torch

    from m2occ.model.evaluation.score import ScoreOptions, score
    from m2occ.model.predictor import default_checkpoint
    from tests.integration.server_helpers import Server

    torch.set_num_threads(args.threads)
    ckpt = args.checkpoint or str(default_checkpoint())
    work = Path(tempfile.mkdtemp())
    data = work / "data"
    shutil.copytree(args.data, data, ignore=shutil.ignore_patterns("infos_*.pkl"))
    infos = pickle.loads((Path(args.data) / "infos_val.pkl").read_bytes())
    infos["infos"] = infos["infos"][: args.n]
    (data / "infos_val.pkl").write_bytes(pickle.dumps(infos))

    def run(name: str, **kw) -> float:
        t = time.perf_counter()
        score(ScoreOptions(data=str(data), out=str(work / name), checkpoint=ckpt, drop="CAM_BACK", progress=False,
                           **kw))
        return args.n / (time.perf_counter() - t)

    rates = {"in-process": run("local")}
    with Server(Path(ckpt), "--threads", str(args.threads)) as s:
        rates["server REST"] = run("rest", server=s.url, batch_size=2)
        rates["server gRPC"] = run("grpc", grpc=s.grpc_target, batch_size=2)
    print(f"\n{args.n} samples, CAM_BACK missing, checkpoint {Path(ckpt).name}, {args.threads} threads\n")
    print("| path | samples/s | / in-process |")
    print("|---|---|---|")
    for k, v in rates.items():
        print(f"| {k} | {v:.2f} | {v / rates['in-process']:.2f} |")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
