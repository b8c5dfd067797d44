// Servos: compliant, torque-limited PD position control inside ODE's motor row. With the row's CFM
// at 1/kd and velocity target v* = qd*_ff + (kp/kd) (q* - q), the motor force is kd (v* - qd') =
// kp (q* - q) + kd (qd*_ff - qd') with qd' the joint rate after the step: the damping is implicit,
// so the servo is stable at any step and behaves (nearly) the same when the step is halved, unlike
// a rigid velocity servo. qd*_ff is the command's own rate (change of target over the last control
// period), so the damping resists deviations from the commanded motion, not the motion itself (a
// PD on the error, as the Aibo's on-board PID). v* is capped at the motor's maximum speed, the
// force at its maximum torque.
#include <algorithm>

#include "yars/core/episode_state.hpp"

namespace yars {

double dof_angle(const EpisodeState& s, int dof) {
  const Dof& d = s.model->dofs[dof];
  const Joint& j = s.model->joints[d.joint];
  dJointID joint = s.joints[d.joint];
  if (j.type == JointType::Hinge) return dJointGetHingeAngle(joint);
  return d.axis == 0 ? dJointGetUniversalAngle1(joint) : dJointGetUniversalAngle2(joint);
}

double dof_rate(const EpisodeState& s, int dof) {
  const Dof& d = s.model->dofs[dof];
  const Joint& j = s.model->joints[d.joint];
  dJointID joint = s.joints[d.joint];
  if (j.type == JointType::Hinge) return dJointGetHingeAngleRate(joint);
  return d.axis == 0 ? dJointGetUniversalAngle1Rate(joint) : dJointGetUniversalAngle2Rate(joint);
}

void read_angles(const EpisodeState& s, std::vector<double>& q) {
  const RobotModel& m = *s.model;
  q.resize(m.dofs.size());
  for (std::size_t ji = 0; ji < m.joints.size(); ++ji) {
    const Joint& j = m.joints[ji];
    if (j.type == JointType::Hinge) {
      q[j.dof[0]] = dJointGetHingeAngle(s.joints[ji]);
    } else {  // both angles from one relative-rotation computation
      dReal a1 = 0, a2 = 0;
      dJointGetUniversalAngles(s.joints[ji], &a1, &a2);
      q[j.dof[0]] = a1;
      q[j.dof[1]] = a2;
    }
  }
}

void actuate(EpisodeState& s) {
  const RobotModel& m = *s.model;
  const double gain = m.servo.kp / m.servo.kd;  // 1/s
  read_angles(s, s.q);
  for (int i = 0; i < m.n_dof(); ++i) {
    const Dof& d = m.dofs[i];
    const double v = std::clamp(s.target_rate[i] + gain * (s.target[i] - s.q[i]), -s.max_speed[i], s.max_speed[i]);
    const int group = d.axis == 0 ? 0 : dParamGroup2;
    dJointID joint = s.joints[d.joint];
    if (m.joints[d.joint].type == JointType::Hinge) {
      dJointSetHingeParam(joint, dParamVel, v);
      dJointSetHingeParam(joint, dParamFMax, s.max_torque[i]);
    } else {
      dJointSetUniversalParam(joint, dParamVel + group, v);
      dJointSetUniversalParam(joint, dParamFMax + group, s.max_torque[i]);
    }
  }
}

}  // namespace yars
