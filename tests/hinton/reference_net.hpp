#pragma once
// A deliberately naive implementation of thesis eq. 2.1/2.2 straight from the NetSpec (maps by id,
// one loop over synapses), the yardstick for hinton::step.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "hinton/core/net_spec.hpp"

namespace hinton::testing {

class ReferenceNet {
 public:
  explicit ReferenceNet(NetSpec spec) : spec_(std::move(spec)) {
    for (const Neuron& n : spec_.neurons) {
      activation_[n.id] = 0.0;
      if (n.role == Role::Input) input_ids_.push_back(n.id);
    }
    std::sort(input_ids_.begin(), input_ids_.end());
  }

  // inputs in ascending id order of the INPUT neurons.
  void step(const std::vector<double>& inputs) {
    for (std::size_t k = 0; k < input_ids_.size(); ++k) activation_[input_ids_[k]] = inputs[k];
    std::map<std::uint32_t, double> next;
    for (const Neuron& n : spec_.neurons) {
      if (n.role != Role::Input) next[n.id] = n.bias;
    }
    for (const Synapse& s : spec_.synapses) next[s.target] += s.weight * output(s.source);
    for (const auto& [id, a] : next) activation_[id] = a;
  }

  double output(std::uint32_t id) const {
    const double a = activation_.at(id);
    return is_input(id) ? a : std::tanh(a);
  }
  double activation(std::uint32_t id) const { return activation_.at(id); }
  void set_activation(std::uint32_t id, double a) { activation_.at(id) = a; }

 private:
  bool is_input(std::uint32_t id) const { return std::binary_search(input_ids_.begin(), input_ids_.end(), id); }
  NetSpec spec_;
  std::map<std::uint32_t, double> activation_;
  std::vector<std::uint32_t> input_ids_;
};

}  // namespace hinton::testing
