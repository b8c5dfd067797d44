#pragma once
// EpisodeSettings: the conditions of one simulated episode besides its seed and length — terrain
// and barriers, seeded randomisation, sensor noise, contact sensors, physics substeps and when
// the episode ends as a fall. One struct for the whole walk of a task (experiment YAML -> evosun
// -> isee.farm EvalSpec -> hinton -> isee.sim Reset -> yars), with ONE validation: every reader
// of settings (the YAML loader, the in-process evaluator, the farm and sim codecs, the simulator)
// accepts and refuses exactly the same values with the same message. The ranges are the
// protocol's (proto/sim.proto, docs/protocols/sim.md). No I/O.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace isee {

struct EpisodeSettings {
  enum class Terrain : std::uint8_t { Flat, Barriers };
  Terrain terrain = Terrain::Flat;
  // Barrier geometry; unset = the simulator's default.
  std::optional<double> barrier_height_m, barrier_depth_m, barrier_spacing_m, barrier_first_x_m;
  std::optional<std::uint32_t> barrier_count;
  // Seeded per-episode randomisation, 0 = off: scales uniform in [1 - r, 1 + r], offsets in [-r, r].
  double rand_body_mass = 0, rand_motor_strength = 0, rand_ground_friction = 0;
  double rand_start_position_m = 0, rand_start_yaw_rad = 0, rand_start_joint_rad = 0;
  std::optional<double> sensor_noise;                          // sigma in normalised units; unset = the robot's
  std::optional<bool> contact_sensors;                         // unset = the robot's
  std::optional<std::uint32_t> substeps;                       // physics steps per tick; unset = the robot's
  std::optional<double> fall_min_height_m, fall_max_tilt_rad;  // when an episode ends as Fell; unset = the robot's
  std::optional<double> gravity_scale;  // multiplies the robot's gravity (tropism, other worlds); unset = 1
  // Fixed scales (a heavier robot, weaker motors, another floor), unset = 1; randomisation draws
  // around them. Since isee.sim/farm 1.4; scale_motor_speed (the servos' speed limit) since
  // isee.sim 1.5 / isee.farm 1.7.
  std::optional<double> scale_body_mass, scale_motor_strength, scale_ground_friction, scale_motor_speed;
  bool operator==(const EpisodeSettings&) const = default;
};

struct SettingsProblem {
  std::string field;    // protocol name, e.g. "randomization.body_mass", "fall_max_tilt_rad"
  std::string message;  // "<field> = <value> is outside [0, 0.9]" or "<field> is not finite"
  bool non_finite = false;
};

// Every problem of `settings`, in field order; empty if it is valid.
std::vector<SettingsProblem> settings_problems(const EpisodeSettings& settings);

// Which protocol a peer speaks: isee.sim and isee.farm added the settings fields together up to
// 1.4; since then each has its own minor versions (farm 1.5 and 1.6 added fitness terms).
enum class SettingsProtocol { Sim, Farm };

// The first field `settings` sets that a peer of `protocol` minor version `minor` does not know
// and would silently ignore, e.g. "gravity_scale (1.2)"; nullopt when the peer knows every field
// that is set. Senders refuse such peers instead of running a different experiment than asked.
std::optional<std::string> field_newer_than(const EpisodeSettings& settings, unsigned minor, SettingsProtocol protocol);

// The documented ranges (also in proto/sim.proto and docs/protocols/sim.md).
namespace settings_limits {
inline constexpr double kMaxBarrierHeightM = 1.0, kMaxBarrierDepthM = 10.0, kMaxBarrierSpacingM = 100.0;
inline constexpr double kMaxBarrierFirstXM = 1000.0;  // |first_x_m|
inline constexpr std::uint32_t kMaxBarrierCount = 1000;
inline constexpr double kMaxScaleFraction = 0.9;  // body mass, motor strength, ground friction
inline constexpr double kMaxStartPositionM = 10.0, kMaxStartJointRad = 1.0;
inline constexpr double kPi = 3.14159265358979323846;  // start yaw, fall tilt
inline constexpr double kMaxSensorNoise = 1.0;
inline constexpr std::uint32_t kMaxSubsteps = 1000;
inline constexpr double kMaxFallHeightM = 10.0;
inline constexpr double kMaxGravityScale = 10.0;
inline constexpr double kMaxScale = 10.0;  // scale.body_mass, .motor_strength, .ground_friction, .motor_speed
}  // namespace settings_limits

}  // namespace isee
