# Thesis 3.3.1: empty leg networks and a CPG. Three populations co-evolve (fore leg, hind leg,
# coordination module; the contralateral legs share one network, thesis 3.2). The legs start
# with only their inputs, outputs and interneuron (leg-empty-ports.json); the coordination module
# is the SO(2) CPG (cpg-so2-ports.json) whose structure may not change while its weights may
# (the thesis first froze the module completely, then loosened it). Fitness: eq. 3.1 taken
# signed (walking backwards does not pay), plus a cost for falling. The thesis saw no usable gait
# from this setup in days; it is the baseline the imposed leg networks of 3.3.2/3.3.3 improve on.
#   build/bin/isee run experiments/3.3.1-empty-legs.yaml --run-dir runs/3.3.1
robot: aibo
seed: 1
workers: 2
budget:
  generations: 500
pairing: best
evaluation:
  steps: 750            # 6 s at 125 Hz
  trials: 1
  seeding: shared
  fitness:
    - {kind: signed_square_sum, channel: x, weight: 1}   # eq. 3.1
    - {kind: final, channel: fell, weight: -100}         # a fall costs, so dying early never pays
  sensor_noise: 0.01
populations:
  - name: fore_leg
    start: networks/leg-empty-ports.json
    params: &leg {port_wiring: interneuron, target_size: 20, min_size: 6, max_size: 60, keep_best: 1, cost_neuron: 0, cost_synapse: 0,
                  p_insert_neuron: 0.05, connectivity: 0.5, p_insert_synapse: 0.05, p_delete_neuron: 0.05,
                  p_delete_synapse: 0.05, max_hidden: 8, p_bias: 0.3, sigma_bias: 0.2, p_weight: 0.5,
                  sigma_weight: 0.5}
  - name: hind_leg
    start: networks/leg-empty-ports.json
    params: *leg
  - name: cpg
    start: networks/cpg-so2-ports.json
    params: {freeze: structure, target_size: 4, min_size: 2, max_size: 8, keep_best: 1, p_bias: 0,
             p_weight: 0.2, sigma_weight: 0.02}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: cpg, instance: cpg}
