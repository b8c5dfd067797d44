# The run directory of evosun (run.db: every generation's checkpoint, statistics, config changes).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: evosun-run
  labels:
    app.kubernetes.io/name: isee
    app.kubernetes.io/component: evosun
spec:
  accessModes:
    - ReadWriteOnce
  resources:
    requests:
      storage: 1Gi
