"""Start a real ``m2occ serve`` process on 127.0.0.1 (free ports), wait until ready, stop it."""

from __future__ import annotations

import os
import re
import signal
import socket
import ssl
import subprocess
import sys
import threading
import time
from pathlib import Path

import httpx
import torch
from opentelemetry.proto.collector.trace.v1 import trace_service_pb2, trace_service_pb2_grpc

from m2occ.model.inference import checkpoint
from m2occ.model.network.config import get_config
from m2occ.model.network.m2occ import M2Occ

# The root command ended as every command ended before m2occ.cli.run: main() returns, the interpreter finalises.
FINALISE_LAUNCHER = [sys.executable, "-c", "import sys; from m2occ.cli import main; sys.exit(main(sys.argv[1:]))"]
_LINE = re.compile(r"m2occ serve: http (https?)://(?:127\.0\.0\.1|\[::1\]):(\d+) grpc (?:127\.0\.0\.1|\[::1\]):(\d+)")


def free_port() -> int:
    """A free TCP port on 127.0.0.1 (for Zenoh endpoints; the servers themselves bind port 0)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(cond, timeout: float, step: float = 0.05) -> float:
    """Seconds until ``cond()`` held; raises after ``timeout``. Tests wait on conditions, never on fixed sleeps."""
    t = time.monotonic()
    while time.monotonic() - t < timeout:
        if cond():
            return time.monotonic() - t
        time.sleep(step)
    raise AssertionError(f"condition not met within {timeout} s")


def metric(url: str, series: str, default: float | None = None) -> float:
    """One series of a server's ``/metrics`` (``name`` or ``name{labels}``, exactly as Prometheus' text writes it);
    ``default`` where it is absent, and where no default is given its absence fails the test."""
    for line in httpx.get(url + "/metrics", timeout=5).text.splitlines():
        if line.startswith(series + " "):
            return float(line.rsplit(" ", 1)[1])
    assert default is not None, f"{series} not in {url}/metrics"
    return default


def make_checkpoint(folder: Path, config: str = "tiny", seed: int = 0) -> Path:
    path = folder / f"{config}-{seed}.safetensors"
    if not path.is_file():
        torch.manual_seed(seed)
        checkpoint.save(M2Occ(get_config(config)).eval(), path, "mmr_fmm")
    return path


class Server:
    def __init__(self, ckpt: Path | None, *args: str, env: dict | None = None, wait_ready: bool = True,
                 zenoh: bool = False, launcher: list[str] | None = None, host: str = "127.0.0.1") -> None:
        # launcher: how the root command is started (default the console script's own way, ``m2occ.cli.run``; with
        # M2OCC_TEST_ENDING=finalise, as every command ended before it: main() returned, then the interpreter's own
        # finalisation, for measuring the difference, e.g. the failover test's roll); host: 127.0.0.1 or ::1
        if launcher is None and os.environ.get("M2OCC_TEST_ENDING") == "finalise":
            launcher = FINALISE_LAUNCHER
        self.host = f"[{host}]" if ":" in host else host
        cmd = [*(launcher or [sys.executable, "-m", "m2occ.cli"]), "serve", "--host", host, "--http-port", "0",
               "--grpc-port", "0", "--threads", "1", *([] if zenoh else ["--no-zenoh"]), *args]
        if ckpt is not None:
            cmd += ["--checkpoint", str(ckpt)]
        # The reference runtime unless a test asks for another: auto would time every runtime at each start
        # (tests/integration/test_service_runtime_auto.py tests auto itself).
        pinned = {"M2OCC_RUNTIME": "eager", "M2OCC_PRECISION": "fp32"}
        # Tracing only where a test configures it (an OTEL_* endpoint in the caller's environment would trace all).
        base = {k: v for k, v in os.environ.items() if not k.startswith("OTEL_")}
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     env={**base, **pinned, **(env or {})})
        self.stderr_lines: list[str] = []
        threading.Thread(target=self._drain_stderr, daemon=True).start()
        deadline = time.time() + 90
        self.http_port = self.grpc_port = 0
        self.scheme = "http"
        while time.time() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                if self.proc.poll() is not None:
                    raise RuntimeError(f"server exited {self.proc.returncode}: {''.join(self.stderr_lines)[-2000:]}")
                continue
            m = _LINE.search(line)
            if m:
                self.scheme, self.http_port, self.grpc_port = m.group(1), int(m.group(2)), int(m.group(3))
                fox = re.search(r" foxglove ws://\S+:(\d+)", line)  # with --foxglove: the live viewer's port
                self.foxglove_port = int(fox.group(1)) if fox else 0
                break
        if not self.http_port:
            self.kill()
            raise RuntimeError("server did not print its ports")
        threading.Thread(target=self._drain_stdout, daemon=True).start()
        if wait_ready:
            self.wait_ready()

    def _drain_stderr(self) -> None:
        for line in self.proc.stderr:
            self.stderr_lines.append(line)

    def _drain_stdout(self) -> None:
        for _ in self.proc.stdout:
            pass

    @property
    def url(self) -> str:
        return f"{self.scheme}://{self.host}:{self.http_port}"

    @property
    def grpc_target(self) -> str:
        return f"{self.host}:{self.grpc_port}"

    def wait_ready(self, timeout: float = 90, verify: bool | str = True) -> None:
        if isinstance(verify, str):
            verify = ssl.create_default_context(cafile=verify)
        end = time.time() + timeout
        # one client for every poll: a new one each time (httpx.get) loads the CA bundle again, ~20 ms of CPU a
        # poll, a quarter of a core taken from the server that a benchmark is timing while it starts
        with httpx.Client(timeout=2, verify=verify) as client:
            while time.time() < end:
                try:
                    if client.get(self.url + "/readyz").status_code == 200:
                        return
                except httpx.HTTPError:
                    pass
                if self.proc.poll() is not None:
                    raise RuntimeError(f"server died: {''.join(self.stderr_lines)[-2000:]}")
                time.sleep(0.1)
        raise RuntimeError("server not ready in time")

    def terminate(self, timeout: float = 60) -> int:
        self.proc.send_signal(signal.SIGTERM)
        return self.proc.wait(timeout)

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(10)

    def __enter__(self) -> Server:
        return self

    def __exit__(self, *exc) -> None:
        self.kill()


def http_ok(url: str) -> bool:
    """Whether ``url`` answers 200 now."""
    try:
        return httpx.get(url, timeout=2).status_code == 200
    except httpx.HTTPError:
        return False


def start_process(cmd: list[str], log: Path) -> subprocess.Popen:
    """A server process (Prometheus, Alertmanager, a monitor) logging to ``log``; stop it with ``stop_processes``."""
    return subprocess.Popen(cmd, stdout=log.open("w"), stderr=subprocess.STDOUT)


def stop_processes(*procs: subprocess.Popen | None) -> None:
    """SIGTERM all, then wait (SIGKILL what does not stop within 20 s)."""
    for p in procs:
        if p is not None and p.poll() is None:
            p.terminate()
    for p in procs:
        if p is not None:
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()


def start_monitor(zenoh_port: int, http_port: int, log: Path) -> subprocess.Popen:
    """A real ``m2occ monitor`` (peer, connected to a service's Zenoh endpoint), its /metrics on ``http_port``."""
    proc = start_process([sys.executable, "-m", "m2occ.cli", "monitor", "--no-tui", "--host", "127.0.0.1",
                          "--http-port", str(http_port), "--connect", f"tcp/127.0.0.1:{zenoh_port}"], log)
    wait_for(lambda: http_ok(f"http://127.0.0.1:{http_port}/metrics") or proc.poll() is not None, 60)
    if proc.poll() is not None:
        raise RuntimeError(f"monitor exited {proc.returncode}: {log.read_text()[-2000:]}")
    return proc


class OtlpReceiver(trace_service_pb2_grpc.TraceServiceServicer):
    """What an OTLP collector receives: every span, with its resource's attributes."""

    def __init__(self) -> None:
        self.spans: list[tuple[dict, object]] = []
        self.lock = threading.Lock()

    def Export(self, request, context):  # noqa: N802 (the OTLP service's method name)
        with self.lock:
            for rs in request.resource_spans:
                resource = {a.key: otlp_value(a.value) for a in rs.resource.attributes}
                for ss in rs.scope_spans:
                    self.spans += [(resource, s) for s in ss.spans]
        return trace_service_pb2.ExportTraceServiceResponse()

    def of_trace(self, trace_id: int) -> list:
        with self.lock:
            return [s for _, s in self.spans if s.trace_id == trace_id.to_bytes(16, "big")]


def otlp_value(v):
    """An OTLP ``AnyValue`` as Python (arrays as lists)."""
    kind = v.WhichOneof("value")
    if kind == "array_value":
        return [otlp_value(x) for x in v.array_value.values]
    return getattr(v, kind) if kind else None


def start_otlp_receiver():
    """A real OTLP/gRPC trace receiver (the collector's TraceService) on 127.0.0.1: (receiver, server, port)."""
    from concurrent import futures

    import grpc

    rec = OtlpReceiver()
    server = grpc.server(futures.ThreadPoolExecutor(max_workers=2))
    trace_service_pb2_grpc.add_TraceServiceServicer_to_server(rec, server)
    port = server.add_insecure_port("127.0.0.1:0")
    server.start()
    return rec, server, port


HAPROXY_CFG = Path(__file__).resolve().parents[2] / "deploy" / "haproxy" / "haproxy.cfg"


class Balancer:
    """The shipped HAProxy configuration (deploy/haproxy/haproxy.cfg) in front of two instances ``a`` and ``b``
    on 127.0.0.1: ``ports`` maps a_rest, a_grpc, b_rest, b_grpc to the instances' ports; the balancer's own REST,
    gRPC and stats ports are free ones."""

    def __init__(self, haproxy: str, ports: dict[str, int], log: Path) -> None:
        self.rest_port, self.grpc_port, self.stats_port = free_port(), free_port(), free_port()
        env = {**os.environ, "M2OCC_LB_REST": f"127.0.0.1:{self.rest_port}",
               "M2OCC_LB_GRPC": f"127.0.0.1:{self.grpc_port}", "M2OCC_LB_STATS": f"127.0.0.1:{self.stats_port}"}
        for name in ("a", "b"):
            env[f"M2OCC_{name.upper()}_REST"] = f"127.0.0.1:{ports[name + '_rest']}"
            env[f"M2OCC_{name.upper()}_GRPC"] = f"127.0.0.1:{ports[name + '_grpc']}"
            env[f"M2OCC_{name.upper()}_REST_PORT"] = str(ports[name + "_rest"])
        # -db: in the foreground, not a daemon; -W: master-worker, so SIGTERM stops it cleanly
        self.proc = subprocess.Popen([haproxy, "-db", "-W", "-f", str(HAPROXY_CFG)], env=env,
                                     stdout=log.open("w"), stderr=subprocess.STDOUT)
        wait_for(lambda: bool(self.states()) or self.proc.poll() is not None, 20)
        if self.proc.poll() is not None:
            raise RuntimeError(f"haproxy exited {self.proc.returncode}: {log.read_text()[-2000:]}")

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.rest_port}"

    @property
    def grpc_target(self) -> str:
        return f"127.0.0.1:{self.grpc_port}"

    def states(self) -> dict[tuple[str, str], str]:
        """(backend, server) -> its check state (UP, DOWN, ...) from the stats CSV; {} while it does not answer."""
        try:
            text = httpx.get(f"http://127.0.0.1:{self.stats_port}/stats;csv", timeout=2).text
        except httpx.HTTPError:
            return {}
        rows = [line.split(",") for line in text.splitlines() if line and not line.startswith("#")]
        return {(r[0], r[1]): r[17] for r in rows if r[1] not in ("FRONTEND", "BACKEND")}

    def wait_state(self, server: str, state: str, timeout: float = 60) -> None:
        """Until ``server`` (m2occ-a / m2occ-b) is ``state`` (UP / DOWN ...) in both backends."""
        def reached() -> bool:
            seen = [s for (_, name), s in self.states().items() if name == server]
            return len(seen) == 2 and all(s.startswith(state) for s in seen)

        wait_for(reached, timeout)

    def __enter__(self) -> Balancer:
        return self

    def __exit__(self, *exc) -> None:
        stop_processes(self.proc)
