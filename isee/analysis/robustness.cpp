#include "isee/analysis/robustness.hpp"

#include <array>
#include <stdexcept>

#include "common/parse_number.hpp"

namespace isee::analysis {
namespace {

struct AxisInfo {
  RobustAxis axis;
  const char* name;
  const char* meaning;
  double nominal;
};

constexpr std::array<AxisInfo, 6> kAxes{{
    {RobustAxis::BodyMass, "mass", "x body mass", 1.0},
    {RobustAxis::MotorStrength, "strength", "x motor strength", 1.0},
    {RobustAxis::GroundFriction, "friction", "x ground friction", 1.0},
    {RobustAxis::SensorNoise, "noise", "sensor noise sigma", 0.0},
    {RobustAxis::BarrierHeight, "barrier_cm", "cm barrier height", 0.0},
    {RobustAxis::ServoSpeed, "servo_speed", "x servo speed limit", 1.0},
}};

const AxisInfo& info(RobustAxis axis) {
  for (const auto& a : kAxes)
    if (a.axis == axis) return a;
  throw std::logic_error("unknown robustness axis");
}

}  // namespace

std::string_view axis_name(RobustAxis axis) { return info(axis).name; }
std::string_view axis_meaning(RobustAxis axis) { return info(axis).meaning; }
double nominal_value(RobustAxis axis) { return info(axis).nominal; }

std::optional<RobustAxis> axis_named(std::string_view name) {
  for (const auto& a : kAxes)
    if (name == a.name) return a.axis;
  return std::nullopt;
}

std::string axis_names() {
  std::string names;
  for (const auto& a : kAxes) names += (names.empty() ? "" : ", ") + std::string(a.name);
  return names;
}

std::vector<AxisGrid> default_grids() {
  return {{RobustAxis::BodyMass, {0.8, 0.9, 1.0, 1.1, 1.2}},
          {RobustAxis::MotorStrength, {0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2}},
          {RobustAxis::GroundFriction, {0.6, 0.8, 1.0, 1.2, 1.4}},
          {RobustAxis::SensorNoise, {0.0, 0.01, 0.02, 0.03, 0.05}},
          {RobustAxis::BarrierHeight, {0.0, 0.5, 1.0, 1.5, 2.0}},
          {RobustAxis::ServoSpeed, {0.6, 0.8, 1.0, 1.2, 1.5}}};
}

AxisGrid default_grid(RobustAxis axis) {
  for (auto& g : default_grids())
    if (g.axis == axis) return g;
  throw std::logic_error("no default grid for a robustness axis");
}

void apply_axis(RobustAxis axis, double value, EpisodeSettings& s) {
  switch (axis) {
    case RobustAxis::BodyMass: s.scale_body_mass = value; return;
    case RobustAxis::MotorStrength: s.scale_motor_strength = value; return;
    case RobustAxis::GroundFriction: s.scale_ground_friction = value; return;
    case RobustAxis::SensorNoise: s.sensor_noise = value; return;
    case RobustAxis::ServoSpeed: s.scale_motor_speed = value; return;
    case RobustAxis::BarrierHeight:
      if (value == 0.0) {
        s.terrain = EpisodeSettings::Terrain::Flat;
        s.barrier_height_m.reset();
      } else {
        s.terrain = EpisodeSettings::Terrain::Barriers;
        s.barrier_height_m = value / 100.0;
      }
      return;
  }
}

AxisGrid parse_axis_grid(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("'" + text + "' is not AXIS=v1,v2,...");
  const auto axis = axis_named(std::string_view(text).substr(0, eq));
  if (!axis) throw std::invalid_argument("unknown axis '" + text.substr(0, eq) + "' (axes: " + axis_names() + ")");
  AxisGrid grid{*axis, {}};
  std::size_t start = eq + 1;
  while (start <= text.size()) {
    const auto end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const auto parsed = parse_number(item);
    if (!parsed) throw std::invalid_argument("'" + item + "' in '" + text + "' is not a number");
    const double v = *parsed;
    if (*axis == RobustAxis::BarrierHeight && v < 0)  // else a negative height would pass as flat ground
      throw std::invalid_argument("barrier_cm " + item + ": a height must be >= 0");
    EpisodeSettings probe;
    apply_axis(*axis, v, probe);
    const auto problems = settings_problems(probe);
    if (!problems.empty())
      throw std::invalid_argument(text.substr(0, eq) + " " + item + ": " + problems.front().message);
    grid.values.push_back(v);
    start = end + 1;
  }
  return grid;
}

}  // namespace isee::analysis
