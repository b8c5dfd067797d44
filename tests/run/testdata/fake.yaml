# An experiment for tests/eval/fake_sim.hpp (a point on a line: sensor x.sense, motors v.cmd and
# unused.cmd, observables x and v): three populations wired by a blueprint with a port (@osc) and a
# substitution ($m), two trials per group with per-group seeds, two fitness terms.
robot: point
seed: 7
workers: 1
budget: {generations: 4}
pairing: best
evaluation:
  steps: 20
  warmup_steps: 2
  trials: 2
  seeding: per_group
  fitness:
    - {kind: signed_square_sum, channel: x}
    - {kind: direction_changes, channel: v.cmd, weight: -0.5, name: wiggle, deadband: 0.01}
populations:
  - name: drive
    empty: {inputs: [x.sense, "@osc"], outputs: [v.cmd]}
    params: {target_size: 4, min_size: 2, max_size: 8, cost_neuron: 0.1, cost_synapse: 0.05,
             max_hidden: 3, p_insert_synapse: 0.5, p_bias: 0.8, sigma_bias: 0.5}
  - name: aux
    empty: {outputs: [$m.cmd]}
    params: {target_size: 3, min_size: 2, max_size: 6, freeze: structure}
  - name: osc
    start: networks/osc.json
    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2}
blueprint:
  - {population: drive, instance: drive}
  - {population: aux, instance: aux, substitutions: {m: unused}}
  - {population: osc, instance: osc}
