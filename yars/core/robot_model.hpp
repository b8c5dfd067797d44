#pragma once
// The immutable description of a robot as yars simulates it: rigid bodies (URDF links after fixed
// links were merged into their parents), actuated joints, one degree of freedom (DOF) per motor,
// contact sensors and every physics parameter. Built once by yars/load from URDF + YAML and shared
// read-only by any number of episodes and threads (the mjModel of MuJoCo; the mutable state lives in
// yars::Episode). Everything is in SI units; poses are given at the zero configuration (all joint
// angles 0) in the robot frame: x forward, y left, z up, before the start pose is applied.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "yars/core/cart_pole.hpp"

namespace yars {

enum class GeomType { Box, Sphere, Capsule, Cylinder };

struct Geom {
  GeomType type = GeomType::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();     // box: full extents (m); sphere: (radius, 0, 0);
                                                      // capsule/cylinder: (radius, length without caps, 0)
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();      // relative to the body frame (m); capsule/cylinder
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();  // axis is the local z axis
  int body = -1;                                      // index into RobotModel::bodies
  std::string link;         // URDF link the geometry came from (a merged fixed link keeps its name)
  int contact_sensor = -1;  // index into RobotModel::contact_sensors, -1 = none
  // Colour for viewers (r, g, b, a in [0, 1]): the URDF link's visual material, else a default.
  // No effect on the physics.
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);
};

struct Body {
  std::string name;                                   // URDF link that owns the body
  double mass = 0;                                    // kg, > 0
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2 about the centre of mass, body frame
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();      // centre of mass (= body frame origin), m
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();  // body frame orientation
};

// Hinge = one revolute URDF joint. Universal = two revolute URDF joints through a massless link
// with the same pivot and perpendicular axes (the Aibo's 2-DOF shoulder): one ODE joint, no extra
// body, 4 instead of 10 constraint rows.
enum class JointType { Hinge, Universal };

struct Joint {
  JointType type = JointType::Hinge;
  int parent_body = -1;
  int child_body = -1;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  // m
  // Unit axes; a positive angle rotates the child about the axis (right-hand rule) relative to the
  // parent. axis[0] is fixed in the parent, axis[1] (universal only) in the child.
  std::array<Eigen::Vector3d, 2> axis = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  std::array<int, 2> dof = {-1, -1};  // index into RobotModel::dofs per axis
};

// One actuated degree of freedom: a position servo, one motor channel and one angle sensor.
struct Dof {
  std::string name;        // URDF joint name; channels are <name>.cmd and <name>.angle
  int joint = -1;          // index into RobotModel::joints
  int axis = 0;            // 0 or 1 (universal joints)
  double lower = -1;       // rad, command/sensor range: [-1, 0] maps onto [lower, 0], [0, 1] onto
  double upper = 1;        // [0, upper] if lower < 0 < upper, else [-1, 1] onto [lower, upper]
  double stop_lower = -1;  // rad, ODE joint stops (mechanical limits), outside [lower, upper]
  double stop_upper = 1;
  bool has_stops = true;  // false for continuous joints
  double max_torque = 1;  // N m, servo torque limit
  double max_speed = 1;   // rad/s, servo speed limit
};

struct ContactSensor {
  std::string name;  // channel <name>.contact, observable <name>.paw_force
  std::string link;  // URDF link whose geometry is the sensing surface
};

// Position servo as a torque-limited, compliant PD controller: tau = kp (q* - q) - kd qd, built
// into the ODE motor row (velocity target kp/kd (q* - q) capped at max_speed, CFM 1/kd, FMax
// max_torque) so that the damping is implicit and stable at any step size.
struct ServoParams {
  double kp = 5;    // N m / rad
  double kd = 0.1;  // N m s / rad
};

// Ground (and barrier) contact: a spring-damper per contact, converted to ODE soft ERP/CFM for the
// physics step in use, so the contact behaves the same at every step size.
struct ContactParams {
  double mu = 1;             // Coulomb friction coefficient (ODE pyramid approximation)
  double kp = 1e4;           // N/m
  double kd = 200;           // N s/m
  int max_contacts = 4;      // per geometry pair
  double threshold_n = 0.5;  // normal force above which a contact sensor reads 1
};

struct FallParams {
  double min_height_m = 0;    // root body's centre of mass below this height: fell
  double max_tilt_rad = 3.2;  // angle between the root body's z axis and the world z axis: fell
};

struct RobotModel {
  std::string name;
  std::vector<Body> bodies;  // bodies[0] is the root (trunk)
  std::vector<Geom> geoms;
  std::vector<Joint> joints;
  std::vector<Dof> dofs;  // motor/sensor order
  std::vector<ContactSensor> contact_sensors;

  double control_period_s = 0.008;   // one Episode::step
  int substeps = 2;                  // physics steps per control period
  double gravity = -9.81;            // m/s^2 along world z
  double erp = 0.2;                  // ODE global ERP (joint error reduction)
  double cfm = 1e-5;                 // ODE global CFM
  double start_clearance_m = 0.001;  // lowest geometry point above the ground at the start
  double sensor_noise = 0.01;        // Gaussian sigma in normalised units
  bool contact_sensors_enabled = true;
  ServoParams servo;
  ContactParams contact;
  FallParams fall;
  // Set: the robot is the analytic cart-pole (cart_pole.hpp), not rigid bodies in ODE. Its bodies
  // and geometries (the cart, then each pole, upright) are for viewers only; it has no joints or
  // DOFs; fall.max_tilt_rad is the angle at which a pole has failed.
  std::optional<CartPole> cart_pole;

  double total_mass() const;
  int n_dof() const { return static_cast<int>(dofs.size()); }
};

// Throws std::invalid_argument naming the first inconsistency (indices, masses, ranges, params).
void validate(const RobotModel& model);

}  // namespace yars
