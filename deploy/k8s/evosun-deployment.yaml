# The evolution server: exactly one (it owns the run database), replaced rather than rolled
# (Recreate) so two never write run.db at once. A restarted pod continues its run: isee-evosun picks
# --resume once /var/lib/isee/run/run.db exists. Budget reached: evosun exits 0 and the Deployment
# restarts it, it finds the run finished and exits again; scale it to 0 then (README).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: evosun
  labels:
    app.kubernetes.io/name: isee
    app.kubernetes.io/component: evosun
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: isee
      app.kubernetes.io/component: evosun
  template:
    metadata:
      labels:
        app.kubernetes.io/name: isee
        app.kubernetes.io/component: evosun
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      # SIGTERM stops evosun at once; the last checkpoint is the previous generation.
      terminationGracePeriodSeconds: 30
      containers:
        - name: evosun
          image: isee:latest
          imagePullPolicy: IfNotPresent
          # Control on loopback only: `kubectl port-forward deploy/evosun 5601` or
          # `kubectl exec deploy/evosun -- isee status --server tcp://127.0.0.1:5601`; it stays
          # plaintext, as whoever reaches the pod's loopback can exec in it anyway. The farm
          # endpoint takes only CURVE workers holding worker.key (keys-secret.yaml).
          command: [isee-evosun]
          args:
            - --run-dir
            - /var/lib/isee/run
            - --config
            - /etc/isee/experiment.yaml
            - --bind
            - tcp://0.0.0.0:5600
            - --control
            - tcp://127.0.0.1:5601
            - --curve-secret
            - /etc/isee-keys/evosun.key
            - --curve-allow
            - /etc/isee-keys/worker.pub
          ports:
            - name: farm
              containerPort: 5600
              protocol: TCP
            - name: control
              containerPort: 5601
              protocol: TCP
          readinessProbe:
            tcpSocket:
              port: farm
            periodSeconds: 10
          resources:
            requests:
              cpu: 250m
              memory: 256Mi
            limits:
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: [ALL]
          volumeMounts:
            - name: run
              mountPath: /var/lib/isee
            - name: experiment
              mountPath: /etc/isee
              readOnly: true
            - name: keys
              mountPath: /etc/isee-keys
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: run
          persistentVolumeClaim:
            claimName: evosun-run
        - name: experiment
          configMap:
            name: isee-experiment
        - name: keys
          secret:
            secretName: isee-keys
            defaultMode: 288  # 0440: group-readable for fsGroup, never by others (evosun refuses that)
            # Only what the server needs: its own pair and the workers' public key.
            items:
              - {key: evosun.key, path: evosun.key}
              - {key: worker.pub, path: worker.pub}
        - name: tmp
          emptyDir: {}
