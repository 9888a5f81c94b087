"""Prometheus alert rules for a fleet and its services: ``m2occ alert-rules`` writes them, Prometheus evaluates them.

One rule group for the fleet (the monitor's ``/metrics``) and one for the service instances (``m2occ serve``'s
``/metrics``). Thresholds and windows are ``AlertSettings`` fields (flags of ``m2occ alert-rules``); the file
shipped in deploy/prometheus/alerts.yml is the defaults' rendering (a test keeps them equal), and
deploy/prometheus/alerts_test.yml holds ``promtool test rules`` cases for every rule, on both sides of its
threshold. Every alert carries ``severity`` (page | ticket) and a summary and description that name the
vehicle, camera or instance it is about.

Decisions an operator should know:
* Camera dropout is a share of a vehicle's frames in a window, and needs ``min_frames`` frames in that window
  (a vehicle that sent two frames, one without CAM_BACK, is not 50 % dropout).
* A vehicle is stale when the monitor counted no frame of it for ``stale_after`` while at least one service
  instance is up (scrape job ``service_job``); a fleet whose services are all down pages once, as
  ``M2OccServiceDown``, not once per vehicle.
* Fleet metrics are summed over monitor shards (``m2occ monitor --shard i/n``): each vehicle is counted by exactly
  one shard, so ``sum by (vehicle)`` adds nothing twice; lost frames are per publishing instance (``source``) and
  summed over the shards, each of which counts only its own partitions of that instance's frames.
* Service errors are the server's own failures (HTTP 5xx but 503, gRPC INTERNAL, UNKNOWN, DATA_LOSS): a
  client's bad request is not an error of the service, and refusals under load have their own rule.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any


@dataclass(frozen=True)
class AlertSettings:
    dropout_share: float = 0.2  # a camera missing in more than this share of a vehicle's frames...
    dropout_window: str = "5m"  # ...over this window...
    dropout_for: str = "2m"  # ...for this long
    min_frames: int = 10  # frames of the vehicle in the window before a share means anything
    stale_after: str = "2m"  # no frame of a vehicle for this long, with a service up
    lost_window: str = "10m"  # events lost (frames known to exist, never received) in this window
    error_ratio: float = 0.05  # share of a service's requests that fail on its side
    error_window: str = "5m"
    latency_p95_s: float = 2.0  # p95 of the inference routes' latency
    latency_window: str = "5m"
    refusal_share: float = 0.1  # share of requests refused for overload (429 / RESOURCE_EXHAUSTED)
    refusal_window: str = "5m"
    dropped_window: str = "10m"  # Zenoh events the service certainly lost
    down_for: str = "1m"  # a service not scraped / not ready for this long
    service_job: str = "m2occ-serve"  # Prometheus scrape job of the services
    monitor_job: str = "m2occ-monitor"  # ... and of the fleet monitors


INFERENCE_ROUTES = "/v1/occupancy|/v2/models/m2occ/infer|grpc:Predict|grpc:PredictStream|grpc:ModelInfer"
SERVER_ERRORS = "5[0-9][0-9]|INTERNAL|UNKNOWN|DATA_LOSS"  # 503 (draining / not ready) is excluded below
REFUSED = "429|RESOURCE_EXHAUSTED"


def _alert(name: str, expr: str, for_: str, severity: str, summary: str, description: str) -> dict[str, Any]:
    return {"alert": name, "expr": expr, "for": for_, "labels": {"severity": severity},
            "annotations": {"summary": summary, "description": description}}


def rule_groups(s: AlertSettings = AlertSettings()) -> dict[str, Any]:
    """The rules file (Prometheus' YAML layout) for settings ``s``."""
    return {"groups": [{"name": "m2occ-fleet", "rules": fleet_rules(s)}, {"name": "m2occ-service",
                                                                           "rules": service_rules(s)}]}


def fleet_rules(s: AlertSettings) -> list[dict[str, Any]]:
    """The fleet's alerts: what the monitors count (dropout, stale vehicles, lost events) and the monitors' own."""
    svc = f'job="{s.service_job}"'
    frames = f"sum by (vehicle) (increase(m2occ_monitor_frames_total[{s.dropout_window}]))"
    return [
        _alert("M2OccCameraDropout",
               f"(sum by (vehicle, camera) (increase(m2occ_monitor_missing_total[{s.dropout_window}]))"
               f" / on (vehicle) group_left() clamp_min({frames}, 1)) > {s.dropout_share}"
               f" and on (vehicle) ({frames} >= {s.min_frames})",
               s.dropout_for, "page",
               "Vehicle {{ $labels.vehicle }}: {{ $labels.camera }} missing in {{ $value | humanizePercentage }} "
               "of its frames",
               f"{{{{ $labels.camera }}}} of vehicle {{{{ $labels.vehicle }}}} was missing in more than "
               f"{s.dropout_share:.0%} of the vehicle's frames over {s.dropout_window} (MMR is reconstructing it; "
               "the occupancy in its sector rests on its neighbours). Check the camera and its cabling."),
        _alert("M2OccVehicleStale",
               f"sum by (vehicle) (increase(m2occ_monitor_frames_total[{s.stale_after}])) == 0"
               f" and on () (sum(up{{{svc}}}) > 0)",
               "0m", "ticket",
               "Vehicle {{ $labels.vehicle }} sent no frame for " + s.stale_after,
               f"The fleet monitor counted no frame of vehicle {{{{ $labels.vehicle }}}} for {s.stale_after} while "
               "at least one service instance is up: the vehicle, its uplink or its client stopped."),
        _alert("M2OccEventsLost",
               f"sum by (source) (max_over_time(m2occ_monitor_frames_lost[{s.lost_window}])"
               f" - min_over_time(m2occ_monitor_frames_lost[{s.lost_window}])) > 0",
               "0m", "ticket",
               "Fleet events of {{ $labels.source }}: {{ $value }} frames lost",
               f"Frames that service instance {{{{ $labels.source }}}} published (its own numbering: boot and "
               f"sequence) never reached the fleet monitors within {s.lost_window}: more than the Zenoh caches hold "
               "was missed (a long router outage, a monitor whose backlog overflowed), so the dropout picture of "
               "its vehicles is incomplete. Summed over the monitor shards."),
        _alert("M2OccMonitorNotReady", "m2occ_monitor_ready == 0", s.down_for, "page",
               "Fleet monitor {{ $labels.instance }} is not ready",
               f"The fleet monitor {{{{ $labels.instance }}}} has not been ready for {s.down_for}: its ingest is not "
               "running, so it counts nothing and its vehicles' dropout goes unseen; see its log and /readyz."),
        _alert("M2OccMonitorIngestRestarted",
               f"increase(m2occ_monitor_ingest_restarts_total[{s.dropped_window}]) > 0",
               "0m", "ticket",
               "Fleet monitor {{ $labels.instance }}: ingest restarted {{ $value }} times",
               f"The ingest worker of fleet monitor {{{{ $labels.instance }}}} died and was started again within "
               f"{s.dropped_window}: samples in flight then were not counted; its log has the traceback."),
    ]


def service_rules(s: AlertSettings) -> list[dict[str, Any]]:
    """The service instances' alerts: down, not ready, errors, latency, refusals, lost events."""
    svc = f'job="{s.service_job}"'
    errors = (f'sum by (instance) (rate(m2occ_requests_total{{{svc},status=~"{SERVER_ERRORS}",status!="503"}}'
              f"[{s.error_window}]))")

    def total(window: str) -> str:
        return f"sum by (instance) (rate(m2occ_requests_total{{{svc}}}[{window}]))"

    service = [
        _alert("M2OccServiceDown", f"up{{{svc}}} == 0", s.down_for, "page",
               "Service instance {{ $labels.instance }} is down",
               f"Prometheus could not scrape {{{{ $labels.instance }}}} for {s.down_for}."),
        _alert("M2OccServiceNotReady", f"m2occ_ready{{{svc}}} == 0", s.down_for, "page",
               "Service instance {{ $labels.instance }} is not ready",
               f"{{{{ $labels.instance }}}} answers but has not been ready for {s.down_for} (model not loaded, "
               "failed to load, or stuck draining): it takes no inference."),
        _alert("M2OccErrorRatio",
               f"{errors} / clamp_min({total(s.error_window)}, 1e-9) > {s.error_ratio}",
               "2m", "page",
               "Service instance {{ $labels.instance }}: {{ $value | humanizePercentage }} of requests fail",
               f"More than {s.error_ratio:.0%} of the requests to {{{{ $labels.instance }}}} failed on the server's "
               f"side (HTTP 5xx, gRPC INTERNAL/UNKNOWN/DATA_LOSS) over {s.error_window}; see its log."),
        _alert("M2OccLatencyP95",
               f"histogram_quantile(0.95, sum by (instance, le) (rate(m2occ_request_latency_seconds_bucket"
               f'{{{svc},route=~"{INFERENCE_ROUTES}"}}[{s.latency_window}]))) > {s.latency_p95_s}',
               "5m", "ticket",
               "Service instance {{ $labels.instance }}: p95 latency {{ $value | humanizeDuration }}",
               f"The 95th percentile of inference latency on {{{{ $labels.instance }}}} is above "
               f"{s.latency_p95_s:g} s over {s.latency_window}: the instance is saturated or its CPU throttled."),
        _alert("M2OccOverloadRefusals",
               f'sum by (instance) (rate(m2occ_requests_total{{{svc},status=~"{REFUSED}"}}[{s.refusal_window}]))'
               f" / clamp_min({total(s.refusal_window)}, 1e-9) > {s.refusal_share}",
               "5m", "ticket",
               "Service instance {{ $labels.instance }} refuses {{ $value | humanizePercentage }} of requests",
               f"More than {s.refusal_share:.0%} of the requests to {{{{ $labels.instance }}}} were refused for "
               f"overload (429 / RESOURCE_EXHAUSTED) over {s.refusal_window}: scale out or lower the request rate."),
        _alert("M2OccEventsDropped",
               f"increase(m2occ_events_dropped_total{{{svc}}}[{s.dropped_window}]) > 0",
               "0m", "ticket",
               "Service instance {{ $labels.instance }} dropped {{ $value }} fleet events",
               f"{{{{ $labels.instance }}}} certainly lost Zenoh events over {s.dropped_window} (queue full, no "
               "session, or pushed out of a cache while disconnected from the router)."),
    ]
    return service


def render(s: AlertSettings = AlertSettings()) -> str:
    """The rules file as YAML text (what deploy/prometheus/alerts.yml holds for the defaults)."""
    import yaml

    head = ("# Prometheus alert rules of M²-Occ Serve, written by `m2occ alert-rules` (m2occ.monitor.alerts);\n"
            "# regenerate with other thresholds instead of editing. Tests: deploy/prometheus/alerts_test.yml.\n")
    return head + yaml.safe_dump(rule_groups(s), sort_keys=False, width=1000, allow_unicode=True)


def setting_fields() -> list[tuple[str, type, Any]]:
    """(name, type, default) of every ``AlertSettings`` field, for the command's flags."""
    d = AlertSettings()
    return [(f.name, type(getattr(d, f.name)), getattr(d, f.name)) for f in fields(AlertSettings)]
