#include "hinton/core/net_state.hpp"

#include <stdexcept>
#include <string>

namespace hinton {
namespace {

std::size_t checked_position(const CompiledNet& net, const NetState& state, std::uint32_t id) {
  if (state.n_neuron() != net.n_neuron()) {
    throw std::invalid_argument("NetState has " + std::to_string(state.n_neuron()) +
                                " neurons but the CompiledNet has " + std::to_string(net.n_neuron()));
  }
  const auto position = net.position_of(id);
  if (!position) throw std::out_of_range("the network has no neuron with id " + std::to_string(id));
  return *position;
}

}  // namespace

NetState::NetState(const CompiledNet& net)
    : activation_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.n_neuron()))),
      output_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.n_neuron()))),
      next_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(net.n_non_input()))) {}

void NetState::reset() {
  activation_.setZero();
  output_.setZero();
  next_.setZero();
  n_step_ = 0;
}

double output_of(const CompiledNet& net, const NetState& state, std::uint32_t id) {
  return state.outputs()[static_cast<Eigen::Index>(checked_position(net, state, id))];
}

double activation_of(const CompiledNet& net, const NetState& state, std::uint32_t id) {
  return state.activations()[static_cast<Eigen::Index>(checked_position(net, state, id))];
}

std::span<const double> output_neuron_values(const CompiledNet& net, const NetState& state) {
  if (state.n_neuron() != net.n_neuron()) {
    throw std::invalid_argument("NetState does not belong to this CompiledNet (neuron count differs)");
  }
  return std::span<const double>(state.outputs().data(), state.n_neuron()).subspan(net.output_begin(), net.n_output());
}

}  // namespace hinton
