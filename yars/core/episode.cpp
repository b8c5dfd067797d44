// The order of a control tick: per physics substep actuate -> collide -> dWorldStep -> feedback;
// then sense once. Everything else lives in the stage files.
#include "yars/core/episode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "yars/core/cart_pole_episode.hpp"
#include "yars/core/episode_state.hpp"
#include "yars/core/joint_mapping.hpp"

namespace yars {
namespace {

// The one validation of episode settings (isee::settings_problems), as every peer applies it.
void check_spec(const EpisodeSpec& spec) {
  if (const auto problems = isee::settings_problems(settings_of(spec)); !problems.empty())
    throw std::invalid_argument("episode spec: " + problems.front().message);
}

}  // namespace

std::string_view to_string(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::Running: return "running";
    case EpisodeStatus::StepLimit: return "step_limit";
    case EpisodeStatus::Fell: return "fell";
    case EpisodeStatus::Diverged: return "diverged";
  }
  return "unknown";
}

Episode::Episode(std::shared_ptr<const RobotModel> model, const EpisodeSpec& spec) {
  if (!model) throw std::invalid_argument("episode: no robot model");
  validate(*model);
  check_spec(spec);
  if (model->cart_pole) {
    cart_pole_ = start_cart_pole(std::move(model), spec);
    return;
  }
  state_ = std::make_unique<EpisodeState>();
  EpisodeState& s = *state_;
  s.model = std::move(model);
  s.spec = spec;
  const RobotModel& m = *s.model;
  s.substeps = spec.substeps.value_or(m.substeps);
  s.dt = m.control_period_s / s.substeps;
  s.sensor_noise = spec.sensor_noise.value_or(m.sensor_noise);
  s.contact_sensors = spec.contact_sensors.value_or(m.contact_sensors_enabled);
  s.fall_min_height_m = spec.fall_min_height_m.value_or(m.fall.min_height_m);
  s.fall_max_tilt_rad = spec.fall_max_tilt_rad.value_or(m.fall.max_tilt_rad);
  s.noise_rng.reseed(isee::derive_seed(spec.seed, {static_cast<std::uint64_t>(isee::Stream::SensorNoise)}));
  s.target.assign(m.dofs.size(), 0.0);
  s.target_rate.assign(m.dofs.size(), 0.0);
  s.paw_force.assign(m.contact_sensors.size(), 0.0);
  s.joint_torque.assign(m.dofs.size(), 0.0);
  build_world(s);
  for (int i = 0; i < m.n_dof(); ++i) s.target[i] = dof_angle(s, i);  // hold the start pose
  s.obs.step = 0;
  sense(s);
}

Episode::~Episode() = default;
Episode::Episode(Episode&&) noexcept = default;
Episode& Episode::operator=(Episode&&) noexcept = default;

const Observation& Episode::observation() const { return cart_pole_ ? cart_pole_->obs : state_->obs; }
const RobotModel& Episode::model() const { return cart_pole_ ? *cart_pole_->model : *state_->model; }

std::vector<BodyPose> Episode::body_poses() const {
  if (cart_pole_) return cart_pole_poses(*cart_pole_);
  std::vector<BodyPose> out(state_->bodies.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const dReal* p = dBodyGetPosition(state_->bodies[i]);
    const dReal* q = dBodyGetQuaternion(state_->bodies[i]);  // w, x, y, z
    out[i].pos = {p[0], p[1], p[2]};
    out[i].quat = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  }
  return out;
}
const EpisodeSpec& Episode::spec() const { return cart_pole_ ? cart_pole_->spec : state_->spec; }

const Observation& Episode::step(std::span<const double> motor_commands) {
  const Observation& now = observation();
  const RobotModel& m = model();
  if (now.done) throw std::logic_error("episode is done (" + std::string(to_string(now.status)) + ")");
  const std::size_t motors = m.cart_pole ? 1 : m.dofs.size();
  if (motor_commands.size() != motors)
    throw std::invalid_argument("expected " + std::to_string(motors) + " motor commands, got " +
                                std::to_string(motor_commands.size()));
  for (std::size_t i = 0; i < motor_commands.size(); ++i)
    if (!std::isfinite(motor_commands[i]))
      throw std::invalid_argument("motor command '" + (m.cart_pole ? std::string("cart") : m.dofs[i].name) +
                                  ".cmd' is not finite");
  if (cart_pole_) {
    step_cart_pole(*cart_pole_, motor_commands);
    return cart_pole_->obs;
  }
  EpisodeState& s = *state_;
  for (std::size_t i = 0; i < motor_commands.size(); ++i) {
    const double target = to_angle(m.dofs[i], motor_commands[i]);
    s.target_rate[i] = (target - s.target[i]) / m.control_period_s;
    s.target[i] = target;
  }

  std::fill(s.paw_force.begin(), s.paw_force.end(), 0.0);
  std::fill(s.joint_torque.begin(), s.joint_torque.end(), 0.0);
  for (int k = 0; k < s.substeps; ++k) {
    actuate(s);
    collide(s);
    dWorldStep(s.ode.world(), s.dt);
    accumulate_feedback(s);
  }
  ++s.obs.step;
  sense(s);
  return s.obs;
}

}  // namespace yars
