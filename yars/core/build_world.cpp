// Builds an episode's ODE world from the model: bodies at the zero configuration, joints (which
// take that configuration as angle 0), geometry, environment, then the randomised start pose.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "yars/core/episode_state.hpp"

namespace yars {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void to_ode(const Matrix3d& r, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[i * 4 + j] = r(i, j);
    out[i * 4 + 3] = 0;
  }
}

// Draws uniformly in [1-r, 1+r]; always consumes one number so streams stay aligned.
double scale(isee::Rng& rng, double r) { return rng.uniform(1.0 - r, 1.0 + r); }
double offset(isee::Rng& rng, double r) { return rng.uniform(-r, r); }

void create_bodies(EpisodeState& s, isee::Rng& rng) {
  const RobotModel& m = *s.model;
  for (const Body& b : m.bodies) {
    dBodyID body = dBodyCreate(s.ode.world());
    const double k = s.spec.scale_body_mass.value_or(1.0) * scale(rng, s.spec.randomization.body_mass);
    dMass mass;
    dMassSetParameters(&mass, b.mass * k, 0, 0, 0, b.inertia(0, 0) * k, b.inertia(1, 1) * k, b.inertia(2, 2) * k,
                       b.inertia(0, 1) * k, b.inertia(0, 2) * k, b.inertia(1, 2) * k);
    dBodySetMass(body, &mass);
    dBodySetPosition(body, b.pos.x(), b.pos.y(), b.pos.z());
    dMatrix3 r;
    to_ode(b.rot, r);
    dBodySetRotation(body, r);
    s.bodies.push_back(body);
  }
}

void create_geoms(EpisodeState& s) {
  const RobotModel& m = *s.model;
  for (std::size_t i = 0; i < m.geoms.size(); ++i) {
    const Geom& g = m.geoms[i];
    dGeomID geom = nullptr;
    switch (g.type) {
      case GeomType::Box: geom = dCreateBox(s.ode.robot_space(), g.size.x(), g.size.y(), g.size.z()); break;
      case GeomType::Sphere: geom = dCreateSphere(s.ode.robot_space(), g.size.x()); break;
      case GeomType::Capsule: geom = dCreateCapsule(s.ode.robot_space(), g.size.x(), g.size.y()); break;
      case GeomType::Cylinder: geom = dCreateCylinder(s.ode.robot_space(), g.size.x(), g.size.y()); break;
    }
    dGeomSetBody(geom, s.bodies[g.body]);
    dGeomSetOffsetPosition(geom, g.pos.x(), g.pos.y(), g.pos.z());
    dMatrix3 r;
    to_ode(g.rot, r);
    dGeomSetOffsetRotation(geom, r);
    dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    s.geoms.push_back(geom);
  }
}

// ODE measures hinge angles with the opposite sign of RobotModel's convention (child rotating
// positively about the axis), so every axis is handed to ODE negated.
void create_joints(EpisodeState& s) {
  const RobotModel& m = *s.model;
  const double motor_cfm = 1.0 / m.servo.kd;  // motor row compliance: force = kd (v* - qd)
  s.joint_feedback.resize(m.joints.size());
  for (std::size_t i = 0; i < m.joints.size(); ++i) {
    const Joint& j = m.joints[i];
    const Vector3d& p = j.anchor;
    const Vector3d a0 = -j.axis[0];
    const Vector3d a1 = -j.axis[1];
    dJointID joint = nullptr;
    if (j.type == JointType::Hinge) {
      joint = dJointCreateHinge(s.ode.world(), nullptr);
      dJointAttach(joint, s.bodies[j.parent_body], s.bodies[j.child_body]);
      dJointSetHingeAnchor(joint, p.x(), p.y(), p.z());
      dJointSetHingeAxis(joint, a0.x(), a0.y(), a0.z());
    } else {
      joint = dJointCreateUniversal(s.ode.world(), nullptr);
      dJointAttach(joint, s.bodies[j.parent_body], s.bodies[j.child_body]);
      dJointSetUniversalAnchor(joint, p.x(), p.y(), p.z());
      // Each axis setter recomputes the joint's reference rotation from both axes, which needs
      // them non-parallel at every call: move the default axis 2 out of the way first if needed.
      dVector3 cur1, cur2;
      dJointGetUniversalAxis1(joint, cur1);
      dJointGetUniversalAxis2(joint, cur2);
      if (std::abs(a0.dot(Vector3d(cur2[0], cur2[1], cur2[2]))) > 0.5) {
        const Vector3d away = Vector3d(cur1[0], cur1[1], cur1[2]).cross(a0).normalized();
        dJointSetUniversalAxis2(joint, away.x(), away.y(), away.z());
      }
      dJointSetUniversalAxis1(joint, a0.x(), a0.y(), a0.z());
      dJointSetUniversalAxis2(joint, a1.x(), a1.y(), a1.z());
    }
    const int n_axis = j.type == JointType::Universal ? 2 : 1;
    for (int a = 0; a < n_axis; ++a) {
      const Dof& d = m.dofs[j.dof[a]];
      const int group = a == 0 ? 0 : dParamGroup2;
      const auto set = [&](int param, double v) {
        if (j.type == JointType::Hinge)
          dJointSetHingeParam(joint, param + group, v);
        else
          dJointSetUniversalParam(joint, param + group, v);
      };
      if (d.has_stops) {
        // Lo before Hi would be refused if Lo > current Hi (ODE keeps lo <= hi); set Hi first.
        set(dParamHiStop, d.stop_upper);
        set(dParamLoStop, d.stop_lower);
      }
      set(dParamCFM, motor_cfm);
      set(dParamFMax, 0.0);
      set(dParamVel, 0.0);
    }
    dJointSetFeedback(joint, &s.joint_feedback[i]);
    s.joints.push_back(joint);
  }
}

}  // namespace

