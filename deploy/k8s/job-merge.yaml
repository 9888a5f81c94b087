# After m2occ-score completes: merge the shards into results.json / .md / .csv / .png.
#   kubectl wait --for=condition=complete job/m2occ-score --timeout=24h && kubectl apply -f deploy/k8s/job-merge.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: m2occ-score-merge
spec:
  completions: 1
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: merge
          image: m2occ-serve:0.1.0
          args: ["score-merge", "--out", "/results/run-1"]
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {cpu: "1", memory: 2Gi}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: m2occ-results}
