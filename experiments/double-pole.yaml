# Double pole balancing with velocities (Wieland 1991), the reference problem of neuroevolution:
# solved when a network keeps both poles up and the cart on the track for 100,000 steps (33 min of
# simulated time) from the standard start. Published evaluations to solve it (Stanley & Miikkulainen
# 2002, mean over runs): NEAT 3,600, ESP 3,800, SANE 12,600. `isee solve` runs it over seeds and
# prints the evaluations to solve, every evaluation the farm ran counted. The robot: yars/robots/
# double-pole.yaml. The parameters are ENS3's preset for small control tasks (docs/ens3.md,
# "Presets"): plain ENS3 as the thesis defines it, tuned for this problem class, no costs.
robot: double-pole
seed: 1
workers: 2
budget:
  generations: 1000
  fitness: 100000        # solved: an episode balanced to its end
pairing: best
evaluation:
  steps: 100000
  trials: 1
  fitness:
    - {kind: sum, channel: balanced, name: steps_balanced}
populations:
  - name: balancer
    empty:
      inputs: [cart.x, cart.v, pole1.angle, pole1.omega, pole2.angle, pole2.omega]
      outputs: [cart.cmd]
    params:
      target_size: 30
      min_size: 6
      max_size: 60
      keep_best: 1
      gamma: 0.55
      p_insert_neuron: 0.02
      connectivity: 0.5
      p_insert_synapse: 0.4
      p_delete_neuron: 0.01
      p_delete_synapse: 0.02
      max_hidden: 5
      p_bias: 0.3
      sigma_bias: 0.3
      p_weight: 0.8
      sigma_weight: 1.0
      limit_weight: 20
      cost_neuron: 0
      cost_synapse: 0
