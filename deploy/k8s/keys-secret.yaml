# Placeholder for the farm's CURVE keys (mounted read-only at /etc/isee-keys in every pod). It has
# no data on purpose: nothing reads it yet, and an apply never needs key files. Real keys will come
# from `isee keygen`; replace this Secret with them (it has no data, so a later `kubectl apply -k`
# leaves keys created that way alone):
#   kubectl delete secret isee-keys
#   kubectl create secret generic isee-keys --from-file=KEYFILE...
apiVersion: v1
kind: Secret
metadata:
  name: isee-keys
  labels:
    app.kubernetes.io/name: isee
type: Opaque
