# The CLI tests' experiment: the demo's co-evolution on the real Aibo, shrunk to seconds
# (50 ticks = 0.4 s episodes, 4 offspring per leg population).
robot: aibo
seed: 3
workers: 2
budget:
  generations: 2
pairing: best
evaluation:
  steps: 50
  fitness:
    - {kind: signed_square_sum, channel: x, weight: 1}
  sensor_noise: 0.01
populations:
  - name: fore_leg
    start: experiments/networks/leg-empty.json
    params: {target_size: 4, min_size: 2, max_size: 8, cost_neuron: 0, cost_synapse: 0,
             p_insert_neuron: 0.2, p_insert_synapse: 0.3, p_weight: 0.5, sigma_weight: 0.5, max_hidden: 4}
  - name: hind_leg
    start: experiments/networks/leg-empty.json
    params: {target_size: 4, min_size: 2, max_size: 8, cost_neuron: 0, cost_synapse: 0,
             p_insert_neuron: 0.2, p_insert_synapse: 0.3, p_weight: 0.5, sigma_weight: 0.5, max_hidden: 4}
  - name: cpg
    start: experiments/networks/cpg-so2.json
    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: cpg, instance: cpg}
