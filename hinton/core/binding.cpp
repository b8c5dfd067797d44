#include "hinton/core/binding.hpp"

#include <stdexcept>
#include <unordered_map>

namespace hinton {
namespace {

using ChannelIndex = std::unordered_map<std::string, std::size_t>;

std::string join(std::span<const std::string> names) {
  if (names.empty()) return "(none)";
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

ChannelIndex index_channels(std::span<const std::string> names, const char* kind, std::vector<std::string>& errors) {
  ChannelIndex index;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto [it, inserted] = index.emplace(names[i], i);
    if (!inserted) {
      errors.push_back(std::string(kind) + " channel #" + std::to_string(i) + " '" + names[i] +
                       "' duplicates channel #" + std::to_string(it->second));
    }
  }
  return index;
}

// Resolves neurons [begin, begin + count) against `index`; appends indices or errors.
void bind_group(const CompiledNet& net, std::size_t begin, std::size_t count, const ChannelIndex& index,
                std::span<const std::string> names, const char* neuron_kind, const char* channel_kind,
                std::vector<std::size_t>& out, std::vector<std::string>* errors) {
  for (std::size_t p = begin; p < begin + count; ++p) {
    const auto it = index.find(net.name_at(p));
    if (it != index.end()) {
      out.push_back(it->second);
    } else if (errors) {
      errors->push_back(std::string(neuron_kind) + " neuron " + std::to_string(net.id_at(p)) + " '" + net.name_at(p) +
                        "' binds to no " + channel_kind + " channel; available: " + join(names));
    }
  }
}

}  // namespace

std::vector<std::string> binding_errors(const CompiledNet& net, std::span<const std::string> sensors,
                                        std::span<const std::string> motors) {
  std::vector<std::string> errors;
  const ChannelIndex sensor_index = index_channels(sensors, "sensor", errors);
  const ChannelIndex motor_index = index_channels(motors, "motor", errors);
  std::vector<std::size_t> ignored;
  bind_group(net, 0, net.n_input(), sensor_index, sensors, "input", "sensor", ignored, &errors);
  bind_group(net, net.output_begin(), net.n_output(), motor_index, motors, "output", "motor", ignored, &errors);
  return errors;
}

ChannelBinding bind_channels(const CompiledNet& net, std::span<const std::string> sensors,
                             std::span<const std::string> motors) {
  if (const auto errors = binding_errors(net, sensors, motors); !errors.empty()) {
    std::string message = "network does not fit the robot's channels:";
    for (const auto& e : errors) message += "\n  " + e;
    throw std::invalid_argument(message);
  }
  std::vector<std::string> unused;
  const ChannelIndex sensor_index = index_channels(sensors, "sensor", unused);
  const ChannelIndex motor_index = index_channels(motors, "motor", unused);
  ChannelBinding binding;
  binding.n_sensor = sensors.size();
  binding.n_motor = motors.size();
  bind_group(net, 0, net.n_input(), sensor_index, sensors, "input", "sensor", binding.input_sensor, nullptr);
  bind_group(net, net.output_begin(), net.n_output(), motor_index, motors, "output", "motor", binding.output_motor,
             nullptr);
  return binding;
}

void gather_inputs(const ChannelBinding& binding, std::span<const double> sensor_values, std::span<double> net_inputs) {
  if (sensor_values.size() != binding.n_sensor || net_inputs.size() != binding.input_sensor.size()) {
    throw std::invalid_argument("gather_inputs: got " + std::to_string(sensor_values.size()) +
                                " sensor values and room for " + std::to_string(net_inputs.size()) +
                                " inputs; the binding expects " + std::to_string(binding.n_sensor) + " and " +
                                std::to_string(binding.input_sensor.size()));
  }
  for (std::size_t k = 0; k < net_inputs.size(); ++k) net_inputs[k] = sensor_values[binding.input_sensor[k]];
}

void scatter_outputs(const ChannelBinding& binding, const CompiledNet& net, const NetState& state,
                     std::span<double> motor_values) {
  const std::span<const double> outputs = output_neuron_values(net, state);
  if (motor_values.size() != binding.n_motor || outputs.size() != binding.output_motor.size()) {
    throw std::invalid_argument("scatter_outputs: got room for " + std::to_string(motor_values.size()) +
                                " motor values and " + std::to_string(outputs.size()) +
                                " outputs; the binding expects " + std::to_string(binding.n_motor) + " and " +
                                std::to_string(binding.output_motor.size()));
  }
  for (std::size_t k = 0; k < outputs.size(); ++k) motor_values[binding.output_motor[k]] = outputs[k];
}

}  // namespace hinton
