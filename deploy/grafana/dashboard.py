"""The Grafana dashboard of a fleet and its services, as code (grafanalib): ``python deploy/grafana/dashboard.py``.

Writes ``deploy/grafana/dashboards/m2occ.json``, which ``deploy/compose.yaml`` provisions into Grafana with the
Prometheus datasource (``deploy/grafana/provisioning/``); edit this file and regenerate, never the JSON (a test
keeps the two equal, and checks that every query names a metric a running ``m2occ serve`` or ``m2occ monitor``
exports). Two rows:

* Fleet (the monitor's ``/metrics``): each camera's share of its vehicle's frames it was missing from, per
  vehicle x camera; frames per vehicle; stale vehicles (no frame for 2 minutes); lost, recovered and
  duplicate fleet events.
* Service (each ``m2occ serve``'s ``/metrics``): requests by route and status, latency p50 / p95 / p99,
  inference time, refusals by reason, queue depth, ready instances, the runtime and precision in use, and
  events dropped.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from grafanalib._gen import DashboardEncoder
from grafanalib.core import Dashboard, GridPos, RowPanel, Stat, Table, Target, Template, Templating, TimeSeries

from m2occ.monitor.alerts import INFERENCE_ROUTES, AlertSettings

OUT = Path(__file__).resolve().parent / "dashboards" / "m2occ.json"
DATASOURCE = {"type": "prometheus", "uid": "${datasource}"}
WINDOW = AlertSettings().dropout_window  # the dropout share's window, the alert rule's own


def _target(expr: str, legend: str = "", ref: str = "A", instant: bool = False) -> Target:
    t = Target(expr=expr, legendFormat=legend, refId=ref, datasource=DATASOURCE)
    if instant:
        t.instant = True
    return t


def _series(title: str, targets: list[Target], pos: tuple[int, int, int, int], unit: str = "",
            description: str = "") -> TimeSeries:
    x, y, w, h = pos
    return TimeSeries(title=title, dataSource=DATASOURCE, targets=targets, unit=unit, description=description,
                      gridPos=GridPos(h=h, w=w, x=x, y=y))


def fleet_panels(y: int) -> list:
    frames = f"sum by (vehicle) (increase(m2occ_monitor_frames_total[{WINDOW}]))"
    share = (f"sum by (vehicle, camera) (increase(m2occ_monitor_missing_total[{WINDOW}]))"
             f" / on (vehicle) group_left() clamp_min({frames}, 1)")
    return [
        RowPanel(title="Fleet", gridPos=GridPos(h=1, w=24, x=0, y=y)),
        _series("Camera dropout: share of a vehicle's frames missing the camera", [_target(share, "{{vehicle}} {{camera}}")],
                (0, y + 1, 16, 9), "percentunit",
                f"Over {WINDOW}; the alert M2OccCameraDropout pages above its share (deploy/prometheus/alerts.yml)."),
        Stat(title="Stale vehicles (no frame for 2 m)", dataSource=DATASOURCE, reduceCalc="lastNotNull",
             targets=[_target("count(sum by (vehicle) (increase(m2occ_monitor_frames_total[2m])) == 0) or vector(0)")],
             gridPos=GridPos(h=9, w=8, x=16, y=y + 1), thresholdType="absolute"),
        _series("Frames per vehicle", [_target("sum by (vehicle) (rate(m2occ_monitor_frames_total[1m]))", "{{vehicle}}")],
                (0, y + 10, 12, 8), "fps"),
        _series("Fleet events: lost, recovered, duplicates, backlog drops (lost: per publishing instance)", [
            _target("sum by (source) (m2occ_monitor_frames_lost)", "lost from {{source}}", "A"),
            _target("sum(rate(m2occ_monitor_recovered_total[5m]))", "recovered", "B"),
            _target("sum(rate(m2occ_monitor_duplicates_total[5m]))", "duplicates", "C"),
            _target("sum(rate(m2occ_monitor_backlog_dropped_total[5m]))", "backlog drops", "D"),
        ], (12, y + 10, 12, 8)),
    ]


def service_panels(y: int) -> list:
    def quantile(q: str) -> str:
        return (f"histogram_quantile({q}, sum by (le) (rate(m2occ_request_latency_seconds_bucket"
                f'{{route=~"{INFERENCE_ROUTES}"}}[5m])))')

    return [
        RowPanel(title="Service", gridPos=GridPos(h=1, w=24, x=0, y=y)),
        _series("Requests by route and status",
                [_target("sum by (route, status) (rate(m2occ_requests_total[1m]))", "{{route}} {{status}}")],
                (0, y + 1, 12, 8), "reqps"),
        _series("Inference latency (end to end)", [_target(quantile("0.5"), "p50", "A"), _target(quantile("0.95"), "p95", "B"),
                                                    _target(quantile("0.99"), "p99", "C")], (12, y + 1, 12, 8), "s"),
        _series("Refusals by reason (overload, deadline, ...)",
                [_target("sum by (reason) (rate(m2occ_rejected_total[1m]))", "{{reason}}")], (0, y + 9, 8, 8), "reqps"),
        _series("Queue depth", [_target("m2occ_queue_depth", "{{instance}}")], (8, y + 9, 8, 8)),
        _series("Model time per frame (p95)",
                [_target("histogram_quantile(0.95, sum by (le) (rate(m2occ_inference_seconds_bucket[5m])))", "p95")],
                (16, y + 9, 8, 8), "s"),
        Stat(title="Ready instances", dataSource=DATASOURCE, reduceCalc="lastNotNull",
             targets=[_target("sum(m2occ_ready)")], gridPos=GridPos(h=6, w=6, x=0, y=y + 17)),
        Table(title="Runtime in use", dataSource=DATASOURCE,
              targets=[_target("max by (instance, model, variant, runtime, precision) (m2occ_model_info)",
                               instant=True)],
              gridPos=GridPos(h=6, w=12, x=6, y=y + 17)),
        _series("Fleet events dropped by the service",
                [_target("sum by (instance) (increase(m2occ_events_dropped_total[5m]))", "{{instance}}")],
                (18, y + 17, 6, 6)),
    ]


def dashboard() -> Dashboard:
    datasource = Template(name="datasource", type="datasource", query="prometheus", label="Prometheus",
                          default="Prometheus")
    return Dashboard(title="M²-Occ Serve: fleet and service", uid="m2occ-fleet", tags=["m2occ"], timezone="utc",
                     refresh="10s", templating=Templating(list=[datasource]),
                     panels=[*fleet_panels(0), *service_panels(19)]).auto_panel_ids()


def render() -> str:
    return json.dumps(dashboard().to_json_data(), cls=DashboardEncoder, indent=2, sort_keys=True) + "\n"


if __name__ == "__main__":
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(render())
    print(f"wrote {OUT.relative_to(Path.cwd()) if OUT.is_relative_to(Path.cwd()) else OUT}", file=sys.stderr)
