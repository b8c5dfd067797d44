#include "yars/core/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace yars {
namespace {

[[noreturn]] void fail(const RobotModel& m, const std::string& what) {
  throw std::invalid_argument("robot '" + m.name + "': " + what);
}

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

void validate_cart_pole(const RobotModel& m) {
  const CartPole& p = *m.cart_pole;
  if (p.poles != 1 && p.poles != 2) fail(m, "a cart-pole has 1 or 2 poles");
  if (!m.dofs.empty() || !m.joints.empty()) fail(m, "a cart-pole has no joints or motors of its own");
  if (m.bodies.size() != static_cast<std::size_t>(1 + p.poles)) fail(m, "a cart-pole's bodies are its cart and poles");
  if (!positive_finite(p.cart_mass_kg)) fail(m, "cart mass must be > 0");
  for (int i = 0; i < p.poles; ++i)
    if (!positive_finite(p.pole_mass_kg[i]) || !positive_finite(p.pole_length_m[i]))
      fail(m, "pole " + std::to_string(i + 1) + " needs a mass and a length > 0");
  if (!(p.force_n >= 0.0 && std::isfinite(p.force_n))) fail(m, "force must be >= 0");
  if (!(p.cart_friction >= 0.0 && std::isfinite(p.cart_friction)) ||
      !(p.pole_friction >= 0.0 && std::isfinite(p.pole_friction)))
    fail(m, "frictions must be >= 0");
  if (!positive_finite(p.track_half_m)) fail(m, "the track's half length must be > 0");
  if (!std::isfinite(p.start_angle_rad)) fail(m, "the start angle is not finite");
  for (double scale : {p.scale_x_m, p.scale_v_m_s, p.scale_angle_rad, p.scale_omega_rad_s})
    if (!positive_finite(scale)) fail(m, "every sensor scale must be > 0");
}

}  // namespace

double RobotModel::total_mass() const {
  double sum = 0.0;
  for (const auto& b : bodies) sum += b.mass;
  return sum;
}

void validate(const RobotModel& m) {
  const int n_body = static_cast<int>(m.bodies.size());
  if (n_body == 0) fail(m, "has no bodies");
  for (const auto& b : m.bodies) {
    if (!positive_finite(b.mass)) fail(m, "body '" + b.name + "' has mass " + std::to_string(b.mass));
    if (!b.inertia.allFinite() || b.inertia.diagonal().minCoeff() <= 0.0)
      fail(m, "body '" + b.name + "' has a non-positive inertia");
  }
  for (const auto& g : m.geoms) {
    if (g.body < 0 || g.body >= n_body) fail(m, "geometry of link '" + g.link + "' has no body");
    const int n_size = g.type == GeomType::Box ? 3 : g.type == GeomType::Sphere ? 1 : 2;
    for (int i = 0; i < n_size; ++i)
      if (!positive_finite(g.size[i])) fail(m, "geometry of link '" + g.link + "' has a non-positive size");
    if (g.contact_sensor >= static_cast<int>(m.contact_sensors.size()))
      fail(m, "geometry of link '" + g.link + "' refers to a missing contact sensor");
  }
  std::unordered_set<std::string> names;
  for (std::size_t i = 0; i < m.dofs.size(); ++i) {
    const auto& d = m.dofs[i];
    if (!names.insert(d.name).second) fail(m, "two motors are named '" + d.name + "'");
    if (d.joint < 0 || d.joint >= static_cast<int>(m.joints.size())) fail(m, "motor '" + d.name + "' has no joint");
    if (m.joints[d.joint].dof[d.axis] != static_cast<int>(i)) fail(m, "motor '" + d.name + "' is not its joint's");
    if (!(d.lower < d.upper) || !std::isfinite(d.lower) || !std::isfinite(d.upper))
      fail(m, "motor '" + d.name + "' has an empty range");
    if (d.has_stops && !(d.stop_lower <= d.lower && d.stop_upper >= d.upper))
      fail(m, "motor '" + d.name + "' has stops inside its command range");
    if (d.has_stops && (d.stop_lower < -M_PI || d.stop_upper > M_PI))
      fail(m, "motor '" + d.name + "' has stops outside [-pi, pi] (ODE ignores those)");
    if (!positive_finite(d.max_torque))
      fail(m, "motor '" + d.name + "' has max torque " + std::to_string(d.max_torque));
    if (!positive_finite(d.max_speed)) fail(m, "motor '" + d.name + "' has max speed " + std::to_string(d.max_speed));
  }
  for (const auto& j : m.joints) {
    if (j.parent_body < 0 || j.parent_body >= n_body || j.child_body <= 0 || j.child_body >= n_body)
      fail(m, "a joint connects missing bodies");
    const int n_axis = j.type == JointType::Universal ? 2 : 1;
    for (int a = 0; a < n_axis; ++a) {
      if (std::abs(j.axis[a].norm() - 1.0) > 1e-9) fail(m, "a joint axis is not a unit vector");
      if (j.dof[a] < 0) fail(m, "a joint axis has no motor");
    }
  }
  for (const auto& c : m.contact_sensors)
    if (!names.insert(c.name + ".contact").second) fail(m, "two contact sensors are named '" + c.name + "'");
  for (std::size_t c = 0; c < m.contact_sensors.size(); ++c)
    if (std::none_of(m.geoms.begin(), m.geoms.end(),
                     [&](const Geom& g) { return g.contact_sensor == static_cast<int>(c); }))
      fail(m, "contact sensor '" + m.contact_sensors[c].name + "' has no sensing geometry");
  if (!positive_finite(m.control_period_s)) fail(m, "control period must be > 0");
  if (m.substeps < 1 || m.substeps > 1000) fail(m, "substeps must be in [1, 1000]");
  if (!std::isfinite(m.gravity)) fail(m, "gravity is not finite");
  if (!(m.erp > 0.0 && m.erp <= 1.0)) fail(m, "erp must be in (0, 1]");
  if (!(m.cfm >= 0.0 && std::isfinite(m.cfm))) fail(m, "cfm must be >= 0");
  if (!(m.sensor_noise >= 0.0 && std::isfinite(m.sensor_noise))) fail(m, "sensor noise must be >= 0");
  if (!positive_finite(m.servo.kp) || !positive_finite(m.servo.kd)) fail(m, "servo kp and kd must be > 0");
  if (!(m.contact.mu >= 0.0 && std::isfinite(m.contact.mu))) fail(m, "friction mu must be >= 0");
  if (!positive_finite(m.contact.kp) || !(m.contact.kd >= 0.0 && std::isfinite(m.contact.kd)))
    fail(m, "contact kp must be > 0 and kd >= 0");
  if (m.contact.max_contacts < 1 || m.contact.max_contacts > 64) fail(m, "max contacts must be in [1, 64]");
  if (!(m.contact.threshold_n >= 0.0)) fail(m, "contact threshold must be >= 0");
  if (!std::isfinite(m.fall.min_height_m) || !(m.fall.max_tilt_rad > 0.0)) fail(m, "fall thresholds are invalid");
  if (m.cart_pole) validate_cart_pole(m);
}

}  // namespace yars
