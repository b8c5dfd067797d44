#pragma once
// What one episode is: environment, per-episode randomisation, limits and overrides of the robot
// file's defaults; and what one control tick returns.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "common/episode_settings.hpp"

namespace yars {

enum class Terrain { Flat, Barriers };

// Low barriers across the path (thesis Fig. 3.7): boxes spanning y in [-1, 1] m, the first one's
// near face at first_x_m, then every spacing_m along +x.
struct BarrierSpec {
  double height_m = 0.01;
  double depth_m = 0.02;    // extent along x
  double spacing_m = 0.25;  // near face to near face
  int count = 8;
  double first_x_m = 0.3;
};

struct EnvironmentSpec {
  Terrain terrain = Terrain::Flat;
  BarrierSpec barriers;
};

// A static box of the environment, world frame: centre and full extents (m).
struct StaticBox {
  double center[3] = {0, 0, 0};
  double size[3] = {0, 0, 0};
};

// The barriers an environment places (none on flat ground): what the simulator collides with and
// what a viewer draws.
std::vector<StaticBox> barrier_boxes(const EnvironmentSpec& environment);

// Per-episode, seeded (isee::Stream::Randomize); all 0 = off. Scales are uniform in [1-r, 1+r].
struct Randomization {
  double body_mass = 0;         // each body's mass and inertia, independently
  double motor_strength = 0;    // max torque of every motor (one factor per motor)
  double ground_friction = 0;   // friction coefficient (one factor per episode)
  double start_position_m = 0;  // start x and y offsets, uniform in [-r, r]
  double start_yaw_rad = 0;     // start yaw, uniform in [-r, r]
  double start_joint_rad = 0;   // start angle of every joint, uniform in [-r, r], clipped to its range
};

struct EpisodeSpec {
  std::uint64_t seed = 0;
  EnvironmentSpec environment;
  Randomization randomization;
  std::uint32_t max_steps = 0;          // 0 = no limit
  std::optional<double> sensor_noise;   // sigma in normalised units; default from the robot file
  std::optional<bool> contact_sensors;  // default from the robot file; off: channels stay, read 0
  // When the episode ends as Fell (default from the robot file's `fall`): an experiment can demand
  // a walking posture, so that crawling on the shins ends the episode like a fall.
  std::optional<double> fall_min_height_m;  // trunk centre of mass below this (m, >= 0)
  std::optional<double> fall_max_tilt_rad;  // trunk z axis tilted more than this from vertical (rad, (0, pi])
  std::optional<int> substeps;              // physics steps per control tick; default from the robot file
  std::optional<double> gravity_scale;      // multiplies the robot file's gravity; default 1
  // Fixed scales of every episode alike, default 1; the randomisation draws around them.
  std::optional<double> scale_body_mass, scale_motor_strength, scale_ground_friction, scale_motor_speed;
};

// The episode of `settings` (what a client asked for: unset values are the robot's or these
// defaults) and the inverse, for the one validation of isee::settings_problems.
EpisodeSpec episode_spec(const isee::EpisodeSettings& settings, std::uint64_t seed, std::uint32_t max_steps);
isee::EpisodeSettings settings_of(const EpisodeSpec& spec);

enum class EpisodeStatus { Running, StepLimit, Fell, Diverged };

std::string_view to_string(EpisodeStatus status);

struct Observation {
  std::uint64_t step = 0;
  double t = 0;                     // step * control period, s
  std::vector<double> sensors;      // in describe() order
  std::vector<double> observables;  // in describe() order
  bool done = false;
  EpisodeStatus status = EpisodeStatus::Running;
};

// How a tick ends an episode, in this order: the physics diverged, the robot fell, the step limit
// (max_steps, 0 = none) was reached; else it runs on.
inline void set_status(Observation& o, bool diverged, bool fell, std::uint32_t max_steps) {
  if (diverged)
    o.status = EpisodeStatus::Diverged;
  else if (fell)
    o.status = EpisodeStatus::Fell;
  else if (max_steps != 0 && o.step >= max_steps)
    o.status = EpisodeStatus::StepLimit;
  else
    o.status = EpisodeStatus::Running;
  o.done = o.status != EpisodeStatus::Running;
}

}  // namespace yars
