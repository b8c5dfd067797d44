#pragma once
// The size of a controller, counted both ways people count it: as the thesis does (its
// "22 neurons / 44 synapses", 5.5: the inputs that are used, i.e. that feed at least one synapse,
// plus hidden plus output neurons) and as hidden + output neurons (what the network drawings
// show). Pure.
#include <cstddef>
#include <string>

#include "hinton/core/net_spec.hpp"

namespace isee::analysis {

struct NetSize {
  std::size_t inputs = 0, used_inputs = 0, hidden = 0, outputs = 0, synapses = 0;
  std::size_t thesis_neurons() const { return used_inputs + hidden + outputs; }
  std::size_t hidden_and_outputs() const { return hidden + outputs; }
};

NetSize net_size(const hinton::NetSpec& net);

// "22 neurons as the thesis counts (used inputs + hidden + outputs), 14 hidden + outputs, 44 synapses"
std::string describe_size(const NetSize& size);

}  // namespace isee::analysis
