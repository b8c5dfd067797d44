# The farm endpoint the workers connect to: tcp://evosun:5600. The operator endpoint (5601) is
# deliberately not in the Service: it is unauthenticated, reach it with `kubectl port-forward`.
apiVersion: v1
kind: Service
metadata:
  name: evosun
  labels:
    app.kubernetes.io/name: isee
    app.kubernetes.io/component: evosun
spec:
  selector:
    app.kubernetes.io/name: isee
    app.kubernetes.io/component: evosun
  ports:
    - name: farm
      port: 5600
      targetPort: farm
      protocol: TCP
