#pragma once
// Structural checks of a NetSpec, done once before compile() so the hot loop can trust its input.
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"

namespace hinton {

// Every problem of `spec`, one message each, in a stable order (neurons first, then synapses).
// Empty means valid. Elements are named by their 0-based position in NetSpec::neurons /
// NetSpec::synapses (= position in the file's JSON arrays) and by id, e.g.
//   "synapse #3 (7 -> 2): target 2 is an INPUT neuron".
// Rules: unique neuron ids; role is INPUT, HIDDEN or OUTPUT; finite biases; INPUT bias == 0;
// every INPUT and OUTPUT neuron has a non-empty name, unique among neurons of its role; synapse
// endpoints are known ids; no synapse into an INPUT neuron; at most one synapse per
// (source, target); finite weights. Recurrence and self-connections are allowed.
std::vector<std::string> validation_errors(const NetSpec& spec);

// "neuron #4 (id 7, OUTPUT 'rf1.cmd')": how messages name a neuron (position in NetSpec::neurons).
std::string describe_neuron(const NetSpec& spec, std::size_t position);

}  // namespace hinton
