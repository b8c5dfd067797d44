#include "isee/analysis/net_size.hpp"

#include <set>

namespace isee::analysis {

NetSize net_size(const hinton::NetSpec& net) {
  NetSize s;
  std::set<std::uint32_t> sources;
  for (const auto& syn : net.synapses) sources.insert(syn.source);
  for (const auto& n : net.neurons) {
    switch (n.role) {
      case hinton::Role::Input:
        ++s.inputs;
        s.used_inputs += sources.count(n.id);
        break;
      case hinton::Role::Hidden: ++s.hidden; break;
      case hinton::Role::Output: ++s.outputs; break;
    }
  }
  s.synapses = net.synapses.size();
  return s;
}

std::string describe_size(const NetSize& s) {
  return std::to_string(s.thesis_neurons()) + " neurons as the thesis counts (" + std::to_string(s.used_inputs) +
         " used inputs + " + std::to_string(s.hidden) + " hidden + " + std::to_string(s.outputs) + " outputs), " +
         std::to_string(s.hidden_and_outputs()) + " hidden + outputs, " + std::to_string(s.synapses) + " synapses";
}

}  // namespace isee::analysis
