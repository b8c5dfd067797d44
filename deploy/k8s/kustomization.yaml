# Kustomize base of an isee farm: `kubectl apply -k deploy/k8s` (or `kubectl kustomize deploy/k8s`
# to look at it). Plain resources and generators only, so old kustomize versions render it too.
# Image: isee:latest built by deploy/Dockerfile; point it at your registry in an overlay with
# `kustomize edit set image isee=REGISTRY/isee:TAG`.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - evosun-pvc.yaml
  - evosun-deployment.yaml
  - evosun-service.yaml
  - worker-deployment.yaml
  - keys-secret.yaml
configMapGenerator:
  # /etc/isee/experiment.yaml in the evosun pod. A fixed name (no content hash) so that an edited
  # experiment updates the mounted file in place; `isee ctl reload` then applies it, without a
  # restart of the server.
  - name: isee-experiment
    files:
      - experiment.yaml
generatorOptions:
  disableNameSuffixHash: true
  labels:
    app.kubernetes.io/name: isee
