# The farm's CURVE keys (docs/protocols/farm.md §8), mounted read-only at /etc/isee-keys: evosun
# gets evosun.key and worker.pub (its allowlist), every worker pod worker.key and evosun.pub. This
# base has no data on purpose, so an apply never needs key files and never overwrites real keys;
# pods wait (ContainerCreating) until the keys are installed:
#   isee keygen --out keys --name evosun --name worker
#   kubectl delete secret isee-keys
#   kubectl create secret generic isee-keys --from-file=keys/evosun.key --from-file=keys/evosun.pub \
#     --from-file=keys/worker.key --from-file=keys/worker.pub
apiVersion: v1
kind: Secret
metadata:
  name: isee-keys
  labels:
    app.kubernetes.io/name: isee
type: Opaque
