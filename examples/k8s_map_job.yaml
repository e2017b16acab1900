# A line-sail map as a Kubernetes Indexed Job: each pod runs the cells whose index mod
# `completions` is its JOB_COMPLETION_INDEX (`--shard auto` reads it) and writes a part
# file to a shared volume; then
#
#   kubectl apply -f examples/k8s_map_job.yaml
#   kubectl wait --for=condition=complete job/linesail-map --timeout=1h
#   kubectl run linesail-merge --rm -i --restart=Never --image=$IMAGE \
#     --overrides='...mount the same claim at /out...' -- \
#     merge /out/part_*.json --out /out/map.csv
#
# (or run the merge on any machine that has the parts: the merge checks that every part is
# of the same study and that no cell is missing or doubled, naming any that is).
# The image is the headless linesail that `Containerfile` packages (docs/guide/studies.md,
# "Clusters"): the binary alone, no shell, so the command is the program itself and
# Kubernetes expands $(JOB_COMPLETION_INDEX) in its arguments. The headless build writes
# CSV and JSON; a PNG map comes from a merge with the full linesail. The claim is any
# ReadWriteMany volume.
apiVersion: batch/v1
kind: Job
metadata:
  name: linesail-map
spec:
  completionMode: Indexed
  completions: 16        # the shard count: keep --shards below equal to it
  parallelism: 16
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: map
          image: registry.example.com/linesail-headless:0.1.0
          command: ["/linesail"]
          args:
            - map
            - f111
            - --x
            - flight.aoa_deg=0:40:81
            - --y
            - pilot.cds_scale=0.25:4:61
            - --shard
            - auto
            - --shards
            - "16"
            - --part
            - /out/part_$(JOB_COMPLETION_INDEX).json
          resources:
            requests:
              cpu: "4"
              memory: 1Gi
          env:
            - name: RAYON_NUM_THREADS
              value: "4"
          volumeMounts:
            - name: out
              mountPath: /out
      volumes:
        - name: out
          persistentVolumeClaim:
            claimName: linesail-out
