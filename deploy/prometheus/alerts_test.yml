# `promtool test rules deploy/prometheus/alerts_test.yml` (tests/unit/test_alert_rules.py runs it in CI):
# every rule of alerts.yml on both sides of its threshold, at the defaults of m2occ.monitor.alerts.AlertSettings.
rule_files:
  - alerts.yml
evaluation_interval: 1m

tests:
  # --- M2OccCameraDropout: > 20 % of a vehicle's frames over 5m, >= 10 frames, for 2m ---------------------
  - interval: 1m
    input_series:
      - series: 'm2occ_monitor_frames_total{job="m2occ-monitor",instance="mon:8090",vehicle="v1"}'
        values: '0+12x30'
      - series: 'm2occ_monitor_missing_total{job="m2occ-monitor",instance="mon:8090",vehicle="v1",camera="CAM_BACK"}'
        values: '0+6x30'   # 50 % of v1's frames: fires
      - series: 'm2occ_monitor_missing_total{job="m2occ-monitor",instance="mon:8090",vehicle="v1",camera="CAM_FRONT"}'
        values: '0+2.4x30' # exactly 20 %: the edge, does not fire
      - series: 'm2occ_monitor_frames_total{job="m2occ-monitor",instance="mon:8090",vehicle="v2"}'
        values: '0+12x30'
      - series: 'm2occ_monitor_missing_total{job="m2occ-monitor",instance="mon:8090",vehicle="v2",camera="CAM_BACK"}'
        values: '0+3x30'   # 25 % of v2's: fires for v2 only
      - series: 'm2occ_monitor_frames_total{job="m2occ-monitor",instance="mon:8090",vehicle="v3"}'
        values: '0+1.8x30' # 9 frames in 5m: below min_frames
      - series: 'm2occ_monitor_missing_total{job="m2occ-monitor",instance="mon:8090",vehicle="v3",camera="CAM_BACK"}'
        values: '0+1.8x30' # 100 % of too few frames: does not fire
    alert_rule_test:
      - eval_time: 2m    # the condition holds from 1m, pending for 2m: nothing yet
        alertname: M2OccCameraDropout
        exp_alerts: []
      - eval_time: 10m
        alertname: M2OccCameraDropout
        exp_alerts:
          - exp_labels: {severity: page, vehicle: v1, camera: CAM_BACK}
            exp_annotations:
              summary: 'Vehicle v1: CAM_BACK missing in 50% of its frames'
              description: "CAM_BACK of vehicle v1 was missing in more than 20% of the vehicle's frames over 5m (MMR is reconstructing it; the occupancy in its sector rests on its neighbours). Check the camera and its cabling."
          - exp_labels: {severity: page, vehicle: v2, camera: CAM_BACK}
            exp_annotations:
              summary: 'Vehicle v2: CAM_BACK missing in 25% of its frames'
              description: "CAM_BACK of vehicle v2 was missing in more than 20% of the vehicle's frames over 5m (MMR is reconstructing it; the occupancy in its sector rests on its neighbours). Check the camera and its cabling."
  - interval: 1m    # the camera comes back: the alert resolves
    input_series:
      - series: 'm2occ_monitor_frames_total{job="m2occ-monitor",instance="mon:8090",vehicle="v1"}'
        values: '0+12x40'
      - series: 'm2occ_monitor_missing_total{job="m2occ-monitor",instance="mon:8090",vehicle="v1",camera="CAM_BACK"}'
        values: '0+6x15 90x25'
    alert_rule_test:
      - eval_time: 12m
        alertname: M2OccCameraDropout
        exp_alerts:
          - exp_labels: {severity: page, vehicle: v1, camera: CAM_BACK}
            exp_annotations:
              summary: 'Vehicle v1: CAM_BACK missing in 50% of its frames'
              description: "CAM_BACK of vehicle v1 was missing in more than 20% of the vehicle's frames over 5m (MMR is reconstructing it; the occupancy in its sector rests on its neighbours). Check the camera and its cabling."
      - eval_time: 25m
        alertname: M2OccCameraDropout
        exp_alerts: []

  # --- M2OccVehicleStale: no frame for 2m while a service is up ----------------------------------------------
  - interval: 1m
    input_series:
      - series: 'm2occ_monitor_frames_total{job="m2occ-monitor",instance="mon:8090",vehicle="v1"}'
        values: '0+10x10 100x10'   # stops at 10m
      - series: 'm2occ_monitor_frames_total{job="m2occ-monitor",instance="mon:8090",vehicle="v2"}'
        values: '0+10x20'          # keeps sending
      - series: 'up{job="m2occ-serve",instance="svc:8080"}'
        values: '1x20'
    alert_rule_test:
      - eval_time: 11m             # 1 minute without frames: not yet
        alertname: M2OccVehicleStale
        exp_alerts: []
      - eval_time: 13m
        alertname: M2OccVehicleStale
        exp_alerts:
          - exp_labels: {severity: ticket, vehicle: v1}
            exp_annotations:
              summary: 'Vehicle v1 sent no frame for 2m'
              description: 'The fleet monitor counted no frame of vehicle v1 for 2m while at least one service instance is up: the vehicle, its uplink or its client stopped.'
  - interval: 1m                   # every service down: no vehicle is stale (M2OccServiceDown pages instead)
    input_series:
      - series: 'm2occ_monitor_frames_total{job="m2occ-monitor",instance="mon:8090",vehicle="v1"}'
        values: '0+10x10 100x10'
      - series: 'up{job="m2occ-serve",instance="svc:8080"}'
        values: '1x10 0x10'
    alert_rule_test:
      - eval_time: 15m
        alertname: M2OccVehicleStale
        exp_alerts: []

  # --- M2OccEventsLost: lost frames of one source grow within 10m, summed over two monitor shards ---------
  - interval: 1m
    input_series:
      - series: 'm2occ_monitor_frames_lost{job="m2occ-monitor",instance="mon-0:8090",source="svc-a"}'
        values: '0x5 2x30'
      - series: 'm2occ_monitor_frames_lost{job="m2occ-monitor",instance="mon-1:8090",source="svc-a"}'
        values: '0x5 1x30'         # the other shard lost one more of svc-a's frames: 3 in all
      - series: 'm2occ_monitor_frames_lost{job="m2occ-monitor",instance="mon-0:8090",source="svc-b"}'
        values: '2x35'             # lost long ago, constant: nothing new
      - series: 'm2occ_monitor_frames_lost{job="m2occ-monitor",instance="mon-1:8090",source="svc-b"}'
        values: '0x35'
    alert_rule_test:
      - eval_time: 8m
        alertname: M2OccEventsLost
        exp_alerts:
          - exp_labels: {severity: ticket, source: svc-a}
            exp_annotations:
              summary: 'Fleet events of svc-a: 3 frames lost'
              description: 'Frames that service instance svc-a published (its own numbering: boot and sequence) never reached the fleet monitors within 10m: more than the Zenoh caches hold was missed (a long router outage, a monitor whose backlog overflowed), so the dropout picture of its vehicles is incomplete. Summed over the monitor shards.'
      - eval_time: 30m             # nothing lost in the last 10 minutes
        alertname: M2OccEventsLost
        exp_alerts: []

  # --- M2OccServiceDown / M2OccServiceNotReady: for 1m ------------------------------------------------------
  - interval: 15s
    input_series:
      - series: 'up{job="m2occ-serve",instance="a:8080"}'
        values: '1x4 0x8'
      - series: 'up{job="m2occ-serve",instance="b:8080"}'
        values: '1x4 0x2 1x6'      # 30 s down: below the 1m
      - series: 'm2occ_ready{job="m2occ-serve",instance="a:8080"}'
        values: '1x12'
      - series: 'm2occ_ready{job="m2occ-serve",instance="b:8080"}'
        values: '1x4 0x8'
    alert_rule_test:
      - eval_time: 3m30s          # pending from the 2m evaluation, firing from 3m
        alertname: M2OccServiceDown
        exp_alerts:
          - exp_labels: {severity: page, instance: "a:8080", job: m2occ-serve}
            exp_annotations:
              summary: 'Service instance a:8080 is down'
              description: 'Prometheus could not scrape a:8080 for 1m.'
      - eval_time: 30s
        alertname: M2OccServiceDown
        exp_alerts: []
      - eval_time: 3m30s
        alertname: M2OccServiceNotReady
        exp_alerts:
          - exp_labels: {severity: page, instance: "b:8080", job: m2occ-serve}
            exp_annotations:
              summary: 'Service instance b:8080 is not ready'
              description: 'b:8080 answers but has not been ready for 1m (model not loaded, failed to load, or stuck draining): it takes no inference.'
      - eval_time: 1m30s           # not ready for 30 s only
        alertname: M2OccServiceNotReady
        exp_alerts: []

  # --- M2OccErrorRatio: > 5 % server-side failures over 5m, for 2m ------------------------------------------
  - interval: 1m
    input_series:
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",status="200"}'
        values: '0+90x20'
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",status="500"}'
        values: '0+10x20'          # 10 %: fires
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="b:8080",route="/v1/occupancy",status="200"}'
        values: '0+95x20'
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="b:8080",route="grpc:Predict",status="INTERNAL"}'
        values: '0+5x20'           # exactly 5 %: the edge, does not fire
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="c:8080",route="/v1/occupancy",status="200"}'
        values: '0+50x20'
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="c:8080",route="/v1/occupancy",status="422"}'
        values: '0+50x20'          # clients' bad requests are not the service's errors
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="c:8080",route="/v1/occupancy",status="503"}'
        values: '0+50x20'          # nor is draining
    alert_rule_test:
      - eval_time: 12m
        alertname: M2OccErrorRatio
        exp_alerts:
          - exp_labels: {severity: page, instance: "a:8080"}
            exp_annotations:
              summary: 'Service instance a:8080: 10% of requests fail'
              description: "More than 5% of the requests to a:8080 failed on the server's side (HTTP 5xx, gRPC INTERNAL/UNKNOWN/DATA_LOSS) over 5m; see its log."
      - eval_time: 2m              # holds from 1m, not yet for 2m
        alertname: M2OccErrorRatio
        exp_alerts: []

  # --- M2OccLatencyP95: p95 of inference routes > 2 s over 5m, for 5m ---------------------------------------
  - interval: 1m
    input_series:  # instance a: all requests between 2.5 and 5 s; instance b: all under 1 s; health checks ignored
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",le="1.0"}'
        values: '0x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",le="2.5"}'
        values: '0x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",le="5.0"}'
        values: '0+10x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",le="+Inf"}'
        values: '0+10x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="b:8080",route="grpc:Predict",le="1.0"}'
        values: '0+10x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="b:8080",route="grpc:Predict",le="2.5"}'
        values: '0+10x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="b:8080",route="grpc:Predict",le="5.0"}'
        values: '0+10x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="b:8080",route="grpc:Predict",le="+Inf"}'
        values: '0+10x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="b:8080",route="/healthz",le="5.0"}'
        values: '0x30'
      - series: 'm2occ_request_latency_seconds_bucket{job="m2occ-serve",instance="b:8080",route="/healthz",le="+Inf"}'
        values: '0+10x30'         # slow probes are not inference latency
    alert_rule_test:
      - eval_time: 15m
        alertname: M2OccLatencyP95
        exp_alerts:
          - exp_labels: {severity: ticket, instance: "a:8080"}
            exp_annotations:
              summary: 'Service instance a:8080: p95 latency 4.875s'
              description: 'The 95th percentile of inference latency on a:8080 is above 2 s over 5m: the instance is saturated or its CPU throttled.'
      - eval_time: 5m              # holds from 1m, not yet for 5m
        alertname: M2OccLatencyP95
        exp_alerts: []

  # --- M2OccOverloadRefusals: > 10 % refused for overload over 5m, for 5m -----------------------------------
  - interval: 1m
    input_series:
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",status="200"}'
        values: '0+70x30'
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="a:8080",route="/v1/occupancy",status="429"}'
        values: '0+20x30'
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="a:8080",route="grpc:Predict",status="RESOURCE_EXHAUSTED"}'
        values: '0+10x30'          # 30 % in all: fires
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="b:8080",route="/v1/occupancy",status="200"}'
        values: '0+90x30'
      - series: 'm2occ_requests_total{job="m2occ-serve",instance="b:8080",route="/v1/occupancy",status="429"}'
        values: '0+10x30'          # exactly 10 %: the edge, does not fire
    alert_rule_test:
      - eval_time: 15m
        alertname: M2OccOverloadRefusals
        exp_alerts:
          - exp_labels: {severity: ticket, instance: "a:8080"}
            exp_annotations:
              summary: 'Service instance a:8080 refuses 30% of requests'
              description: 'More than 10% of the requests to a:8080 were refused for overload (429 / RESOURCE_EXHAUSTED) over 5m: scale out or lower the request rate.'
      - eval_time: 5m              # holds from 1m, not yet for 5m
        alertname: M2OccOverloadRefusals
        exp_alerts: []

  # --- M2OccEventsDropped: any event certainly lost within 10m ----------------------------------------------
  - interval: 1m
    input_series:
      - series: 'm2occ_events_dropped_total{job="m2occ-serve",instance="a:8080"}'
        values: '0x10 4x30'
      - series: 'm2occ_events_dropped_total{job="m2occ-serve",instance="b:8080"}'
        values: '0x40'
    alert_rule_test:
      - eval_time: 12m
        alertname: M2OccEventsDropped
        exp_alerts:
          - exp_labels: {severity: ticket, instance: "a:8080", job: m2occ-serve}
            exp_annotations:
              summary: 'Service instance a:8080 dropped 4 fleet events'
              description: 'a:8080 certainly lost Zenoh events over 10m (queue full, no session, or pushed out of a cache while disconnected from the router).'
      - eval_time: 35m
        alertname: M2OccEventsDropped
        exp_alerts: []

  # --- M2OccMonitorNotReady: a monitor not ready for 1m ------------------------------------------------------
  - interval: 1m
    input_series:
      - series: 'm2occ_monitor_ready{job="m2occ-monitor",instance="mon:8090"}'
        values: '1x3 0x10'
      - series: 'm2occ_monitor_ready{job="m2occ-monitor",instance="mon2:8090"}'
        values: '1x13'
    alert_rule_test:
      - eval_time: 3m              # ready
        alertname: M2OccMonitorNotReady
        exp_alerts: []
      - eval_time: 6m
        alertname: M2OccMonitorNotReady
        exp_alerts:
          - exp_labels: {severity: page, instance: "mon:8090", job: m2occ-monitor}
            exp_annotations:
              summary: 'Fleet monitor mon:8090 is not ready'
              description: 'The fleet monitor mon:8090 has not been ready for 1m: its ingest is not running, so it counts nothing and its vehicles'' dropout goes unseen; see its log and /readyz.'

  # --- M2OccMonitorIngestRestarted: any restart of the ingest within 10m ---------------------------------------
  - interval: 1m
    input_series:
      - series: 'm2occ_monitor_ingest_restarts_total{job="m2occ-monitor",instance="mon:8090"}'
        values: '0x10 1x30'
    alert_rule_test:
      - eval_time: 9m
        alertname: M2OccMonitorIngestRestarted
        exp_alerts: []
      - eval_time: 12m
        alertname: M2OccMonitorIngestRestarted
        exp_alerts:
          - exp_labels: {severity: ticket, instance: "mon:8090", job: m2occ-monitor}
            exp_annotations:
              summary: 'Fleet monitor mon:8090: ingest restarted 1 times'
              description: 'The ingest worker of fleet monitor mon:8090 died and was started again within 10m: samples in flight then were not counted; its log has the traceback.'
