# Grafana datasource of the compose stack: the stack's Prometheus (the dashboard's ${datasource} default).
apiVersion: 1
datasources:
  - name: Prometheus
    type: prometheus
    uid: prometheus
    access: proxy
    url: http://prometheus:9090
    isDefault: true
