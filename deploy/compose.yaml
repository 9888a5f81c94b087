# Two service instances behind HAProxy + Zenoh router + fleet monitor + Prometheus, Alertmanager and Grafana on one host:  docker compose -f deploy/compose.yaml up
services:
  # Zenoh over mutual TLS with the fleet's access control (deploy/zenoh/router.json5). Make the lab's certificates
  # first (README "Operating it"): python deploy/zenoh/make_certs.py deploy/zenoh/certs --router zenoh-router
  #   --router localhost --instances m2occ-a m2occ-b --monitors m2occ-monitor; then chown -R 10001 deploy/zenoh/certs
  zenoh-router:
    image: m2occ-serve:0.1.0
    entrypoint: ["python", "/etc/zenoh/router.py", "--config", "/etc/zenoh/router.json5"]
    volumes:
      - ./zenoh:/etc/zenoh:ro
      - ./zenoh/certs:/etc/zenoh/tls:ro
    ports: ["7447:7447"]
  # Two instances behind HAProxy (deploy/haproxy/haproxy.cfg, the configuration tests/integration/test_failover.py
  # runs): clients use the balancer's ports, 8080 (REST) and 50051 (gRPC, balanced per call); the instances' own
  # ports stay inside the compose network. More replicas: copy m2occ-b (with a certificate of its own, named in
  # the router's --instances) and add its server lines to haproxy.cfg.
  m2occ-a: &m2occ
    image: m2occ-serve:0.1.0
    build: {context: .., dockerfile: deploy/Dockerfile}
    command: ["serve", "--zenoh-mode", "client", "--zenoh-connect", "tls/zenoh-router:7447", "--instance", "m2occ-a"]
    expose: ["8080", "50051"]
    environment:
      M2OCC_QUEUE_SIZE: "4"
      M2OCC_ZENOH_TLS_ROOT_CA: /zenoh-tls/ca.pem
      M2OCC_ZENOH_TLS_CERT: /zenoh-tls/m2occ-a.pem
      M2OCC_ZENOH_TLS_KEY: /zenoh-tls/m2occ-a-key.pem
    volumes:
      - ./zenoh/certs:/zenoh-tls:ro
    depends_on: [zenoh-router]
    stop_grace_period: 45s
  m2occ-b:
    <<: *m2occ
    command: ["serve", "--zenoh-mode", "client", "--zenoh-connect", "tls/zenoh-router:7447", "--instance", "m2occ-b"]
    environment:  # its own certificate: the router lets each speak only as itself (deploy/zenoh/router.json5)
      M2OCC_QUEUE_SIZE: "4"
      M2OCC_ZENOH_TLS_ROOT_CA: /zenoh-tls/ca.pem
      M2OCC_ZENOH_TLS_CERT: /zenoh-tls/m2occ-b.pem
      M2OCC_ZENOH_TLS_KEY: /zenoh-tls/m2occ-b-key.pem
  balancer:
    image: haproxy:2.6
    volumes:
      - ./haproxy/haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro
    ports: ["8080:8080", "50051:50051", "8404:8404"]
    depends_on: [m2occ-a, m2occ-b]
  monitor:
    image: m2occ-serve:0.1.0
    command: ["monitor", "--mode", "client", "--connect", "tls/zenoh-router:7447", "--host", "0.0.0.0",
              "--http-port", "8090", "--no-tui"]
    environment:
      M2OCC_ZENOH_TLS_ROOT_CA: /zenoh-tls/ca.pem
      M2OCC_ZENOH_TLS_CERT: /zenoh-tls/m2occ-monitor.pem
      M2OCC_ZENOH_TLS_KEY: /zenoh-tls/m2occ-monitor-key.pem
    volumes:
      - ./zenoh/certs:/zenoh-tls:ro
    ports: ["8090:8090"]
    depends_on: [zenoh-router]
  # Operating it (README "Operating it"): Prometheus scrapes the service and the monitor and evaluates the alert
  # rules, Alertmanager says who is told (deploy/alertmanager/alertmanager.yml), Grafana shows the dashboard
  # (deploy/grafana/dashboard.py) on the provisioned Prometheus datasource.
  prometheus:
    image: prom/prometheus:v2.53.5
    volumes:
      - ./prometheus/prometheus.yml:/etc/prometheus/prometheus.yml:ro
      - ./prometheus/alerts.yml:/etc/prometheus/alerts.yml:ro
    ports: ["9090:9090"]
    depends_on: [m2occ-a, m2occ-b, balancer, monitor, alertmanager]
  alertmanager:
    image: prom/alertmanager:v0.28.1
    volumes:
      - ./alertmanager/alertmanager.yml:/etc/alertmanager/alertmanager.yml:ro
    ports: ["9093:9093"]
  grafana:
    image: grafana/grafana:12.0.2
    environment:
      GF_AUTH_ANONYMOUS_ENABLED: "true"
      GF_AUTH_ANONYMOUS_ORG_ROLE: Viewer
    volumes:
      - ./grafana/provisioning:/etc/grafana/provisioning:ro
      - ./grafana/dashboards:/var/lib/grafana/dashboards:ro
    ports: ["3000:3000"]
    depends_on: [prometheus]
