apiVersion: apps/v1
kind: Deployment
metadata:
  name: m2occ
  labels: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: inference}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: inference}
  template:
    metadata:
      labels: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: inference}
    spec:
      # longer than --drain-seconds (30): in-flight requests finish before the kubelet's SIGKILL
      terminationGracePeriodSeconds: 45
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: m2occ
          image: m2occ-serve:0.1.0
          args: ["serve", "--drain-seconds", "30"]
          ports:
            - {name: http, containerPort: 8080}
            - {name: grpc, containerPort: 50051}
          env:
            - {name: M2OCC_HOST, value: "0.0.0.0"}
            - {name: M2OCC_QUEUE_SIZE, value: "4"}
            - {name: M2OCC_THREADS, value: "2"}
            - name: M2OCC_INSTANCE
              valueFrom: {fieldRef: {fieldPath: metadata.name}}
          envFrom:
            - configMapRef: {name: m2occ-zenoh}
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "2", memory: 3Gi}
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          startupProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 2
            failureThreshold: 60
          securityContext: {allowPrivilegeEscalation: false, readOnlyRootFilesystem: true}
          volumeMounts:
            - {name: tmp, mountPath: /tmp}  # multipart uploads over 1 MB spool to disk
      volumes:
        - name: tmp
          emptyDir: {sizeLimit: 256Mi}
