#include "yars/core/sine_gait.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "yars/core/joint_mapping.hpp"

namespace yars {
namespace {

constexpr std::array<const char*, 4> kLegs = {"rf", "rh", "lh", "lf"};

// Leg index in kLegs and motor number 1..3 of an Aibo channel name, or {-1, -1}.
std::pair<int, int> aibo_channel(const std::string& name) {
  if (name.size() != 3 || name[2] < '1' || name[2] > '3') return {-1, -1};
  for (int leg = 0; leg < 4; ++leg)
    if (name.compare(0, 2, kLegs[leg]) == 0) return {leg, name[2] - '0'};
  return {-1, -1};
}

}  // namespace

bool has_aibo_layout(const RobotModel& m) {
  std::array<bool, 12> seen{};
  for (const Dof& d : m.dofs) {
    const auto [leg, motor] = aibo_channel(d.name);
    if (leg >= 0) seen[leg * 3 + motor - 1] = true;
  }
  return std::all_of(seen.begin(), seen.end(), [](bool b) { return b; });
}

std::vector<double> sine_gait_commands(const RobotModel& m, double t, const SineGait& g) {
  std::vector<double> cmd(m.dofs.size(), 0.0);
  if (!has_aibo_layout(m)) {
    for (std::size_t i = 0; i < cmd.size(); ++i)
      cmd[i] = kGenericSineAmplitude * std::sin(2 * M_PI * kGenericSineHz * t + 0.5 * M_PI * static_cast<double>(i));
    return cmd;
  }
  for (std::size_t i = 0; i < cmd.size(); ++i) {
    const auto [leg, motor] = aibo_channel(m.dofs[i].name);
    if (leg < 0) continue;
    const bool fore = leg == 0 || leg == 3;
    // Trot: rf with lh, rh with lf, half a cycle apart.
    const double phase = 2 * M_PI * g.frequency_hz * t + ((leg == 0 || leg == 2) ? 0.0 : M_PI);
    // Forward swing angle of the leg (paw towards +x); its rate is positive while cos > 0.
    const double forward = g.swing_rad * std::sin(phase);
    double angle = 0.0;
    if (motor == 1) angle = fore ? forward : -forward;  // motor 1: positive = away from the body
    if (motor == 2) angle = g.abduct_rad;
    if (motor == 3) angle = g.knee_rad + g.lift_rad * std::max(0.0, std::cos(phase));
    cmd[i] = std::clamp(to_normalised(m.dofs[i], angle), -1.0, 1.0);
  }
  return cmd;
}

}  // namespace yars
