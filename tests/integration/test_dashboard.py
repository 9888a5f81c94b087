"""The Grafana dashboard and the alert rules query only what is really exported: every metric named in
their PromQL is in the /metrics of a running ``m2occ serve`` and ``m2occ monitor`` (scraped here, after
requests with and without a missing camera, so every labelled series exists)."""

from __future__ import annotations

import importlib.util
import json
import re
from pathlib import Path

import httpx
import pytest
import yaml
from prometheus_client.parser import text_string_to_metric_families

from m2occ.client import Client, request_from_folder
from tests.conftest import REPO, SAMPLE_0061
from tests.integration.server_helpers import Server, free_port, start_monitor, stop_processes, wait_for

pytestmark = pytest.mark.timeout(300)
METRIC = re.compile(r"\bm2occ_[a-z0-9_]+\b")


def _exported(url: str) -> set[str]:
    text = httpx.get(url, timeout=5).text
    return {s.name for fam in text_string_to_metric_families(text) for s in fam.samples}


def test_every_dashboard_and_rule_query_names_an_exported_metric(tiny_ckpt, tmp_path):
    if not SAMPLE_0061.is_dir():
        pytest.skip("shared nuScenes sample missing")
    dashboard = json.loads((REPO / "deploy" / "grafana" / "dashboards" / "m2occ.json").read_text())
    queries = [t["expr"] for p in dashboard["panels"] for t in p.get("targets", [])]
    rules = yaml.safe_load((REPO / "deploy" / "prometheus" / "alerts.yml").read_text())
    queries += [r["expr"] for g in rules["groups"] for r in g["rules"]]
    zport, mport = free_port(), free_port()
    monitor = None
    with Server(tiny_ckpt, "--zenoh-listen", f"tcp/127.0.0.1:{zport}", zenoh=True) as s:
        try:
            monitor = start_monitor(zport, mport, tmp_path / "monitor.log")
            back = request_from_folder(SAMPLE_0061, drop=["CAM_BACK"], vehicle_id="veh-d", frame_id="f")
            with Client(s.url) as c, Client(grpc=s.grpc_target) as g:
                def monitor_saw_a_dropout() -> bool:
                    c.predict(back)
                    return "m2occ_monitor_missing_total" in _exported(f"http://127.0.0.1:{mport}/metrics")

                wait_for(monitor_saw_a_dropout, 30, step=0.2)
                g.predict(back)
            exported = _exported(s.url + "/metrics") | _exported(f"http://127.0.0.1:{mport}/metrics")
        finally:
            stop_processes(monitor)
    named = {m for q in queries for m in METRIC.findall(q)}
    assert named and named <= exported, sorted(named - exported)
    panels = [p for p in dashboard["panels"] if p["type"] != "row"]
    assert all(p.get("targets") for p in panels)  # no empty panel


def test_the_shipped_dashboard_is_the_codes_rendering():
    spec = importlib.util.spec_from_file_location("dashboard", REPO / "deploy" / "grafana" / "dashboard.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert Path(mod.OUT).read_text() == mod.render()
    titles = [p["title"] for p in json.loads(mod.render())["panels"]]
    for what in ("Camera dropout", "Stale vehicles", "lost, recovered", "Requests by route", "latency",
                 "Refusals", "Runtime in use"):
        assert any(what in t for t in titles), what
