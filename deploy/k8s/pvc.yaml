# Shared volumes of the batch scoring: the dataset (read-only) and the results (all shards write here).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: m2occ-dataset
spec:
  accessModes: [ReadOnlyMany]
  resources: {requests: {storage: 200Gi}}
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: m2occ-results
spec:
  accessModes: [ReadWriteMany]
  resources: {requests: {storage: 20Gi}}
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: m2occ-runs
spec:
  accessModes: [ReadWriteMany]
  resources: {requests: {storage: 50Gi}}
