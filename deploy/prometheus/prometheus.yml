# Prometheus of the compose stack (deploy/compose.yaml): scrapes each service instance, the balancer and the fleet
# monitor, evaluates the alert rules (alerts.yml, written by `m2occ alert-rules`) and sends to the Alertmanager.
# The job names are the rules' (AlertSettings.service_job / monitor_job): rename both together.
global:
  scrape_interval: 10s
  evaluation_interval: 10s
rule_files:
  - /etc/prometheus/alerts.yml
alerting:
  alertmanagers:
    - static_configs:
        - targets: ["alertmanager:9093"]
scrape_configs:
  - job_name: m2occ-serve
    static_configs:
      - targets: ["m2occ-a:8080", "m2occ-b:8080"]  # each instance, not the balancer: per-instance series
  - job_name: m2occ-monitor
    static_configs:
      - targets: ["monitor:8090"]
  - job_name: haproxy  # the balancer's own exporter (deploy/haproxy/haproxy.cfg, frontend stats)
    static_configs:
      - targets: ["balancer:8404"]
