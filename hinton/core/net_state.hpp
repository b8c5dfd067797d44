#pragma once
// NetState: the mutable data of one running network (the data of the model/data split). Any number
// of states may run one CompiledNet, e.g. one per evaluation thread.
#include <Eigen/Dense>
#include <cstdint>
#include <span>

#include "hinton/core/compiled_net.hpp"

namespace hinton {

class NetState {
 public:
  // Sized for `net`, all activations and outputs 0 (the start state of eq. 2.1).
  explicit NetState(const CompiledNet& net);

  // Back to the start state: activations and outputs 0, step counter 0. No allocation.
  void reset();

  std::size_t n_neuron() const { return static_cast<std::size_t>(activation_.size()); }
  // a_i(t) and o_i(t) = sigma(a_i(t)) at the dense positions of the CompiledNet.
  const Eigen::VectorXd& activations() const { return activation_; }
  const Eigen::VectorXd& outputs() const { return output_; }
  // Number of step() calls since construction or reset().
  std::uint64_t n_step() const { return n_step_; }

 private:
  friend void step(const CompiledNet& net, NetState& state, std::span<const double> inputs);

  Eigen::VectorXd activation_;  // (n_neuron)
  Eigen::VectorXd output_;      // (n_neuron)
  Eigen::VectorXd next_;        // (n_non_input) scratch for a(t+1), keeps step() allocation-free
  std::uint64_t n_step_ = 0;
};

// Output o of neuron `id`. Throws std::out_of_range naming the id if the net has no such neuron.
double output_of(const CompiledNet& net, const NetState& state, std::uint32_t id);
double activation_of(const CompiledNet& net, const NetState& state, std::uint32_t id);

// Outputs of the OUTPUT neurons in output order (ascending id): what drives the motors.
std::span<const double> output_neuron_values(const CompiledNet& net, const NetState& state);

}  // namespace hinton
