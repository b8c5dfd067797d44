// Contacts between the robot and the environment (ground plane, barriers); the robot does not
// collide with itself. Every contact is a soft spring-damper (s.soft_erp/soft_cfm); contacts of
// sensing geometry (paws) get joint feedback so that sense() can read their normal force.
#include <cstdint>

#include "yars/core/episode_state.hpp"

namespace yars {
namespace {

constexpr int kMaxContactsPerPair = 64;

void on_pair(void* data, dGeomID a, dGeomID b) {
  auto& s = *static_cast<EpisodeState*>(data);
  dGeomID robot = a, env = b;
  if (dGeomGetSpace(a) != s.ode.robot_space()) std::swap(robot, env);
  const auto gi = static_cast<std::size_t>(reinterpret_cast<std::intptr_t>(dGeomGetData(robot)));
  const Geom& geom = s.model->geoms[gi];

  dContactGeom found[kMaxContactsPerPair];
  // dCollide(robot, env): normals point from env into the robot, i.e. the direction of the force
  // the environment exerts on the robot.
  const int n = dCollide(robot, env, s.model->contact.max_contacts, found, sizeof(dContactGeom));
  for (int k = 0; k < n; ++k) {
    dContact c{};
    c.geom = found[k];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = s.mu;
    c.surface.soft_erp = s.soft_erp;
    c.surface.soft_cfm = s.soft_cfm;
    dJointID joint = dJointCreateContact(s.ode.world(), s.ode.contact_group(), &c);
    dJointAttach(joint, dGeomGetBody(robot), nullptr);
    if (geom.contact_sensor >= 0 && s.contact_feedback.size() < s.contact_capacity) {
      ContactFeedback& fb = s.contact_feedback.emplace_back();
      fb.sensor = geom.contact_sensor;
      for (int d = 0; d < 3; ++d) fb.normal[d] = found[k].normal[d];
      dJointSetFeedback(joint, &fb.feedback);
    }
  }
}

}  // namespace

void collide(EpisodeState& s) {
  dJointGroupEmpty(s.ode.contact_group());
  s.contact_feedback.clear();
  dSpaceCollide2(reinterpret_cast<dGeomID>(s.ode.robot_space()), reinterpret_cast<dGeomID>(s.ode.environment_space()),
                 &s, &on_pair);
}

}  // namespace yars
