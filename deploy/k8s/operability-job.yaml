# An operability study as a Kubernetes Indexed Job: one shard per completion index.
#
#   kubectl apply -f deploy/k8s/operability-job.yaml
#   kubectl wait --for=condition=complete job/gangway-operability --timeout=24h
#   # then, from any pod with the volume mounted (or after copying the shards out):
#   gangway operability merge /results --out /results/operability
#
# JOB_COMPLETION_INDEX runs 0...N-1; the shard is index + 1 of N = completions. Change
# completions and SHARDS together. The image is any image holding the gangway binary
# (cargo build --release; copy target/release/gangway into it); the volume is shared by all
# pods (ReadWriteMany), and each shard writes its own file, shard-K-of-N.json.
apiVersion: batch/v1
kind: Job
metadata:
  name: gangway-operability
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.com/gangway:0.1.0
          env:
            - name: SHARDS
              value: "8"
            - name: STUDY_ARGS
              value: "--hs-m 0.5:4.0:0.5 --tp-s 4:12:1 --heading-deg 0:180:30 --mode amc"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec gangway operability $STUDY_ARGS --jobs 2
              --shard "$((JOB_COMPLETION_INDEX + 1))/$SHARDS" --out /results
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: gangway-operability-results
