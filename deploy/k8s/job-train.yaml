# Data-parallel training of the paper config on N GPU nodes: an Indexed Job (pod i = node rank i) plus a
# headless Service so that pod 0 is reachable as m2occ-train-0.m2occ-train, torchrun's rendezvous point.
# torchrun reads its arguments from PET_* variables; each node runs PET_NPROC_PER_NODE ranks (one per GPU),
# and `m2occ train` splits the global --batch-size over all of them (here 2 x 8 = 16 ranks, batch 16, as
# SurroundOcc's 1 sample per GPU). Rank 0 writes the run folder; a resubmitted Job resumes from it. The
# image must be the GPU variant (deploy/README.md: CUDA torch wheels).
apiVersion: v1
kind: Service
metadata:
  name: m2occ-train
spec:
  clusterIP: None
  selector:
    job-name: m2occ-train
  ports:
    - {name: rendezvous, port: 29500}
---
apiVersion: batch/v1
kind: Job
metadata:
  name: m2occ-train
spec:
  completionMode: Indexed
  completions: 2
  parallelism: 2
  backoffLimit: 0  # a lost rank stops the whole run; resubmitting the Job resumes from the last saved state
  template:
    spec:
      subdomain: m2occ-train
      restartPolicy: Never
      # A deleted or pre-empted pod gets SIGTERM (torchrun passes it to the ranks): every rank finishes the step
      # in progress and rank 0 saves the run's state before exiting; the default 30 s may not cover a paper-config
      # step plus the save.
      terminationGracePeriodSeconds: 180
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: train
          image: m2occ-serve-gpu:0.1.0
          command: ["torchrun"]
          args: ["/usr/local/bin/m2occ", "train", "--config", "paper", "--variant", "mmr_fmm",
                 "--data", "/data/nuscenes", "--split", "train", "--out", "/runs/paper-mmr_fmm",
                 "--batch-size", "16", "--steps", "42000", "--lr", "2e-4", "--backbone-lr-mult", "0.1",
                 "--warmup", "500", "--device", "cuda", "--amp", "bf16", "--workers", "4", "--no-progress"]
          env:
            - {name: PET_NNODES, value: "2"}
            - {name: PET_NPROC_PER_NODE, value: "8"}
            - {name: PET_MASTER_ADDR, value: m2occ-train-0.m2occ-train}
            - {name: PET_MASTER_PORT, value: "29500"}
            - name: PET_NODE_RANK
              valueFrom:
                fieldRef: {fieldPath: "metadata.annotations['batch.kubernetes.io/job-completion-index']"}
            - {name: OMP_NUM_THREADS, value: "4"}
          ports:
            - {name: rendezvous, containerPort: 29500}
          resources:
            requests: {cpu: "32", memory: 256Gi, nvidia.com/gpu: "8"}
            limits: {memory: 384Gi, nvidia.com/gpu: "8"}
          volumeMounts:
            - {name: data, mountPath: /data, readOnly: true}
            - {name: runs, mountPath: /runs}
            - {name: shm, mountPath: /dev/shm}  # DataLoader workers share batches through shared memory
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: m2occ-dataset, readOnly: true}
        - name: runs
          persistentVolumeClaim: {claimName: m2occ-runs}
        - name: shm
          emptyDir: {medium: Memory, sizeLimit: 32Gi}
