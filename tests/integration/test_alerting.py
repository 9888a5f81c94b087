"""Alerting end to end with the ecosystem's real servers, all on 127.0.0.1: a real Prometheus (Debian's
``prometheus``) scrapes a real ``m2occ serve`` and a real ``m2occ monitor``, evaluates our rules
(``m2occ.monitor.alerts``, short windows) and sends to a real Alertmanager (``prometheus-alertmanager``),
which routes to a webhook this test runs. ``m2occ fleet-sim`` drives two vehicles; one loses CAM_BACK for a
while. Exactly that alert must fire, for that vehicle and camera, and resolve after the camera returns."""

from __future__ import annotations

import json
import shutil
import sys
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import httpx
import pytest
import yaml

from m2occ.monitor.alerts import AlertSettings, render
from tests.integration.server_helpers import (
    Server,
    free_port,
    http_ok,
    start_monitor,
    start_process,
    stop_processes,
    wait_for,
)

PROMETHEUS, ALERTMANAGER = shutil.which("prometheus"), shutil.which("prometheus-alertmanager")
pytestmark = [
    pytest.mark.timeout(300),
    pytest.mark.slow,
    pytest.mark.skipif(PROMETHEUS is None or ALERTMANAGER is None,
                       reason="prometheus / prometheus-alertmanager (Debian packages) are not installed; "
                              "scripts/setup.sh installs them as root"),
]

DROP_S = 20.0  # veh-1's CAM_BACK is dark for the first DROP_S seconds of fleet-sim
# Short windows so the test sees fire and resolve in about a minute; every other rule kept far from firing
# (a vehicle stale for 10 minutes, a 30 s p95) so "exactly the dropout alert" means something.
SETTINGS = AlertSettings(dropout_share=0.2, dropout_window="15s", dropout_for="0s", min_frames=5,
                         stale_after="10m", lost_window="30s", latency_p95_s=30.0, latency_window="30s",
                         error_window="30s", refusal_window="30s", dropped_window="30s", down_for="30s")


class Webhook:
    """The receiver Alertmanager notifies: every alert of every notification, in arrival order."""

    def __init__(self) -> None:
        self.alerts: list[dict] = []
        hook = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 (http.server's name)
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                hook.alerts += body["alerts"]
                self.send_response(200)
                self.end_headers()

            def log_message(self, *args) -> None:
                pass

        self.server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.port = self.server.server_address[1]
        threading.Thread(target=self.server.serve_forever, daemon=True).start()

    def seen(self, status: str) -> list[dict]:
        return [a for a in list(self.alerts) if a["status"] == status]


def test_a_dropout_pages_for_exactly_that_vehicle_and_camera_and_resolves(tiny_ckpt, tmp_path):
    hook = Webhook()
    zport, mon_port, am_port, prom_port = (free_port() for _ in range(4))
    (tmp_path / "rules.yml").write_text(render(SETTINGS))
    (tmp_path / "alertmanager.yml").write_text(yaml.safe_dump({
        "route": {"receiver": "hook", "group_by": ["alertname", "vehicle", "camera", "instance"],
                  "group_wait": "1s", "group_interval": "1s", "repeat_interval": "1h"},
        "receivers": [{"name": "hook", "webhook_configs": [
            {"url": f"http://127.0.0.1:{hook.port}/", "send_resolved": True}]}],
    }))
    monitor = prometheus = alertmanager = sim = None
    with Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{zport}", "--instance", "svc-al", zenoh=True) as svc:
        try:
            monitor = start_monitor(zport, mon_port, tmp_path / "monitor.log")
            (tmp_path / "prometheus.yml").write_text(yaml.safe_dump({
                "global": {"scrape_interval": "1s", "evaluation_interval": "1s"},
                "rule_files": [str(tmp_path / "rules.yml")],
                "alerting": {"alertmanagers": [{"static_configs": [{"targets": [f"127.0.0.1:{am_port}"]}]}]},
                "scrape_configs": [
                    {"job_name": SETTINGS.service_job,
                     "static_configs": [{"targets": [f"127.0.0.1:{svc.http_port}"]}]},
                    {"job_name": SETTINGS.monitor_job, "static_configs": [{"targets": [f"127.0.0.1:{mon_port}"]}]},
                ],
            }))
            alertmanager = start_process([ALERTMANAGER, f"--config.file={tmp_path / 'alertmanager.yml'}",
                                   f"--storage.path={tmp_path / 'am'}", f"--web.listen-address=127.0.0.1:{am_port}",
                                   "--cluster.listen-address="], tmp_path / "alertmanager.log")
            prometheus = start_process([PROMETHEUS, f"--config.file={tmp_path / 'prometheus.yml'}",
                                 f"--storage.tsdb.path={tmp_path / 'tsdb'}",
                                 f"--web.listen-address=127.0.0.1:{prom_port}"], tmp_path / "prometheus.log")
            wait_for(lambda: http_ok(f"http://127.0.0.1:{am_port}/-/ready"), 60)
            wait_for(lambda: http_ok(f"http://127.0.0.1:{prom_port}/-/ready"), 60)

            def targets_up() -> bool:
                r = httpx.get(f"http://127.0.0.1:{prom_port}/api/v1/targets", timeout=2).json()
                return sum(t["health"] == "up" for t in r["data"]["activeTargets"]) == 2

            wait_for(targets_up, 30)
            (tmp_path / "script.json").write_text(json.dumps(
                [{"vehicle": "veh-1", "camera": "CAM_BACK", "mode": "dark", "start_s": 0.0, "end_s": DROP_S}]))
            sim = start_process([sys.executable, "-m", "m2occ.cli", "fleet-sim", "--server", svc.url, "--vehicles", "2",
                          "--rate", "2", "--duration", "150", "--script", str(tmp_path / "script.json")],
                         tmp_path / "fleet-sim.log")
            wait_for(lambda: hook.seen("firing"), 90, step=0.2)
            assert not hook.seen("resolved")
            wait_for(lambda: hook.seen("resolved"), 120, step=0.2)
        finally:
            stop_processes(sim, prometheus, alertmanager, monitor)
    about = {(a["labels"]["alertname"], a["labels"].get("vehicle"), a["labels"].get("camera")) for a in hook.alerts}
    assert about == {("M2OccCameraDropout", "veh-1", "CAM_BACK")}, hook.alerts
    firing = hook.seen("firing")[0]
    assert firing["labels"]["severity"] == "page" and "veh-1" in firing["annotations"]["summary"]
    assert "CAM_BACK" in firing["annotations"]["description"]
    resolved = hook.seen("resolved")[0]
    assert resolved["fingerprint"] == firing["fingerprint"] and resolved["endsAt"] > resolved["startsAt"]
