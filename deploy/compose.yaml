# Service + Zenoh router + fleet monitor on one host:  docker compose -f deploy/compose.yaml up
services:
  zenoh-router:
    image: m2occ-serve:0.1.0
    entrypoint: ["python", "/etc/zenoh/router.py", "--config", "/etc/zenoh/router.json5"]
    volumes:
      - ./zenoh:/etc/zenoh:ro
    ports: ["7447:7447"]
  m2occ:
    image: m2occ-serve:0.1.0
    build: {context: .., dockerfile: deploy/Dockerfile}
    command: ["serve", "--zenoh-mode", "client", "--zenoh-connect", "tcp/zenoh-router:7447"]
    ports: ["8080:8080", "50051:50051"]
    environment:
      M2OCC_QUEUE_SIZE: "4"
    depends_on: [zenoh-router]
    stop_grace_period: 45s
  monitor:
    image: m2occ-serve:0.1.0
    command: ["monitor", "--mode", "client", "--connect", "tcp/zenoh-router:7447", "--host", "0.0.0.0",
              "--http-port", "8090", "--no-tui"]
    ports: ["8090:8090"]
    depends_on: [zenoh-router]
