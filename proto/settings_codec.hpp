#pragma once
// isee::EpisodeSettings <-> isee.sim.v1.EpisodeSettings, the one message of the settings, as the
// two messages that carry it hold it: isee.sim.v1.Reset (a controller resetting an episode) and
// isee.farm.v1.EvalSpec (a server sending a task). Since 1.3 both carry the message (`settings`);
// up to 1.2 they held its fields flat, under the same names, and a 1.3 writer still writes those
// too so that older readers understand it. The flat form is frozen at 1.2: a new setting goes
// into the message, the struct, its validation and this file's encode/decode, nowhere else.
// Decoding judges the values with isee::settings_problems(), the one validation every reader of
// settings shares.
#include <vector>

#include "common/episode_settings.hpp"
#include "proto/sim.pb.h"

namespace isee {

namespace detail {

// The settings of isee.sim 1.2, in a message holding them under their names: EpisodeSettings, or
// Reset and EvalSpec (flat, for readers of 1.0-1.2).
template <class Message>
void encode_v12_fields(const EpisodeSettings& s, Message& out) {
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

template <class Message>
void decode_v12_fields(const Message& in, EpisodeSettings& s, std::vector<SettingsProblem>& problems) {
  namespace spb = isee::sim::v1;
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
}

}  // namespace detail

// The message itself.
inline void encode_settings_message(const EpisodeSettings& s, isee::sim::v1::EpisodeSettings& out) {
  detail::encode_v12_fields(s, out);
  // Settings newer than 1.2 are written here (and only here).
  if (s.scale_body_mass) out.mutable_scale()->set_body_mass(*s.scale_body_mass);
  if (s.scale_motor_strength) out.mutable_scale()->set_motor_strength(*s.scale_motor_strength);
  if (s.scale_ground_friction) out.mutable_scale()->set_ground_friction(*s.scale_ground_friction);
  if (s.scale_motor_speed) out.mutable_scale()->set_motor_speed(*s.scale_motor_speed);
}

inline void decode_settings_message(const isee::sim::v1::EpisodeSettings& in, EpisodeSettings& s,
                                    std::vector<SettingsProblem>& problems) {
  detail::decode_v12_fields(in, s, problems);
  // Settings newer than 1.2 are read here (and only here).
  const auto& scale = in.scale();
  if (scale.has_body_mass()) s.scale_body_mass = scale.body_mass();
  if (scale.has_motor_strength()) s.scale_motor_strength = scale.motor_strength();
  if (scale.has_ground_friction()) s.scale_ground_friction = scale.ground_friction();
  if (scale.has_motor_speed()) s.scale_motor_speed = scale.motor_speed();
}

// Into a Reset or an EvalSpec: the message, and the 1.2 fields flat for older readers.
template <class Carrier>
void encode_settings(const EpisodeSettings& s, Carrier& out) {
  encode_settings_message(s, *out.mutable_settings());
  detail::encode_v12_fields(s, out);
}

// From a Reset or an EvalSpec: its `settings`, or (a writer of 1.0-1.2) its flat fields. Fills
// `s` and returns every problem (an unknown terrain, then settings_problems()); `s` is
// meaningful only when none.
template <class Carrier>
std::vector<SettingsProblem> decode_settings(const Carrier& in, EpisodeSettings& s) {
  s = EpisodeSettings{};
  std::vector<SettingsProblem> problems;
  if (in.has_settings())
    decode_settings_message(in.settings(), s, problems);
  else
    detail::decode_v12_fields(in, s, problems);
  for (auto& p : settings_problems(s)) problems.push_back(std::move(p));
  return problems;
}

}  // namespace isee
