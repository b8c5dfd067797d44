#pragma once
// Addressing one parameter (or a group set together) of a network by name, for sweeps (thesis
// Tables 4.3 and 4.5): "w:SRC:TGT" is the weight of the synapse SRC -> TGT, "b:ID" the bias of
// neuron ID; several, separated by '+', are set to the same value ("w:0:4+w:0:13"); a part with a
// leading '-' is set to minus the value, so an SO(2) oscillator's antisymmetric pair moves together
// ("w:1:0+-w:0:1", the thesis's |w| of Table 4.5).
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"

namespace isee::analysis {

struct ParamRef {
  bool is_bias = false;
  std::uint32_t a = 0, b = 0;  // bias: neuron a; weight: synapse a -> b
  double sign = 1.0;           // -1: set to minus the value
};

// Throws std::invalid_argument naming the part that is malformed or absent from `net`.
std::vector<ParamRef> parse_params(const std::string& text, const hinton::NetSpec& net);

// The value of a group in `net`: its first parameter's, divided by its sign (what with_value set).
double value_of(const hinton::NetSpec& net, const std::vector<ParamRef>& refs);

// A copy of `net` with every referenced parameter set to `value` (times its sign).
hinton::NetSpec with_value(const hinton::NetSpec& net, const std::vector<ParamRef>& refs, double value);

}  // namespace isee::analysis