std::vector<StaticBox> barrier_boxes(const EnvironmentSpec& environment) {
  std::vector<StaticBox> out;
  if (environment.terrain != Terrain::Barriers) return out;
  const BarrierSpec& b = environment.barriers;
  constexpr double kBarrierWidth = 2.0;  // m, across the path
  for (int i = 0; i < b.count; ++i)
    out.push_back({{b.first_x_m + i * b.spacing_m + 0.5 * b.depth_m, 0, 0.5 * b.height_m},
                   {b.depth_m, kBarrierWidth, b.height_m}});
  return out;
}

namespace {

void create_environment(EpisodeState& s) {
  dCreatePlane(s.ode.environment_space(), 0, 0, 1, 0);
  for (const StaticBox& b : barrier_boxes(s.spec.environment)) {
    dGeomID box = dCreateBox(s.ode.environment_space(), b.size[0], b.size[1], b.size[2]);
    dGeomSetPosition(box, b.center[0], b.center[1], b.center[2]);
  }
}

// Rigid pose of every body, kept in Eigen while the start configuration is composed.
struct Pose {
  Matrix3d rot;
  Vector3d pos;
};

void rotate_subtree(std::vector<Pose>& pose, const std::vector<int>& subtree, const Vector3d& pivot,
                    const Vector3d& axis, double angle) {
  const Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  for (int b : subtree) {
    pose[b].pos = pivot + r * (pose[b].pos - pivot);
    pose[b].rot = r * pose[b].rot;
  }
}

// Bodies of the subtree hanging from each joint's child (the model is a tree; joints are ordered
// parent before child).
std::vector<std::vector<int>> joint_subtrees(const RobotModel& m) {
  std::vector<int> parent_of(m.bodies.size(), -1);
  for (const Joint& j : m.joints) parent_of[j.child_body] = j.parent_body;
  std::vector<std::vector<int>> subtrees;
  for (const Joint& j : m.joints) {
    std::vector<int> members;
    for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b)
      for (int a = b; a >= 0; a = parent_of[a])
        if (a == j.child_body) {
          members.push_back(b);
          break;
        }
    subtrees.push_back(members);
  }
  return subtrees;
}

