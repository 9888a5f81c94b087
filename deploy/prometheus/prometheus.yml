# Prometheus of the compose stack (deploy/compose.yaml): scrapes the service and the fleet monitor, evaluates
# the alert rules (alerts.yml, written by `m2occ alert-rules`) and sends to the Alertmanager.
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
      - targets: ["m2occ:8080"]
  - job_name: m2occ-monitor
    static_configs:
      - targets: ["monitor:8090"]
