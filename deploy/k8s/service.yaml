apiVersion: v1
kind: Service
metadata:
  name: m2occ
  labels: {app.kubernetes.io/name: m2occ}
spec:
  selector: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: inference}
  ports:
    - {name: http, port: 8080, targetPort: http}
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
---
# Headless: the DNS name resolves to every ready pod, so a gRPC client balances per call itself
# (m2occ.client: Client(grpc="dns:///m2occ-grpc.<namespace>.svc.cluster.local:50051"), grpc-core's round_robin with
# health checks). Through the Service above, one long-lived HTTP/2 connection stays on the pod it first reached.
apiVersion: v1
kind: Service
metadata:
  name: m2occ-grpc
  labels: {app.kubernetes.io/name: m2occ}
spec:
  clusterIP: None
  selector: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: inference}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
