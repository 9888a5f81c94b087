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
