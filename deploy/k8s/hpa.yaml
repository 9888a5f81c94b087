apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: m2occ
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: m2occ}
  minReplicas: 2
  maxReplicas: 20
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