void place_start_pose(EpisodeState& s, isee::Rng& rng) {
  const RobotModel& m = *s.model;
  const Randomization& r = s.spec.randomization;
  std::vector<Pose> pose;
  for (const Body& b : m.bodies) pose.push_back({b.rot, b.pos});

  const double dx = offset(rng, r.start_position_m);
  const double dy = offset(rng, r.start_position_m);
  const double yaw = offset(rng, r.start_yaw_rad);
  std::vector<double> start_angle(m.dofs.size());
  for (std::size_t i = 0; i < m.dofs.size(); ++i)
    start_angle[i] = std::clamp(offset(rng, r.start_joint_rad), m.dofs[i].lower, m.dofs[i].upper);

  const auto subtrees = joint_subtrees(m);
  for (std::size_t ji = 0; ji < m.joints.size(); ++ji) {
    const Joint& j = m.joints[ji];
    const Body& parent = m.bodies[j.parent_body];
    const Body& child = m.bodies[j.child_body];
    const Matrix3d parent_delta = pose[j.parent_body].rot * parent.rot.transpose();
    const Vector3d pivot = pose[j.parent_body].pos + parent_delta * (j.anchor - parent.pos);
    rotate_subtree(pose, subtrees[ji], pivot, parent_delta * j.axis[0], start_angle[j.dof[0]]);
    if (j.type == JointType::Universal) {
      const Matrix3d child_delta = pose[j.child_body].rot * child.rot.transpose();
      rotate_subtree(pose, subtrees[ji], pivot, child_delta * j.axis[1], start_angle[j.dof[1]]);
    }
  }
  std::vector<int> all(m.bodies.size());
  for (std::size_t b = 0; b < all.size(); ++b) all[b] = static_cast<int>(b);
  rotate_subtree(pose, all, pose[0].pos, Vector3d::UnitZ(), yaw);
  for (Pose& p : pose) p.pos += Vector3d(dx, dy, 0);

  for (std::size_t b = 0; b < pose.size(); ++b) {
    dMatrix3 rot;
    to_ode(pose[b].rot, rot);
    dBodySetRotation(s.bodies[b], rot);
    dBodySetPosition(s.bodies[b], pose[b].pos.x(), pose[b].pos.y(), pose[b].pos.z());
  }
  // Lift the robot so that its lowest point is start_clearance_m above the ground.
  double min_z = std::numeric_limits<double>::infinity();
  for (dGeomID g : s.geoms) {
    dReal aabb[6];
    dGeomGetAABB(g, aabb);
    min_z = std::min(min_z, static_cast<double>(aabb[4]));
  }
  const double lift = m.geoms.empty() ? 0.0 : m.start_clearance_m - min_z;
  for (dBodyID b : s.bodies) {
    const dReal* p = dBodyGetPosition(b);
    dBodySetPosition(b, p[0], p[1], p[2] + lift);
  }
}

// Contact joints can only come from pairs of a robot geometry with an environment geometry; this
// bounds how many can touch a sensing geometry in one step.
std::size_t contact_capacity(const EpisodeState& s) {
  std::size_t sensing = 0;
  for (const Geom& g : s.model->geoms) sensing += g.contact_sensor >= 0 ? 1 : 0;
  const std::size_t env = 1 + (s.spec.environment.terrain == Terrain::Barriers ? s.spec.environment.barriers.count : 0);
  return sensing * env * static_cast<std::size_t>(s.model->contact.max_contacts);
}

}  // namespace

void build_world(EpisodeState& s) {
  const RobotModel& m = *s.model;
  dWorldSetGravity(s.ode.world(), 0, 0, m.gravity * s.spec.gravity_scale.value_or(1.0));
  dWorldSetERP(s.ode.world(), m.erp);
  dWorldSetCFM(s.ode.world(), m.cfm);
  dWorldSetContactSurfaceLayer(s.ode.world(), 0.0);

  // One stream for all per-episode randomisation; the order of draws is fixed: body masses, motor
  // strengths, friction, start x, y, yaw, joint angles.
  isee::Rng rng(isee::derive_seed(s.spec.seed, {static_cast<std::uint64_t>(isee::Stream::Randomize)}));
  create_bodies(s, rng);
  s.max_torque.resize(m.dofs.size());
  for (std::size_t i = 0; i < m.dofs.size(); ++i)
    s.max_torque[i] = m.dofs[i].max_torque * s.spec.scale_motor_strength.value_or(1.0) *
                      scale(rng, s.spec.randomization.motor_strength);
  // Not randomised, so no draw: the stream's order (and every earlier run) stays as it was.
  s.max_speed.resize(m.dofs.size());
  for (std::size_t i = 0; i < m.dofs.size(); ++i)
    s.max_speed[i] = m.dofs[i].max_speed * s.spec.scale_motor_speed.value_or(1.0);
  s.mu = m.contact.mu * s.spec.scale_ground_friction.value_or(1.0) * scale(rng, s.spec.randomization.ground_friction);
  create_geoms(s);
  s.sensor_geom.assign(m.contact_sensors.size(), -1);
  for (std::size_t g = m.geoms.size(); g-- > 0;)
    if (m.geoms[g].contact_sensor >= 0) s.sensor_geom[m.geoms[g].contact_sensor] = static_cast<int>(g);
  create_joints(s);
  create_environment(s);
  place_start_pose(s, rng);

  // Contact spring-damper -> soft ERP/CFM for this step (ODE manual, "ERP and CFM").
  const double k = m.contact.kp, c = m.contact.kd;
  s.soft_erp = s.dt * k / (s.dt * k + c);
  s.soft_cfm = 1.0 / (s.dt * k + c);
  s.contact_capacity = contact_capacity(s);
  s.contact_feedback.reserve(s.contact_capacity);
}

}  // namespace yars
