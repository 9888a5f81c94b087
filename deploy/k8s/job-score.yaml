# Batch scoring as an Indexed Job: pod i scores shard i of `completions`. m2occ score reads the shard from
# JOB_COMPLETION_INDEX (set by Kubernetes) and M2OCC_SHARDS (keep it equal to completions). A pod that
# dies is retried and resumes: outputs are atomic and verified, nothing is scored twice.
apiVersion: batch/v1
kind: Job
metadata:
  name: m2occ-score
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 4
  backoffLimitPerIndex: 3
  maxFailedIndexes: 2
  template:
    spec:
      restartPolicy: Never
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: score
          image: m2occ-serve:0.1.0
          args: ["score", "--data", "/data", "--split", "val", "--out", "/results/run-1", "--protocol", "paper",
                 "--workers", "2", "--no-progress"]
          env:
            - {name: M2OCC_SHARDS, value: "8"}
            - {name: OMP_NUM_THREADS, value: "2"}
          resources:
            requests: {cpu: "2", memory: 3Gi}
            limits: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - {name: data, mountPath: /data, readOnly: true}
            - {name: results, mountPath: /results}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: m2occ-dataset, readOnly: true}
        - name: results
          persistentVolumeClaim: {claimName: m2occ-results}
