"""Benchmark: what tracing costs a request — tracing off vs on (OTLP to a real receiver), in one run.

Three servers of the same checkpoint on 127.0.0.1, started side by side: two with tracing off (A and B: their
difference is the noise floor of this machine) and one exporting every span to an OTLP/gRPC receiver run
here (the collector's TraceService). Requests go one at a time, round-robin over the three (REST and gRPC,
the real nuScenes frame with CAM_BACK missing), so drift hits each alike; every server's threads share CPU 0
and this client runs on the others, so no server is favoured by where it was scheduled. Reported: median end-to-end
latency per server and transport, and the ratios on / off-A and off-B / off-A. Targets: off
costs nothing measurable (the off path is one ``is None`` test per request), on adds <= 2 %.

    .venv/bin/python -m tests.bench.bench_tracing [--checkpoint C] [--rounds 40] [--threads 1]
"""

from __future__ import annotations

import argparse
import os
import statistics
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

SAMPLE = REPO.parent / "shared" / "data" / "nuscenes-sample" / "scene-0061_ca9a282c_mmdet3d-demo"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", default=None, help="default: the shipped model")
    ap.add_argument("--rounds", type=int, default=40, help="requests per server and transport")
    ap.add_argument("--threads", type=int, default=1, help="torch threads per server (three run side by side)")
    args = ap.parse_args()

    import time

    from m2occ.client import Client, request_from_folder
    from m2occ.model.predictor import default_checkpoint
    from tests.integration.server_helpers import Server, start_otlp_receiver, wait_for

    ckpt = Path(args.checkpoint) if args.checkpoint else default_checkpoint()
    rec, otlp, port = start_otlp_receiver()
    on_env = {"OTEL_EXPORTER_OTLP_ENDPOINT": f"http://127.0.0.1:{port}", "OTEL_EXPORTER_OTLP_INSECURE": "true"}
    req = request_from_folder(SAMPLE, drop=["CAM_BACK"], vehicle_id="veh-b", frame_id="f")
    common = ("--threads", str(args.threads))
    servers = {"off-A": Server(ckpt, *common), "off-B": Server(ckpt, *common), "on": Server(ckpt, *common, env=on_env)}
    times: dict[tuple[str, str], list[float]] = {(n, t): [] for n in servers for t in ("rest", "grpc")}
    if os.cpu_count() and os.cpu_count() > 1:
        # Every server's threads on CPU 0, this client on the others: side by side, unpinned servers differed by
        # 5-9 % from where the scheduler put them, more than the effect measured.
        for s in servers.values():
            for tid in os.listdir(f"/proc/{s.proc.pid}/task"):
                os.sched_setaffinity(int(tid), {0})
        os.sched_setaffinity(0, set(range(1, os.cpu_count())))
    try:
        clients = {(n, "rest"): Client(s.url) for n, s in servers.items()}
        clients |= {(n, "grpc"): Client(grpc=s.grpc_target) for n, s in servers.items()}
        for c in clients.values():  # warm every path once
            c.predict(req)
        for _ in range(args.rounds):
            for key, c in clients.items():
                t = time.perf_counter()
                c.predict(req)
                times[key].append(time.perf_counter() - t)
        # the traced server really exported: a server span and its 7 stage spans per request (no Zenoh here)
        wait_for(lambda: len(rec.spans) >= 2 * args.rounds * 8, 30)
        spans = len(rec.spans)
    finally:
        for s in servers.values():
            s.kill()
        otlp.stop(0)
    print(f"checkpoint {ckpt.name}, {args.rounds} requests per server x transport, torch threads {args.threads}, "
          f"{spans} spans received")
    print("| transport | off-A ms | off-B ms | on ms | off-B / off-A | on / off-A | on / mean(off) |")
    print("|---|---|---|---|---|---|---|")
    for t in ("rest", "grpc"):
        med = {n: statistics.median(times[(n, t)]) * 1e3 for n in servers}
        off = (med["off-A"] + med["off-B"]) / 2
        print(f"| {t} | {med['off-A']:.1f} | {med['off-B']:.1f} | {med['on']:.1f} | {med['off-B'] / med['off-A']:.3f} | "
              f"{med['on'] / med['off-A']:.3f} | {med['on'] / off:.3f} |")
    us = span_cost_us()
    print(f"the request's own spans (7 stages + attributes, batched to OTLP) cost {us:.0f} us per request in-process: "
          f"{us / 1e3 / statistics.median(times[('off-A', 'rest')]) / 1e3:.3%} of a REST request here")


def span_cost_us(n: int = 2000) -> float:
    """Microseconds per ``m2occ.service.tracing.write_request_spans`` call (what a traced request adds besides the
    instrumentation's server span), with a real SDK provider batching to an exporter that drops."""
    import time
    from types import SimpleNamespace

    from opentelemetry import context, trace
    from opentelemetry.sdk.trace import TracerProvider
    from opentelemetry.sdk.trace.export import BatchSpanProcessor, SpanExporter, SpanExportResult

    from m2occ.service.tracing import write_request_spans

    class Drop(SpanExporter):
        def export(self, spans):
            return SpanExportResult.SUCCESS

    provider = TracerProvider()
    provider.add_span_processor(BatchSpanProcessor(Drop()))
    tracer = provider.get_tracer("bench")
    views = [SimpleNamespace(name=f"CAM_{i}", status="missing" if i == 3 else "present") for i in range(6)]
    pred = SimpleNamespace(views=views, missing=["CAM_3"], reconstructed=["CAM_3"],
                           timings={"preprocess": 5.0, "inference": 400.0, "postprocess": 3.0})
    reply = SimpleNamespace(prediction=pred, model={"name": "m", "runtime": "eager", "precision": "fp32"},
                            request_id="r", request=SimpleNamespace(vehicle_id="v", frame_id="f"))
    with tracer.start_as_current_span("request"):
        parent = context.get_current()
        now = time.perf_counter()
        stamps = [now + i * 1e-6 for i in range(6)]
        t = time.perf_counter()
        for _ in range(n):
            write_request_spans(tracer, parent, reply, stamps)
        dt = time.perf_counter() - t
    assert trace.get_current_span() is not None
    provider.shutdown()
    return dt / n * 1e6


if __name__ == "__main__":
    main()
