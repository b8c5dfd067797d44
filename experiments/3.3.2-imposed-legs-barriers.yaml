# Thesis 3.3.2: imposed leg networks and a CPG, in the barrier environment. The legs start from
# the hand-designed networks of Fig. 3.6 (leg-fig3.6-*.json: CPG-driven pendulum swing, knee lift,
# the paw contact switch inhibiting the lift); the CPG module is frozen. Against the
# vibration-like "gait" the thesis met here, two countermeasures (thesis 3.3.2): low barriers
# across the path (Fig. 3.7) and eq. 3.2, which punishes direction changes of the leg movements.
#   build/bin/isee run experiments/3.3.2-imposed-legs-barriers.yaml --run-dir runs/3.3.2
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
    - {kind: signed_square_sum, channel: x, weight: 1}                           # eq. 3.2: sum x(t)^2 ...
    - {kind: direction_changes, channel: "*.cmd", weight: -0.1, deadband: 0.02}   # ... - alpha c(t)
    - {kind: final, channel: fell, weight: -100}
  environment: {terrain: barriers}      # 1 cm high, every 25 cm from 0.3 m (docs/robot.md)
  sensor_noise: 0.01
  contact_sensors: true
populations:
  - name: fore_leg
    start: networks/leg-fig3.6-fore.json
    params: &leg {port_wiring: interneuron, target_size: 20, min_size: 6, max_size: 60, keep_best: 1, cost_neuron: 0, cost_synapse: 0,
                  p_insert_neuron: 0.01, connectivity: 0.3, p_insert_synapse: 0.005, p_delete_neuron: 0.02,
                  p_delete_synapse: 0.01, max_hidden: 8, p_bias: 0.3, sigma_bias: 0.05, p_weight: 0.3,
                  sigma_weight: 0.1}
  - name: hind_leg
    start: networks/leg-fig3.6-hind.json
    params: *leg
  - name: cpg
    start: networks/cpg-so2-ports.json
    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2, keep_best: 1}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: cpg, instance: cpg}
