#include "hinton/core/step.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hinton {

void step(const CompiledNet& net, NetState& state, std::span<const double> inputs) {
  if (inputs.size() != net.n_input()) {
    throw std::invalid_argument("step: got " + std::to_string(inputs.size()) + " input values for a network with " +
                                std::to_string(net.n_input()) + " INPUT neurons");
  }
  if (state.n_neuron() != net.n_neuron() || static_cast<std::size_t>(state.next_.size()) != net.n_non_input()) {
    throw std::invalid_argument("step: NetState does not belong to this CompiledNet");
  }
  Eigen::VectorXd& a = state.activation_;
  Eigen::VectorXd& o = state.output_;
  const auto n_input = static_cast<Eigen::Index>(net.n_input());
  for (Eigen::Index k = 0; k < n_input; ++k) {
    a[k] = inputs[static_cast<std::size_t>(k)];
    o[k] = a[k];  // input neurons are buffers: sigma = identity
  }
  ++state.n_step_;
  const auto rows = static_cast<Eigen::Index>(net.n_non_input());
  if (rows == 0) return;

  // a(t+1) into scratch first: every row must read o(t), not a partially updated o.
  Eigen::VectorXd& next = state.next_;
  if (net.representation() == Representation::Sparse) {
    next.noalias() = net.sparse_weights() * o;
  } else {
    next.noalias() = net.dense_weights() * o;
  }
  next += net.bias();
  for (Eigen::Index r = 0; r < rows; ++r) {
    a[n_input + r] = next[r];
    o[n_input + r] = std::tanh(next[r]);
  }
}

}  // namespace hinton
