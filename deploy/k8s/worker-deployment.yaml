# Workers: each pod is one hinton evaluating tasks of evosun against its own yars, the two talking
# over the pod's loopback (yars is reachable from nowhere else). Scale with
#   kubectl scale deployment/worker --replicas=N
# hinton reconnects and retries on its own, so pods may start before evosun is ready.
# hinton reaches evosun with CURVE (worker.key; evosun.pub from the isee-keys Secret, README). yars
# listens on the pod's loopback only, so that hop stays plaintext.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: worker
  labels:
    app.kubernetes.io/name: isee
    app.kubernetes.io/component: worker
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: isee
      app.kubernetes.io/component: worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: isee
        app.kubernetes.io/component: worker
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001  # the key files of the Secret are group-readable for it (mode 0440)
      containers:
        - name: yars
          image: isee:latest
          imagePullPolicy: IfNotPresent
          command: [yars, serve]
          args: [--bind, "tcp://127.0.0.1:5555", --robot, aibo, --threads, "1"]
          ports:
            - name: sim
              containerPort: 5555
              protocol: TCP
          resources:
            requests:
              cpu: 500m
              memory: 128Mi
            limits:
              memory: 512Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
        - name: hinton
          image: isee:latest
          imagePullPolicy: IfNotPresent
          # --id defaults to host/pid, i.e. the pod's name: stable while the pod lives.
          command: [hinton, worker]
          args: [--server, "tcp://evosun:5600", --sim, "tcp://localhost:5555", --capacity, "128",
                 --curve-secret, /etc/isee-keys/worker.key, --server-key, /etc/isee-keys/evosun.pub]
          resources:
            requests:
              cpu: 250m
              memory: 64Mi
            limits:
              memory: 512Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: keys
              mountPath: /etc/isee-keys
              readOnly: true
      volumes:
        - name: keys
          secret:
            secretName: isee-keys
            defaultMode: 288  # 0440: never readable by others (hinton refuses that)
            # Only what a worker needs: its own pair and the server's public key.
            items:
              - {key: worker.key, path: worker.key}
              - {key: evosun.pub, path: evosun.pub}
