# ecodrive sweep as a Kubernetes Indexed Job: one pod per shard.
#
#   kubectl create configmap ecodrive-grid --from-file=grid.toml
#   kubectl apply -f tools/cluster/k8s-indexed-job.yaml
#   kubectl wait --for=condition=complete job/ecodrive-sweep --timeout=2h
#   # then, in any pod that mounts the volume (or after copying it out):
#   ecodrive sweep merge /results/shard-*-of-16 --out /results/merged
#
# Kubernetes sets JOB_COMPLETION_INDEX = 0..completions-1 in each pod; the
# shard is JOB_COMPLETION_INDEX+1 of `completions`. Keep SHARDS equal to
# `completions`. A pod that fails is retried with the same index (up to
# backoffLimitPerIndex), and since a shard's result depends only on the grid
# and the shard, a retry writes the same table.
apiVersion: batch/v1
kind: Job
metadata:
  name: ecodrive-sweep
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: ghcr.io/example/ecodrive:latest   # an image with the ecodrive binary
          env:
            - name: SHARDS
              value: "16"
          command: ["/bin/sh", "-c"]
          args:
            - |
              set -eu
              I=$((JOB_COMPLETION_INDEX + 1))
              DIR=$(printf '/results/shard-%04d-of-%d' "$I" "$SHARDS")
              mkdir -p "$DIR"
              exec ecodrive sweep --grid /grid/grid.toml --shard "$I/$SHARDS" \
                --threads 4 --quiet --out "$DIR"
          resources:
            requests: { cpu: "4", memory: 2Gi }
            limits: { cpu: "4", memory: 2Gi }
          volumeMounts:
            - { name: grid, mountPath: /grid, readOnly: true }
            - { name: results, mountPath: /results }
      volumes:
        - name: grid
          configMap: { name: ecodrive-grid }
        - name: results
          persistentVolumeClaim: { claimName: ecodrive-results }   # ReadWriteMany
