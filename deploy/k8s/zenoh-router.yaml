apiVersion: apps/v1
kind: Deployment
metadata:
  name: m2occ-zenoh-router
  labels: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: zenoh-router}
spec:
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: zenoh-router}
  template:
    metadata:
      labels: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: zenoh-router}
    spec:
      containers:
        - name: router
          image: m2occ-serve:0.1.0
          command: ["python", "-c"]
          args:
            - |
              import signal, threading, zenoh
              s = zenoh.open(zenoh.Config.from_file("/etc/zenoh/router.json5"))
              stop = threading.Event(); signal.signal(signal.SIGTERM, lambda *_: stop.set()); stop.wait(); s.close()
          ports: [{name: zenoh, containerPort: 7447}]
          volumeMounts:
            - {name: config, mountPath: /etc/zenoh}
            - {name: tls, mountPath: /etc/zenoh/tls, readOnly: true}  # router.json5 reads its certificates here
          resources:
            requests: {cpu: 100m, memory: 128Mi}
            limits: {cpu: "1", memory: 512Mi}
      volumes:
        - name: config
          configMap:
            name: m2occ-zenoh
            items: [{key: router.json5, path: router.json5}]
        - name: tls
          secret:
            secretName: m2occ-zenoh-tls  # README "Operating it": made from deploy/zenoh/make_certs.py's files
            items:
              - {key: ca.pem, path: ca.pem}
              - {key: router.pem, path: router.pem}
              - {key: router-key.pem, path: router-key.pem}
---
apiVersion: v1
kind: Service
metadata:
  name: m2occ-zenoh-router
spec:
  selector: {app.kubernetes.io/name: m2occ, app.kubernetes.io/component: zenoh-router}
  ports: [{name: zenoh, port: 7447, targetPort: zenoh}]
