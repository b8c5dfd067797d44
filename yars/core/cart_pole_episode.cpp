#include "yars/core/cart_pole_episode.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace yars {
namespace {

void refuse(const std::string& what) { throw std::invalid_argument("the cart-pole has no " + what); }

void sense(CartPoleRun& r) {
  const CartPole& p = r.plant;
  const CartPole& nominal = *r.model->cart_pole;  // the scales of what the network sees are the robot's
  Observation& o = r.obs;
  o.t = static_cast<double>(o.step) * r.model->control_period_s;
  o.sensors.clear();
  o.observables.clear();
  auto sensor = [&](double v) {
    const double noise = r.noise_rng.normal();  // drawn whatever sigma is, as the Aibo's sensors
    o.sensors.push_back(r.sensor_noise > 0.0 ? v + r.sensor_noise * noise : v);
  };
  const CartPoleState& s = r.state;
  sensor(s.x / nominal.scale_x_m);
  sensor(s.v / nominal.scale_v_m_s);
  for (int i = 0; i < p.poles; ++i) {
    sensor(s.angle[i] / nominal.scale_angle_rad);
    sensor(s.omega[i] / nominal.scale_omega_rad_s);
  }
  const bool finite = std::isfinite(s.x) && std::isfinite(s.v) && std::isfinite(s.angle[0]) &&
                      std::isfinite(s.omega[0]) && std::isfinite(s.angle[1]) && std::isfinite(s.omega[1]);
  const bool failed = cart_pole_failed(p, s, r.max_angle_rad);
  o.observables.insert(o.observables.end(), {s.x, s.v});
  for (int i = 0; i < p.poles; ++i) o.observables.insert(o.observables.end(), {s.angle[i], s.omega[i]});
  o.observables.insert(o.observables.end(), {r.force, o.t, failed ? 1.0 : 0.0, failed ? 0.0 : 1.0});
  set_status(o, !finite, failed && finite, r.spec.max_steps);
}

}  // namespace

std::unique_ptr<CartPoleRun> start_cart_pole(std::shared_ptr<const RobotModel> model, const EpisodeSpec& spec) {
  if (spec.environment.terrain != Terrain::Flat) refuse("terrain (barriers)");
  if (spec.randomization.start_yaw_rad != 0.0) refuse("start heading (randomization.start_yaw_rad)");
  if (spec.contact_sensors.value_or(false)) refuse("contact sensors");
  if (spec.fall_min_height_m) refuse("fall height (the poles fail by angle: fall_max_tilt_rad)");
  if (spec.scale_motor_speed) refuse("servo speed limit (scale.motor_speed: a force pushes the cart)");
  auto run = std::make_unique<CartPoleRun>();
  CartPoleRun& r = *run;
  r.model = std::move(model);
  r.spec = spec;
  const RobotModel& m = *r.model;
  CartPole& p = r.plant = *m.cart_pole;
  r.substeps = spec.substeps.value_or(m.substeps);
  r.dt = m.control_period_s / r.substeps;
  r.gravity = m.gravity * spec.gravity_scale.value_or(1.0);
  r.max_angle_rad = spec.fall_max_tilt_rad.value_or(m.fall.max_tilt_rad);
  r.sensor_noise = spec.sensor_noise.value_or(m.sensor_noise);
  r.noise_rng.reseed(isee::derive_seed(spec.seed, {static_cast<std::uint64_t>(isee::Stream::SensorNoise)}));

  // Fixed scales, then the randomisation around them; every draw is made whatever its range, so
  // the streams stay aligned (as build_world.cpp does for the rigid bodies).
  const double mass = spec.scale_body_mass.value_or(1.0);
  p.cart_mass_kg *= mass;
  for (auto& pm : p.pole_mass_kg) pm *= mass;
  p.force_n *= spec.scale_motor_strength.value_or(1.0);
  p.cart_friction *= spec.scale_ground_friction.value_or(1.0);
  isee::Rng rng(isee::derive_seed(spec.seed, {static_cast<std::uint64_t>(isee::Stream::Randomize)}));
  const auto& rnd = spec.randomization;
  auto scale = [&](double range) { return rng.uniform(1.0 - range, 1.0 + range); };
  auto offset = [&](double range) { return rng.uniform(-range, range); };
  p.cart_mass_kg *= scale(rnd.body_mass);
  for (auto& pm : p.pole_mass_kg) pm *= scale(rnd.body_mass);
  p.force_n *= scale(rnd.motor_strength);
  p.cart_friction *= scale(rnd.ground_friction);
  r.state = cart_pole_start(p);
  r.state.x += offset(rnd.start_position_m);
  for (int i = 0; i < 2; ++i) {
    const double a = offset(rnd.start_joint_rad);
    if (i < p.poles) r.state.angle[i] += a;
  }
  r.obs.step = 0;
  sense(r);
  return run;
}

void step_cart_pole(CartPoleRun& r, std::span<const double> motor_commands) {
  r.force = std::clamp(motor_commands[0], -1.0, 1.0) * r.plant.force_n;
  for (int k = 0; k < r.substeps; ++k) r.state = cart_pole_rk4(r.plant, r.gravity, r.state, r.force, r.dt);
  ++r.obs.step;
  sense(r);
}

std::vector<BodyPose> cart_pole_poses(const CartPoleRun& r) {
  const RobotModel& m = *r.model;
  std::vector<BodyPose> out(m.bodies.size());
  // The loader places the bodies at the start with every pole upright (robot_loader's cart-pole
  // model); now the cart moves along x and each pole turns about +y around its hinge, at the
  // pole's lower end (a positive angle leans towards +x).
  out[0].pos = m.bodies[0].pos + Eigen::Vector3d(r.state.x, 0, 0);
  for (int i = 0; i < r.plant.poles && i + 1 < static_cast<int>(out.size()); ++i) {
    const Eigen::Vector3d& upright = m.bodies[i + 1].pos;
    const double a = r.state.angle[i], half = 0.5 * m.cart_pole->pole_length_m[i];
    const Eigen::Vector3d hinge(upright.x() + r.state.x, upright.y(), upright.z() - half);
    out[i + 1].pos = hinge + half * Eigen::Vector3d(std::sin(a), 0, std::cos(a));
    out[i + 1].quat = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
  }
  return out;
}

}  // namespace yars
