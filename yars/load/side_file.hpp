#pragma once
// The YAML side file next to a robot's URDF: what URDF cannot say (motor order, servo gains, sensor
// noise, contact sensing, fall thresholds, physics step). Every key is optional; unknown keys are
// errors, so a typo never silently falls back to a default. Schema in docs/robot.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "yars/core/robot_model.hpp"

namespace yars {

struct SideFile {
  std::filesystem::path path;                      // where it was read from (for messages); may be empty
  std::optional<std::string> robot;                // robot name (default: the URDF's <robot name>)
  std::optional<std::filesystem::path> urdf;       // relative to the side file's directory
  std::optional<std::vector<std::string>> motors;  // URDF joints in channel order
  std::vector<std::string> capsule_links;          // links whose URDF cylinders are capped cylinders
  std::vector<std::string> exclude_links;          // links whose mass and geometry are dropped
  std::vector<ContactSensor> contact_sensors;
  double stop_margin_rad = 0.0873;    // ODE stops this far outside the command range (5 deg)
  RobotModel defaults;                // the scalar parameters (period, physics, servo, ...)
  std::optional<CartPole> cart_pole;  // `cart_pole:` given: the analytic cart-pole, no URDF
};

// Parses YAML text; `path` only names the file in messages. Throws isee::InputError naming the
// file and key.
SideFile parse_side_file(const std::string& yaml_text, const std::filesystem::path& path);
SideFile read_side_file(const std::filesystem::path& path);

}  // namespace yars
