# Prometheus alert rules of M²-Occ Serve, written by `m2occ alert-rules` (m2occ.monitor.alerts);
# regenerate with other thresholds instead of editing. Tests: deploy/prometheus/alerts_test.yml.
groups:
- name: m2occ-fleet
  rules:
  - alert: M2OccCameraDropout
    expr: (sum by (vehicle, camera) (increase(m2occ_monitor_missing_total[5m])) / on (vehicle) group_left() clamp_min(sum by (vehicle) (increase(m2occ_monitor_frames_total[5m])), 1)) > 0.2 and on (vehicle) (sum by (vehicle) (increase(m2occ_monitor_frames_total[5m])) >= 10)
    for: 2m
    labels:
      severity: page
    annotations:
      summary: 'Vehicle {{ $labels.vehicle }}: {{ $labels.camera }} missing in {{ $value | humanizePercentage }} of its frames'
      description: '{{ $labels.camera }} of vehicle {{ $labels.vehicle }} was missing in more than 20% of the vehicle''s frames over 5m (MMR is reconstructing it; the occupancy in its sector rests on its neighbours). Check the camera and its cabling.'
  - alert: M2OccVehicleStale
    expr: sum by (vehicle) (increase(m2occ_monitor_frames_total[2m])) == 0 and on () (sum(up{job="m2occ-serve"}) > 0)
    for: 0m
    labels:
      severity: ticket
    annotations:
      summary: Vehicle {{ $labels.vehicle }} sent no frame for 2m
      description: 'The fleet monitor counted no frame of vehicle {{ $labels.vehicle }} for 2m while at least one service instance is up: the vehicle, its uplink or its client stopped.'
  - alert: M2OccEventsLost
    expr: sum by (source) (max_over_time(m2occ_monitor_frames_lost[10m]) - min_over_time(m2occ_monitor_frames_lost[10m])) > 0
    for: 0m
    labels:
      severity: ticket
    annotations:
      summary: 'Fleet events of {{ $labels.source }}: {{ $value }} frames lost'
      description: 'Frames that service instance {{ $labels.source }} published (its own numbering: boot and sequence) never reached the fleet monitors within 10m: more than the Zenoh caches hold was missed (a long router outage, a monitor whose backlog overflowed), so the dropout picture of its vehicles is incomplete. Summed over the monitor shards.'
  - alert: M2OccMonitorNotReady
    expr: m2occ_monitor_ready == 0
    for: 1m
    labels:
      severity: page
    annotations:
      summary: Fleet monitor {{ $labels.instance }} is not ready
      description: 'The fleet monitor {{ $labels.instance }} has not been ready for 1m: its ingest is not running, so it counts nothing and its vehicles'' dropout goes unseen; see its log and /readyz.'
  - alert: M2OccMonitorIngestRestarted
    expr: increase(m2occ_monitor_ingest_restarts_total[10m]) > 0
    for: 0m
    labels:
      severity: ticket
    annotations:
      summary: 'Fleet monitor {{ $labels.instance }}: ingest restarted {{ $value }} times'
      description: 'The ingest worker of fleet monitor {{ $labels.instance }} died and was started again within 10m: samples in flight then were not counted; its log has the traceback.'
- name: m2occ-service
  rules:
  - alert: M2OccServiceDown
    expr: up{job="m2occ-serve"} == 0
    for: 1m
    labels:
      severity: page
    annotations:
      summary: Service instance {{ $labels.instance }} is down
      description: Prometheus could not scrape {{ $labels.instance }} for 1m.
  - alert: M2OccServiceNotReady
    expr: m2occ_ready{job="m2occ-serve"} == 0
    for: 1m
    labels:
      severity: page
    annotations:
      summary: Service instance {{ $labels.instance }} is not ready
      description: '{{ $labels.instance }} answers but has not been ready for 1m (model not loaded, failed to load, or stuck draining): it takes no inference.'
  - alert: M2OccErrorRatio
    expr: sum by (instance) (rate(m2occ_requests_total{job="m2occ-serve",status=~"5[0-9][0-9]|INTERNAL|UNKNOWN|DATA_LOSS",status!="503"}[5m])) / clamp_min(sum by (instance) (rate(m2occ_requests_total{job="m2occ-serve"}[5m])), 1e-9) > 0.05
    for: 2m
    labels:
      severity: page
    annotations:
      summary: 'Service instance {{ $labels.instance }}: {{ $value | humanizePercentage }} of requests fail'
      description: More than 5% of the requests to {{ $labels.instance }} failed on the server's side (HTTP 5xx, gRPC INTERNAL/UNKNOWN/DATA_LOSS) over 5m; see its log.
  - alert: M2OccLatencyP95
    expr: histogram_quantile(0.95, sum by (instance, le) (rate(m2occ_request_latency_seconds_bucket{job="m2occ-serve",route=~"/v1/occupancy|/v2/models/m2occ/infer|grpc:Predict|grpc:PredictStream|grpc:ModelInfer"}[5m]))) > 2.0
    for: 5m
    labels:
      severity: ticket
    annotations:
      summary: 'Service instance {{ $labels.instance }}: p95 latency {{ $value | humanizeDuration }}'
      description: 'The 95th percentile of inference latency on {{ $labels.instance }} is above 2 s over 5m: the instance is saturated or its CPU throttled.'
  - alert: M2OccOverloadRefusals
    expr: sum by (instance) (rate(m2occ_requests_total{job="m2occ-serve",status=~"429|RESOURCE_EXHAUSTED"}[5m])) / clamp_min(sum by (instance) (rate(m2occ_requests_total{job="m2occ-serve"}[5m])), 1e-9) > 0.1
    for: 5m
    labels:
      severity: ticket
    annotations:
      summary: Service instance {{ $labels.instance }} refuses {{ $value | humanizePercentage }} of requests
      description: 'More than 10% of the requests to {{ $labels.instance }} were refused for overload (429 / RESOURCE_EXHAUSTED) over 5m: scale out or lower the request rate.'
  - alert: M2OccEventsDropped
    expr: increase(m2occ_events_dropped_total{job="m2occ-serve"}[10m]) > 0
    for: 0m
    labels:
      severity: ticket
    annotations:
      summary: Service instance {{ $labels.instance }} dropped {{ $value }} fleet events
      description: '{{ $labels.instance }} certainly lost Zenoh events over 10m (queue full, no session, or pushed out of a cache while disconnected from the router).'
