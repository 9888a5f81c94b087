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
            # Hostile-client bounds (README "Hardening"): headers within 5 s, at most 512 open HTTP connections
            # per pod, gRPC connections idle 5 min closed and asked to reconnect after 30 min (rebalancing).
            - {name: M2OCC_HTTP_HEADER_TIMEOUT, value: "5"}
            - {name: M2OCC_MAX_CONNECTIONS, value: "512"}
            - {name: M2OCC_GRPC_MAX_CONNECTION_IDLE_S, value: "300"}
            - {name: M2OCC_GRPC_MAX_CONNECTION_AGE_S, value: "1800"}
            # mTLS for vehicles: mount a Secret with the server pair and the fleet CA, then set
            # M2OCC_TLS_CERT=/tls/tls.crt M2OCC_TLS_KEY=/tls/tls.key M2OCC_TLS_CLIENT_CA=/tls/ca.crt
            # (and M2OCC_ALLOWED_CLIENTS=veh-1,veh-2 to name who may call); probes then need exec or a sidecar.
            # The instance id names this pod's Zenoh keys; the router lets the shared certificate (CN m2occ-serve)
            # speak only as an instance of its pool, m2occ-serve-$* (deploy/zenoh/router.json5, m2occ zenoh-acl).
            - name: POD_NAME
              valueFrom: {fieldRef: {fieldPath: metadata.name}}
            - {name: M2OCC_INSTANCE, value: "m2occ-serve-$(POD_NAME)"}
            # --runtime auto (the default) caches its measured choice, the exported graph and OpenVINO's compiled
            # model here: a restarted container is ready in ~5 s instead of measuring again (~20 s).
            - {name: M2OCC_CACHE_DIR, value: /cache}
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
            - {name: cache, mountPath: /cache}
            - {name: zenoh-tls, mountPath: /zenoh-tls, readOnly: true}  # the m2occ-zenoh ConfigMap names these files
      volumes:
        - name: tmp
          emptyDir: {sizeLimit: 256Mi}
        - name: cache
          emptyDir: {sizeLimit: 512Mi}
        - name: zenoh-tls
          secret:
            secretName: m2occ-zenoh-tls  # the instance role's certificate: its common name is m2occ-serve
            items:
              - {key: ca.pem, path: ca.pem}
              - {key: m2occ-serve.pem, path: m2occ-serve.pem}
              - {key: m2occ-serve-key.pem, path: m2occ-serve-key.pem}
