// What the robot and an observer see after a control tick: noisy normalised joint angles, paw
// switches, the root body's pose and velocity, joint states and torques, paw forces; and whether
// the episode is over.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "yars/core/episode_state.hpp"
#include "yars/core/joint_mapping.hpp"

namespace yars {
namespace {

Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

// Torque the joint applies to its child about the DOF's axis. ODE's feedback is the constraint
// force and torque acting at the child's centre of mass, so the force's moment about the anchor is
// added (M. Hancher's lever-arm correction).
double joint_torque(const EpisodeState& s, int dof) {
  const Dof& d = s.model->dofs[dof];
  const Joint& j = s.model->joints[d.joint];
  dJointID joint = s.joints[d.joint];
  const dJointFeedback& fb = s.joint_feedback[d.joint];
  dVector3 anchor, axis;
  if (j.type == JointType::Hinge) {
    dJointGetHingeAnchor(joint, anchor);
    dJointGetHingeAxis(joint, axis);
  } else {
    dJointGetUniversalAnchor(joint, anchor);
    if (d.axis == 0)
      dJointGetUniversalAxis1(joint, axis);
    else
      dJointGetUniversalAxis2(joint, axis);
  }
  const Eigen::Vector3d com = vec(dBodyGetPosition(s.bodies[j.child_body]));
  const Eigen::Vector3d moment = vec(fb.t2) + (com - vec(anchor)).cross(vec(fb.f2));
  return -moment.dot(vec(axis));  // ODE axes are the model's negated (build_world.cpp)
}

bool finite_state(const EpisodeState& s) {
  constexpr double kMaxSpeed = 100.0;     // m/s; anything faster is a numerical blow-up
  constexpr double kMaxSpin = 1000.0;     // rad/s
  constexpr double kMaxDistance = 1.0e4;  // m
  for (dBodyID b : s.bodies) {
    const auto p = vec(dBodyGetPosition(b)), v = vec(dBodyGetLinearVel(b)), w = vec(dBodyGetAngularVel(b));
    if (!p.allFinite() || !v.allFinite() || !w.allFinite()) return false;
    if (p.norm() > kMaxDistance || v.norm() > kMaxSpeed || w.norm() > kMaxSpin) return false;
  }
  return true;
}

}  // namespace

void accumulate_feedback(EpisodeState& s) {
  const double w = 1.0 / s.substeps;
  for (const ContactFeedback& c : s.contact_feedback)
    s.paw_force[c.sensor] +=
        w * (c.feedback.f1[0] * c.normal[0] + c.feedback.f1[1] * c.normal[1] + c.feedback.f1[2] * c.normal[2]);
  for (int i = 0; i < s.model->n_dof(); ++i) s.joint_torque[i] += w * joint_torque(s, i);
}

void sense(EpisodeState& s) {
  const RobotModel& m = *s.model;
  Observation& o = s.obs;
  o.t = static_cast<double>(o.step) * m.control_period_s;
  o.sensors.clear();
  o.observables.clear();

  std::vector<double>& q = s.q;
  std::vector<double>& qd = s.qd;
  read_angles(s, q);
  qd.resize(m.dofs.size());
  for (int i = 0; i < m.n_dof(); ++i) qd[i] = dof_rate(s, i);
  for (int i = 0; i < m.n_dof(); ++i) {
    double v = to_normalised(m.dofs[i], q[i]);
    // The stream advances the same way whatever sigma is; sigma 0 leaves the value untouched
    // (adding 0 * noise could flip the sign of a zero and break bit-exact comparisons).
    const double noise = s.noise_rng.normal();
    if (s.sensor_noise > 0.0) v += s.sensor_noise * noise;
    o.sensors.push_back(std::clamp(v, -1.0, 1.0));
  }
  for (std::size_t c = 0; c < m.contact_sensors.size(); ++c)
    o.sensors.push_back(s.contact_sensors && s.paw_force[c] > m.contact.threshold_n ? 1.0 : 0.0);

  dBodyID root = s.bodies[0];
  const dReal* p = dBodyGetPosition(root);
  const dReal* r = dBodyGetRotation(root);  // row-major 3x4
  const dReal* v = dBodyGetLinearVel(root);
  // Z-Y-X Euler angles of the root body (yaw about z, then pitch about y, then roll about x).
  const double roll = std::atan2(r[9], r[10]);
  const double pitch = std::asin(std::clamp(-static_cast<double>(r[8]), -1.0, 1.0));
  const double yaw = std::atan2(r[4], r[0]);
  o.observables.insert(o.observables.end(), {p[0], p[1], p[2], roll, pitch, yaw, v[0], v[1], v[2]});
  for (int i = 0; i < m.n_dof(); ++i) o.observables.insert(o.observables.end(), {q[i], qd[i], s.joint_torque[i]});
  for (double f : s.paw_force) o.observables.push_back(std::max(0.0, f));
  // Where each paw is (its sensing geometry's centre; the lowest point for a sphere) and how fast
  // the leg's material at that point moves: zero for a paw that rolls or stands, the slip speed
  // for one that slides. For gait checks, not for the network.
  const std::size_t paws_at = o.observables.size();
  for (std::size_t c = 0; c < m.contact_sensors.size(); ++c) {
    const int g = s.sensor_geom[c];
    const dReal* gp = dGeomGetPosition(s.geoms[g]);
    const double drop = m.geoms[g].type == GeomType::Sphere ? m.geoms[g].size[0] : 0.0;
    dVector3 pv;
    dBodyGetPointVel(s.bodies[m.geoms[g].body], gp[0], gp[1], gp[2] - drop, pv);
    o.observables.insert(o.observables.end(), {gp[0], gp[1], gp[2] - drop, pv[0], pv[1]});
  }
  // Slip: how fast a loaded paw slides (a paw carrying more than the paw switch's threshold),
  // 0 in the air. A fitness term on it breeds gaits that push off instead of skating.
  for (std::size_t c = 0; c < m.contact_sensors.size(); ++c) {
    const double vx = o.observables[paws_at + 5 * c + 3], vy = o.observables[paws_at + 5 * c + 4];
    o.observables.push_back(s.paw_force[c] > m.contact.threshold_n ? std::hypot(vx, vy) : 0.0);
  }
  o.observables.push_back(o.t);

  const bool diverged = !finite_state(s);
  const double tilt = std::acos(std::clamp(static_cast<double>(r[10]), -1.0, 1.0));  // body z vs world z
  const bool fell = !diverged && (p[2] < s.fall_min_height_m || tilt > s.fall_max_tilt_rad);
  o.observables.push_back(fell ? 1.0 : 0.0);

  set_status(o, diverged, fell, s.spec.max_steps);
}

}  // namespace yars
