#include "common/episode_settings.hpp"

#include <cmath>
#include <sstream>

namespace isee {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

class Checker {
 public:
  std::vector<SettingsProblem> problems;

  bool finite(const std::string& field, double v) {
    if (std::isfinite(v)) return true;
    problems.push_back({field, field + " is not finite", true});
    return false;
  }
  // [0, max]
  void fraction(const std::string& field, double v, double max, const char* max_text = nullptr) {
    if (finite(field, v) && (v < 0.0 || v > max))
      outside(field, v, "[0, " + (max_text ? std::string(max_text) : number(max)) + "]");
  }
  // (0, max]
  void positive(const std::string& field, double v, double max, const char* max_text = nullptr) {
    if (finite(field, v) && (v <= 0.0 || v > max))
      outside(field, v, "(0, " + (max_text ? std::string(max_text) : number(max)) + "]");
  }
  void outside(const std::string& field, double v, const std::string& range) {
    problems.push_back({field, field + " = " + number(v) + " is outside " + range, false});
  }
};

}  // namespace

std::optional<std::string> field_newer_than(const EpisodeSettings& s, unsigned minor, SettingsProtocol protocol) {
  // Only fields newer than this rule are listed: the fall_ fields (1.1) predate it, and 1.0 peers
  // are not refused for them.
  if (s.gravity_scale && minor < 2) return "gravity_scale (1.2)";
  if ((s.scale_body_mass || s.scale_motor_strength || s.scale_ground_friction) && minor < 4) return "scale (1.4)";
  if (s.scale_motor_speed) {
    const unsigned since = protocol == SettingsProtocol::Sim ? 5 : 7;
    if (minor < since) return "scale.motor_speed (1." + std::to_string(since) + ")";
  }
  return std::nullopt;
}

std::vector<SettingsProblem> settings_problems(const EpisodeSettings& s) {
  namespace lim = settings_limits;
  Checker c;
  if (s.barrier_height_m) c.positive("environment.barrier_height_m", *s.barrier_height_m, lim::kMaxBarrierHeightM);
  if (s.barrier_depth_m) c.positive("environment.barrier_depth_m", *s.barrier_depth_m, lim::kMaxBarrierDepthM);
  if (s.barrier_spacing_m) c.positive("environment.barrier_spacing_m", *s.barrier_spacing_m, lim::kMaxBarrierSpacingM);
  if (s.barrier_count && *s.barrier_count > lim::kMaxBarrierCount)
    c.outside("environment.barrier_count", *s.barrier_count, "[0, " + std::to_string(lim::kMaxBarrierCount) + "]");
  if (s.barrier_first_x_m && c.finite("environment.barrier_first_x_m", *s.barrier_first_x_m) &&
      std::abs(*s.barrier_first_x_m) > lim::kMaxBarrierFirstXM)
    c.outside("environment.barrier_first_x_m", *s.barrier_first_x_m, "[-1000, 1000]");
  c.fraction("randomization.body_mass", s.rand_body_mass, lim::kMaxScaleFraction);
  c.fraction("randomization.motor_strength", s.rand_motor_strength, lim::kMaxScaleFraction);
  c.fraction("randomization.ground_friction", s.rand_ground_friction, lim::kMaxScaleFraction);
  c.fraction("randomization.start_position_m", s.rand_start_position_m, lim::kMaxStartPositionM);
  c.fraction("randomization.start_yaw_rad", s.rand_start_yaw_rad, lim::kPi, "pi");
  c.fraction("randomization.start_joint_rad", s.rand_start_joint_rad, lim::kMaxStartJointRad);
  if (s.sensor_noise) c.fraction("sensor_noise", *s.sensor_noise, lim::kMaxSensorNoise);
  if (s.substeps && (*s.substeps < 1 || *s.substeps > lim::kMaxSubsteps))
    c.outside("substeps", *s.substeps, "[1, " + std::to_string(lim::kMaxSubsteps) + "]");
  if (s.fall_min_height_m) c.fraction("fall_min_height_m", *s.fall_min_height_m, lim::kMaxFallHeightM);
  if (s.fall_max_tilt_rad) c.positive("fall_max_tilt_rad", *s.fall_max_tilt_rad, lim::kPi, "pi");
  if (s.gravity_scale) c.fraction("gravity_scale", *s.gravity_scale, lim::kMaxGravityScale);
  // A body without mass is not a body: body_mass must be positive; motors and friction may be off.
  if (s.scale_body_mass) c.positive("scale.body_mass", *s.scale_body_mass, lim::kMaxScale);
  if (s.scale_motor_strength) c.fraction("scale.motor_strength", *s.scale_motor_strength, lim::kMaxScale);
  if (s.scale_ground_friction) c.fraction("scale.ground_friction", *s.scale_ground_friction, lim::kMaxScale);
  // Motors may be off (strength 0), but a servo with no speed at all is a locked joint, not a
  // slower servo.
  if (s.scale_motor_speed) c.positive("scale.motor_speed", *s.scale_motor_speed, lim::kMaxScale);
  return c.problems;
}

}  // namespace isee
