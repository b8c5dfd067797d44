#include "raw_ode_loop.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "yars/core/joint_mapping.hpp"
#include "yars/core/ode_thread.hpp"
#include "yars/core/sine_gait.hpp"

namespace yars::bench {
namespace {

void set_rotation(dBodyID b, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0;
  }
  dBodySetRotation(b, m);
}

struct Raw {
  dWorldID world;
  dSpaceID space;
  dGeomID ground;
  dJointGroupID contacts;
  std::vector<dBodyID> bodies;
  std::vector<dGeomID> geoms;
  std::vector<dJointID> joints;
  double soft_erp, soft_cfm, mu;
  int max_contacts;
};

}  // namespace

double run_raw_ode(const RobotModel& m, std::uint32_t ticks, int substeps) {
  ensure_ode_thread();
  const double dt = m.control_period_s / substeps;
  Raw r;
  r.world = dWorldCreate();
  dThreadingImplementationID threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(r.world, dThreadingImplementationGetFunctions(threading), threading);
  dWorldSetGravity(r.world, 0, 0, m.gravity);
  dWorldSetERP(r.world, m.erp);
  dWorldSetCFM(r.world, m.cfm);
  r.space = dSimpleSpaceCreate(nullptr);
  r.ground = dCreatePlane(nullptr, 0, 0, 1, 0);
  r.contacts = dJointGroupCreate(0);
  r.soft_erp = dt * m.contact.kp / (dt * m.contact.kp + m.contact.kd);
  r.soft_cfm = 1.0 / (dt * m.contact.kp + m.contact.kd);
  r.mu = m.contact.mu;
  r.max_contacts = m.contact.max_contacts;

  // Same start height as yars: lowest point 1 mm (start clearance) above the ground.
  double lift = 0.0;
  for (const Body& b : m.bodies) {
    dBodyID body = dBodyCreate(r.world);
    dMass mass;
    dMassSetParameters(&mass, b.mass, 0, 0, 0, b.inertia(0, 0), b.inertia(1, 1), b.inertia(2, 2), b.inertia(0, 1),
                       b.inertia(0, 2), b.inertia(1, 2));
    dBodySetMass(body, &mass);
    dBodySetPosition(body, b.pos.x(), b.pos.y(), b.pos.z());
    set_rotation(body, b.rot);
    r.bodies.push_back(body);
  }
  for (const Geom& g : m.geoms) {
    dGeomID geom = g.type == GeomType::Box       ? dCreateBox(r.space, g.size.x(), g.size.y(), g.size.z())
                   : g.type == GeomType::Sphere  ? dCreateSphere(r.space, g.size.x())
                   : g.type == GeomType::Capsule ? dCreateCapsule(r.space, g.size.x(), g.size.y())
                                                 : dCreateCylinder(r.space, g.size.x(), g.size.y());
    dGeomSetBody(geom, r.bodies[g.body]);
    dGeomSetOffsetPosition(geom, g.pos.x(), g.pos.y(), g.pos.z());
    dMatrix3 rot;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) rot[i * 4 + j] = g.rot(i, j);
      rot[i * 4 + 3] = 0;
    }
    dGeomSetOffsetRotation(geom, rot);
    dReal aabb[6];
    dGeomGetAABB(geom, aabb);
    lift = std::max(lift, m.start_clearance_m - aabb[4]);
    r.geoms.push_back(geom);
  }
  for (const Joint& j : m.joints) {
    const Eigen::Vector3d a0 = -j.axis[0], a1 = -j.axis[1];
    dJointID joint;
    if (j.type == JointType::Hinge) {
      joint = dJointCreateHinge(r.world, nullptr);
      dJointAttach(joint, r.bodies[j.parent_body], r.bodies[j.child_body]);
      dJointSetHingeAnchor(joint, j.anchor.x(), j.anchor.y(), j.anchor.z());
      dJointSetHingeAxis(joint, a0.x(), a0.y(), a0.z());
    } else {
      joint = dJointCreateUniversal(r.world, nullptr);
      dJointAttach(joint, r.bodies[j.parent_body], r.bodies[j.child_body]);
      dJointSetUniversalAnchor(joint, j.anchor.x(), j.anchor.y(), j.anchor.z());
      dJointSetUniversalAxis2(joint, 0, 0, 1);  // out of the way of axis 1 (Aibo: lateral)
      dJointSetUniversalAxis1(joint, a0.x(), a0.y(), a0.z());
      dJointSetUniversalAxis2(joint, a1.x(), a1.y(), a1.z());
    }
    const int n_axis = j.type == JointType::Universal ? 2 : 1;
    for (int a = 0; a < n_axis; ++a) {
      const Dof& d = m.dofs[j.dof[a]];
      const int g = a == 0 ? 0 : dParamGroup2;
      auto set = [&](int p, double v) {
        if (j.type == JointType::Hinge)
          dJointSetHingeParam(joint, p + g, v);
        else
          dJointSetUniversalParam(joint, p + g, v);
      };
      set(dParamHiStop, d.stop_upper);
      set(dParamLoStop, d.stop_lower);
      set(dParamCFM, 1.0 / m.servo.kd);
      set(dParamFMax, d.max_torque);
    }
    r.joints.push_back(joint);
  }
  for (dBodyID b : r.bodies) {
    const dReal* p = dBodyGetPosition(b);
    dBodySetPosition(b, p[0], p[1], p[2] + lift);
  }

  std::vector<double> target(m.dofs.size(), 0.0), rate(m.dofs.size(), 0.0), q(m.dofs.size(), 0.0);
  const double gain = m.servo.kp / m.servo.kd;
  dContactGeom found[64];
  for (std::uint32_t tick = 0; tick < ticks; ++tick) {
    const auto cmd = sine_gait_commands(m, tick * m.control_period_s);
    for (int i = 0; i < m.n_dof(); ++i) {
      const double t = to_angle(m.dofs[i], cmd[i]);
      rate[i] = (t - target[i]) / m.control_period_s;
      target[i] = t;
    }
    for (int s = 0; s < substeps; ++s) {
      for (std::size_t ji = 0; ji < m.joints.size(); ++ji) {
        const Joint& j = m.joints[ji];
        if (j.type == JointType::Hinge) {
          q[j.dof[0]] = dJointGetHingeAngle(r.joints[ji]);
        } else {
          dReal a1 = 0, a2 = 0;
          dJointGetUniversalAngles(r.joints[ji], &a1, &a2);
          q[j.dof[0]] = a1;
          q[j.dof[1]] = a2;
        }
      }
      for (int i = 0; i < m.n_dof(); ++i) {
        const Dof& d = m.dofs[i];
        dJointID joint = r.joints[d.joint];
        const bool hinge = m.joints[d.joint].type == JointType::Hinge;
        const double v = std::clamp(rate[i] + gain * (target[i] - q[i]), -d.max_speed, d.max_speed);
        if (hinge)
          dJointSetHingeParam(joint, dParamVel, v);
        else
          dJointSetUniversalParam(joint, dParamVel + (d.axis == 0 ? 0 : dParamGroup2), v);
      }
      dJointGroupEmpty(r.contacts);
      for (dGeomID g : r.geoms) {
        const int n = dCollide(g, r.ground, r.max_contacts, found, sizeof(dContactGeom));
        for (int k = 0; k < n; ++k) {
          dContact c{};
          c.geom = found[k];
          c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
          c.surface.mu = r.mu;
          c.surface.soft_erp = r.soft_erp;
          c.surface.soft_cfm = r.soft_cfm;
          dJointAttach(dJointCreateContact(r.world, r.contacts, &c), dGeomGetBody(g), nullptr);
        }
      }
      dWorldStep(r.world, dt);
    }
  }
  const double x = dBodyGetPosition(r.bodies[0])[0];
  dJointGroupDestroy(r.contacts);
  dGeomDestroy(r.ground);
  dSpaceDestroy(r.space);
  dWorldSetStepThreadingImplementation(r.world, nullptr, nullptr);
  dWorldDestroy(r.world);
  dThreadingFreeImplementation(threading);
  return x;
}

}  // namespace yars::bench
