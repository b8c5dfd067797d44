#pragma once
// NetSpec: the immutable description of a recurrent network (the genome), thesis eq. 2.1/2.2.
// No I/O here: files are read and written by hinton/io (network.proto JSON mapping).
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hinton {

enum class Role : std::uint8_t { Input, Hidden, Output };

// "INPUT", "HIDDEN", "OUTPUT" (the network.proto enum names), "?" for a value outside the enum.
constexpr std::string_view role_name(Role role) {
  switch (role) {
    case Role::Input: return "INPUT";
    case Role::Hidden: return "HIDDEN";
    case Role::Output: return "OUTPUT";
  }
  return "?";
}

struct Neuron {
  std::uint32_t id = 0;  // unique within the network
  Role role = Role::Hidden;
  double bias = 0.0;   // theta_i (always 0 for inputs)
  std::string name;    // channel an Input/Output binds to; free for Hidden
  std::string module;  // optional module tag (co-evolution)
  bool operator==(const Neuron&) const = default;
};

struct Synapse {
  std::uint32_t source = 0;  // presynaptic neuron id
  std::uint32_t target = 0;  // postsynaptic neuron id (never an Input)
  double weight = 0.0;       // > 0 excitatory, < 0 inhibitory
  bool operator==(const Synapse&) const = default;
};

struct NetSpec {
  std::vector<Neuron> neurons;
  std::vector<Synapse> synapses;
  std::string name;
  std::string description;
  std::map<std::string, std::string> metadata;  // provenance (command, seed, robot, ...)
  bool operator==(const NetSpec&) const = default;
};

}  // namespace hinton
