#include "yars/core/robot_description.hpp"

#include <limits>

#include "yars/core/joint_mapping.hpp"

namespace yars {

RobotDescription describe(const RobotModel& m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  RobotDescription d;
  d.robot = m.name;
  d.mass_kg = m.total_mass();
  d.control_period_s = m.control_period_s;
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
