#pragma once
// isee::EpisodeSettings <-> the isee.sim fields of a message that carries them: isee.sim.v1.Reset
// (a controller resetting an episode) and isee.farm.v1.EvalSpec (a server sending a task). Both
// messages hold the same fields under the same names (environment, randomization, sensor_noise,
// contact_sensors, substeps, fall_min_height_m, fall_max_tilt_rad, gravity_scale), so one template is the one codec
// of the settings for every peer. Decoding judges the values with isee::settings_problems(), the
// one validation every reader of settings shares.
#include <vector>

#include "common/episode_settings.hpp"
#include "proto/sim.pb.h"

namespace isee {

template <class Message>
void encode_settings(const EpisodeSettings& s, Message& out) {
  namespace spb = isee::sim::v1;
  auto& env = *out.mutable_environment();
  env.set_terrain(s.terrain == EpisodeSettings::Terrain::Barriers ? spb::Environment::BARRIERS
                                                                  : spb::Environment::FLAT);
  if (s.barrier_height_m) env.set_barrier_height_m(*s.barrier_height_m);
  if (s.barrier_depth_m) env.set_barrier_depth_m(*s.barrier_depth_m);
  if (s.barrier_spacing_m) env.set_barrier_spacing_m(*s.barrier_spacing_m);
  if (s.barrier_count) env.set_barrier_count(*s.barrier_count);
  if (s.barrier_first_x_m) env.set_barrier_first_x_m(*s.barrier_first_x_m);
  auto& rand = *out.mutable_randomization();
  rand.set_body_mass(s.rand_body_mass);
  rand.set_motor_strength(s.rand_motor_strength);
  rand.set_ground_friction(s.rand_ground_friction);
  rand.set_start_position_m(s.rand_start_position_m);
  rand.set_start_yaw_rad(s.rand_start_yaw_rad);
  rand.set_start_joint_rad(s.rand_start_joint_rad);
  if (s.sensor_noise) out.set_sensor_noise(*s.sensor_noise);
  if (s.contact_sensors) out.set_contact_sensors(*s.contact_sensors);
  if (s.substeps) out.set_substeps(*s.substeps);
  if (s.fall_min_height_m) out.set_fall_min_height_m(*s.fall_min_height_m);
  if (s.fall_max_tilt_rad) out.set_fall_max_tilt_rad(*s.fall_max_tilt_rad);
  if (s.gravity_scale) out.set_gravity_scale(*s.gravity_scale);
}

// Fills `s` and returns every problem (an unknown terrain, then settings_problems()); `s` is
// meaningful only when none.
template <class Message>
std::vector<SettingsProblem> decode_settings(const Message& in, EpisodeSettings& s) {
  namespace spb = isee::sim::v1;
  s = EpisodeSettings{};
  std::vector<SettingsProblem> problems;
  const auto& env = in.environment();
  if (env.terrain() == spb::Environment::BARRIERS)
    s.terrain = EpisodeSettings::Terrain::Barriers;
  else if (env.terrain() != spb::Environment::FLAT && env.terrain() != spb::Environment::TERRAIN_UNSPECIFIED)
    problems.push_back({"environment.terrain",
                        "environment.terrain = " + std::to_string(static_cast<int>(env.terrain())) + " is unknown",
                        false});
  if (env.has_barrier_height_m()) s.barrier_height_m = env.barrier_height_m();
  if (env.has_barrier_depth_m()) s.barrier_depth_m = env.barrier_depth_m();
  if (env.has_barrier_spacing_m()) s.barrier_spacing_m = env.barrier_spacing_m();
  if (env.has_barrier_count()) s.barrier_count = env.barrier_count();
  if (env.has_barrier_first_x_m()) s.barrier_first_x_m = env.barrier_first_x_m();
  const auto& r = in.randomization();
  s.rand_body_mass = r.body_mass();
  s.rand_motor_strength = r.motor_strength();
  s.rand_ground_friction = r.ground_friction();
  s.rand_start_position_m = r.start_position_m();
  s.rand_start_yaw_rad = r.start_yaw_rad();
  s.rand_start_joint_rad = r.start_joint_rad();
  if (in.has_sensor_noise()) s.sensor_noise = in.sensor_noise();
  if (in.has_contact_sensors()) s.contact_sensors = in.contact_sensors();
  if (in.has_substeps()) s.substeps = in.substeps();
  if (in.has_fall_min_height_m()) s.fall_min_height_m = in.fall_min_height_m();
  if (in.has_fall_max_tilt_rad()) s.fall_max_tilt_rad = in.fall_max_tilt_rad();
  if (in.has_gravity_scale()) s.gravity_scale = in.gravity_scale();
  for (auto& p : settings_problems(s)) problems.push_back(std::move(p));
  return problems;
}

}  // namespace isee
