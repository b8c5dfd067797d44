#pragma once
// The robot and simulator settings a controller was evolved under, kept in its network file's
// metadata so that a shipped gait runs as it was bred (`hinton eval`, `isee speed`, ...) without
// extra flags. Command-line flags still override. Keys (all optional, values as text):
//   robot                      robot name or file the controller drives
//   sim.sensor_noise           sigma of the joint-sensor noise (normalised units)
//   sim.contact_sensors        "true" / "false"
//   sim.substeps               physics steps per control tick
//   eval.net_updates_per_tick  network updates between sensor read and motor write
#include <cstdint>
#include <optional>
#include <string>

#include "hinton/core/net_spec.hpp"
#include "hinton/eval/sim_port.hpp"

namespace hinton {

struct GaitSettings {
  std::optional<std::string> robot;
  std::optional<double> sensor_noise;
  std::optional<bool> contact_sensors;
  std::optional<std::uint32_t> substeps;
  std::optional<std::uint32_t> net_updates_per_tick;
  bool operator==(const GaitSettings&) const = default;
};

// Throws std::invalid_argument naming the metadata key and its bad value.
GaitSettings read_gait_settings(const NetSpec& net);
// Sets the metadata keys of the given settings (unset ones are removed).
void write_gait_settings(const GaitSettings& settings, NetSpec& net);

// The robot to run: the explicit choice if non-empty, else the file's, else "aibo".
std::string gait_robot(const GaitSettings& settings, const std::string& explicit_robot);
// Fills the simulator settings the caller left unset from the file's.
void apply_gait_settings(const GaitSettings& settings, SimSettings& sim);

}  // namespace hinton
