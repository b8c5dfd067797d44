#pragma once
// Binding by channel name: INPUT neurons read the sensor channel named like them, OUTPUT neurons
// drive the motor channel named like them (Aibo: "rf1.angle" sensors, "rf1.cmd" motors). Channels
// no neuron names are simply unused, so a network stays valid when a robot gains channels; a
// neuron whose channel the robot lacks is an error.
#include <span>
#include <string>
#include <vector>

#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"

namespace hinton {

struct ChannelBinding {
  std::vector<std::size_t> input_sensor;  // (n_input) INPUT neuron k (input order) -> sensor index
  std::vector<std::size_t> output_motor;  // (n_output) OUTPUT neuron k (output order) -> motor index
  std::size_t n_sensor = 0;               // channel counts the binding was made for
  std::size_t n_motor = 0;
  bool operator==(const ChannelBinding&) const = default;
};

// Every reason `net` cannot bind to these channels, e.g.
//   "input neuron 4 'rf1.angle' binds to no sensor channel; available: rf1.angle, rf2.angle".
// Duplicate channel names in either list are errors too (a name must mean one channel).
std::vector<std::string> binding_errors(const CompiledNet& net, std::span<const std::string> sensors,
                                        std::span<const std::string> motors);

// The binding; throws std::invalid_argument listing every binding_errors() message.
ChannelBinding bind_channels(const CompiledNet& net, std::span<const std::string> sensors,
                             std::span<const std::string> motors);

// sensor_values (n_sensor) -> net_inputs (n_input), ready for step(). No allocation.
void gather_inputs(const ChannelBinding& binding, std::span<const double> sensor_values, std::span<double> net_inputs);

// Outputs of the OUTPUT neurons -> motor_values (n_motor); motors no neuron drives keep their
// value. No allocation.
void scatter_outputs(const ChannelBinding& binding, const CompiledNet& net, const NetState& state,
                     std::span<double> motor_values);

}  // namespace hinton
