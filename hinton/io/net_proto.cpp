#include "hinton/io/net_proto.hpp"

#include "hinton/core/validate.hpp"
#include "hinton/io/network_error.hpp"

namespace hinton {
namespace {

pb::Neuron::Role to_proto(Role role) {
  switch (role) {
    case Role::Input: return pb::Neuron::INPUT;
    case Role::Hidden: return pb::Neuron::HIDDEN;
    case Role::Output: return pb::Neuron::OUTPUT;
  }
  return pb::Neuron::ROLE_UNSPECIFIED;
}

}  // namespace

pb::Network to_proto(const NetSpec& spec) {
  pb::Network message;
  for (const Neuron& n : spec.neurons) {
    pb::Neuron* out = message.add_neurons();
    out->set_id(n.id);
    out->set_role(to_proto(n.role));
    out->set_bias(n.bias);
    out->set_name(n.name);
    out->set_module(n.module);
  }
  for (const Synapse& s : spec.synapses) {
    pb::Synapse* out = message.add_synapses();
    out->set_source(s.source);
    out->set_target(s.target);
    out->set_weight(s.weight);
  }
  message.set_name(spec.name);
  message.set_description(spec.description);
  for (const auto& [key, value] : spec.metadata) (*message.mutable_metadata())[key] = value;
  return message;
}

NetSpec to_spec(const pb::Network& message, const std::string& source) {
  NetSpec spec;
  std::vector<std::string> problems;
  spec.neurons.reserve(static_cast<std::size_t>(message.neurons_size()));
  for (int i = 0; i < message.neurons_size(); ++i) {
    const pb::Neuron& in = message.neurons(i);
    Neuron n;
    n.id = in.id();
    n.bias = in.bias();
    n.name = in.name();
    n.module = in.module();
    switch (in.role()) {
      case pb::Neuron::INPUT: n.role = Role::Input; break;
      case pb::Neuron::HIDDEN: n.role = Role::Hidden; break;
      case pb::Neuron::OUTPUT: n.role = Role::Output; break;
      default:
        // Checked as HIDDEN below so its other problems are reported too.
        problems.push_back("neuron #" + std::to_string(i) + " (id " + std::to_string(in.id()) + "): role " +
                           (in.role() == pb::Neuron::ROLE_UNSPECIFIED
                                ? std::string("unspecified")
                                : "value " + std::to_string(static_cast<int>(in.role())) + " unknown") +
                           "; must be INPUT, HIDDEN or OUTPUT");
        n.role = Role::Hidden;
    }
    spec.neurons.push_back(std::move(n));
  }
  spec.synapses.reserve(static_cast<std::size_t>(message.synapses_size()));
  for (const pb::Synapse& in : message.synapses()) {
    spec.synapses.push_back(Synapse{in.source(), in.target(), in.weight()});
  }
  spec.name = message.name();
  spec.description = message.description();
  spec.metadata.insert(message.metadata().begin(), message.metadata().end());

  for (auto& e : validation_errors(spec)) problems.push_back(std::move(e));
  if (!problems.empty()) throw NetworkError(source, std::move(problems));
  return spec;
}

}  // namespace hinton
