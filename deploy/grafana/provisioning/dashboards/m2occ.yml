# Grafana dashboard provider of the compose stack: loads deploy/grafana/dashboards/ (m2occ.json is written
# by deploy/grafana/dashboard.py; edit that and regenerate).
apiVersion: 1
providers:
  - name: m2occ
    folder: M²-Occ
    type: file
    allowUiUpdates: false
    options:
      path: /var/lib/grafana/dashboards
