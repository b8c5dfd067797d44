# The experiment of a deployed farm (mounted at /etc/isee/experiment.yaml: docker-compose binds
# deploy/config/, Kubernetes builds the ConfigMap isee-experiment from deploy/k8s/experiment.yaml;
# keep the two identical, tests/deploy checks it). It is experiments/demo.yaml with its start
# networks named under the image's data directory (ISEE_DATA_DIR=/usr/share/isee), because
# relative names are looked up beside this file, then in the working directory, then there.
# Edit it, then `isee ctl --server ... reload` applies the change from the next generation.
robot: aibo
seed: 1
workers: 2
budget:
  generations: 30
pairing: best
evaluation:
  steps: 500            # 4 s at 125 Hz
  warmup_steps: 0
  trials: 1
  seeding: shared       # every individual of a generation meets the same start conditions
  fitness:
    - {kind: signed_square_sum, channel: x, weight: 1}   # eq. 3.1, backwards does not pay
  sensor_noise: 0.01
populations:
  - name: fore_leg
    start: experiments/networks/leg-empty.json
    params: {target_size: 16, min_size: 4, max_size: 48, cost_neuron: 0, cost_synapse: 0,
             p_insert_neuron: 0.05, p_insert_synapse: 0.1, p_delete_neuron: 0.1, p_delete_synapse: 0.1,
             p_weight: 0.5, sigma_weight: 0.5, max_hidden: 6}
  - name: hind_leg
    start: experiments/networks/leg-empty.json
    params: {target_size: 16, min_size: 4, max_size: 48, cost_neuron: 0, cost_synapse: 0,
             p_insert_neuron: 0.05, p_insert_synapse: 0.1, p_delete_neuron: 0.1, p_delete_synapse: 0.1,
             p_weight: 0.5, sigma_weight: 0.5, max_hidden: 6}
  - name: cpg
    start: experiments/networks/cpg-so2.json
    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2, keep_best: 1}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: cpg, instance: cpg}
