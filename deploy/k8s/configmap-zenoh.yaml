apiVersion: v1
kind: ConfigMap
metadata:
  name: m2occ-zenoh
  labels: {app.kubernetes.io/name: m2occ}
data:
  # The services connect to this router as Zenoh clients (see zenoh-router.yaml).
  M2OCC_ZENOH_MODE: client
  M2OCC_ZENOH_CONNECT: tcp/m2occ-zenoh-router:7447
  router.json5: |
    {
      mode: "router",
      listen: { endpoints: ["tcp/0.0.0.0:7447"] },
      scouting: { multicast: { enabled: false }, gossip: { enabled: true } },
    }
