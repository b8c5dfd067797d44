// isee::EpisodeSettings (the protocol's settings, optional fields = simulator defaults) <->
// yars::EpisodeSpec (the episode yars builds, with its barrier defaults filled in).
#include "yars/core/episode_spec.hpp"

namespace yars {

EpisodeSpec episode_spec(const isee::EpisodeSettings& s, std::uint64_t seed, std::uint32_t max_steps) {
  EpisodeSpec spec;
  spec.seed = seed;
  spec.max_steps = max_steps;
  spec.environment.terrain = s.terrain == isee::EpisodeSettings::Terrain::Barriers ? Terrain::Barriers : Terrain::Flat;
  auto& b = spec.environment.barriers;
  if (s.barrier_height_m) b.height_m = *s.barrier_height_m;
  if (s.barrier_depth_m) b.depth_m = *s.barrier_depth_m;
  if (s.barrier_spacing_m) b.spacing_m = *s.barrier_spacing_m;
  if (s.barrier_first_x_m) b.first_x_m = *s.barrier_first_x_m;
  if (s.barrier_count) b.count = static_cast<int>(*s.barrier_count);
  spec.randomization = {s.rand_body_mass,        s.rand_motor_strength, s.rand_ground_friction,
                        s.rand_start_position_m, s.rand_start_yaw_rad,  s.rand_start_joint_rad};
  spec.sensor_noise = s.sensor_noise;
  spec.contact_sensors = s.contact_sensors;
  if (s.substeps) spec.substeps = static_cast<int>(*s.substeps);
  spec.fall_min_height_m = s.fall_min_height_m;
  spec.fall_max_tilt_rad = s.fall_max_tilt_rad;
  spec.gravity_scale = s.gravity_scale;
  spec.scale_body_mass = s.scale_body_mass;
  spec.scale_motor_strength = s.scale_motor_strength;
  spec.scale_ground_friction = s.scale_ground_friction;
  spec.scale_motor_speed = s.scale_motor_speed;
  return spec;
}

isee::EpisodeSettings settings_of(const EpisodeSpec& spec) {
  isee::EpisodeSettings s;
  s.terrain = spec.environment.terrain == Terrain::Barriers ? isee::EpisodeSettings::Terrain::Barriers
                                                            : isee::EpisodeSettings::Terrain::Flat;
  const auto& b = spec.environment.barriers;
  if (spec.environment.terrain == Terrain::Barriers) {
    s.barrier_height_m = b.height_m;
    s.barrier_depth_m = b.depth_m;
    s.barrier_spacing_m = b.spacing_m;
    s.barrier_first_x_m = b.first_x_m;
    // A negative count cannot be a uint32: it wraps to a value above every limit.
    s.barrier_count = static_cast<std::uint32_t>(b.count);
  }
  const auto& r = spec.randomization;
  s.rand_body_mass = r.body_mass;
  s.rand_motor_strength = r.motor_strength;
  s.rand_ground_friction = r.ground_friction;
  s.rand_start_position_m = r.start_position_m;
  s.rand_start_yaw_rad = r.start_yaw_rad;
  s.rand_start_joint_rad = r.start_joint_rad;
  s.sensor_noise = spec.sensor_noise;
  s.contact_sensors = spec.contact_sensors;
  if (spec.substeps) s.substeps = static_cast<std::uint32_t>(*spec.substeps);
  s.fall_min_height_m = spec.fall_min_height_m;
  s.fall_max_tilt_rad = spec.fall_max_tilt_rad;
  s.gravity_scale = spec.gravity_scale;
  s.scale_body_mass = spec.scale_body_mass;
  s.scale_motor_strength = spec.scale_motor_strength;
  s.scale_ground_friction = spec.scale_ground_friction;
  s.scale_motor_speed = spec.scale_motor_speed;
  return s;
}

}  // namespace yars
