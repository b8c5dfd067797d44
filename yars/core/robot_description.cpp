#include "yars/core/robot_description.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "yars/core/joint_mapping.hpp"

namespace yars {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The cart-pole's channels (cart_pole_episode.hpp): the network sees the state scaled (not clamped:
// a pole about to fail reads beyond 1), commands the force, and the fitness counts `balanced`.
void describe_cart_pole(const RobotModel& m, RobotDescription& d) {
  const CartPole& p = *m.cart_pole;
  const double x = p.track_half_m / p.scale_x_m, a = m.fall.max_tilt_rad / p.scale_angle_rad;
  d.sensors.push_back({"cart.x", -x, x, "1"});
  d.sensors.push_back({"cart.v", -kInf, kInf, "1"});
  for (int i = 1; i <= p.poles; ++i) {
    d.sensors.push_back({"pole" + std::to_string(i) + ".angle", -a, a, "1"});
    d.sensors.push_back({"pole" + std::to_string(i) + ".omega", -kInf, kInf, "1"});
  }
  MotorChannelInfo force;
  force.name = "cart.cmd";  // force = cmd * force_n, N
  force.unit = "1";
  d.motors.push_back(force);
  d.observables.push_back({"x", -p.track_half_m, p.track_half_m, "m"});
  d.observables.push_back({"vx", -kInf, kInf, "m/s"});
  for (int i = 1; i <= p.poles; ++i) {
    d.observables.push_back({"pole" + std::to_string(i) + ".q", -M_PI, M_PI, "rad"});
    d.observables.push_back({"pole" + std::to_string(i) + ".qd", -kInf, kInf, "rad/s"});
  }
  d.observables.push_back({"force", -p.force_n, p.force_n, "N"});
  d.observables.push_back({"t", 0, kInf, "s"});
  d.observables.push_back({"fell", 0, 1, "1"});
  d.observables.push_back({"balanced", 0, 1, "1"});  // 1 while every pole is up and the cart on the track
}

}  // namespace

RobotDescription describe(const RobotModel& m) {
  RobotDescription d;
  d.robot = m.name;
  d.mass_kg = m.total_mass();
  d.control_period_s = m.control_period_s;
  if (m.cart_pole) {
    describe_cart_pole(m, d);
    return d;
  }
  for (const auto& dof : m.dofs) d.sensors.push_back({dof.name + ".angle", -1, 1, "1"});
  for (const auto& c : m.contact_sensors) d.sensors.push_back({c.name + ".contact", 0, 1, "1"});
  for (const auto& dof : m.dofs) {
    MotorChannelInfo c;
    c.name = dof.name + ".cmd";
    c.unit = "1";
    c.min_rad = to_angle(dof, -1.0);
    c.max_rad = to_angle(dof, 1.0);
    d.motors.push_back(c);
  }
  for (const char* n : {"x", "y", "z"}) d.observables.push_back({n, -kInf, kInf, "m"});
  d.observables.push_back({"roll", -M_PI, M_PI, "rad"});
  d.observables.push_back({"pitch", -M_PI / 2, M_PI / 2, "rad"});
  d.observables.push_back({"yaw", -M_PI, M_PI, "rad"});
  for (const char* n : {"vx", "vy", "vz"}) d.observables.push_back({n, -kInf, kInf, "m/s"});
  for (const auto& dof : m.dofs) {
    const double lo = dof.has_stops ? dof.stop_lower : -M_PI;
    const double hi = dof.has_stops ? dof.stop_upper : M_PI;
    d.observables.push_back({dof.name + ".q", lo, hi, "rad"});
    d.observables.push_back({dof.name + ".qd", -kInf, kInf, "rad/s"});
    d.observables.push_back({dof.name + ".torque", -kInf, kInf, "N m"});
  }
  for (const auto& c : m.contact_sensors) d.observables.push_back({c.name + ".paw_force", 0, kInf, "N"});
  for (const auto& c : m.contact_sensors) {
    for (const char* axis : {"x", "y", "z"}) d.observables.push_back({c.name + ".paw_" + axis, -kInf, kInf, "m"});
    for (const char* axis : {"vx", "vy"}) d.observables.push_back({c.name + ".paw_" + axis, -kInf, kInf, "m/s"});
  }
  for (const auto& c : m.contact_sensors) d.observables.push_back({c.name + ".paw_slip", 0, kInf, "m/s"});
  d.observables.push_back({"t", 0, kInf, "s"});
  d.observables.push_back({"fell", 0, 1, "1"});
  return d;
}

}  // namespace yars
