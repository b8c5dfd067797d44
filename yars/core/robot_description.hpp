#pragma once
// What a client needs to know about a robot: its channels, in the order of the value vectors of
// yars::Observation and Episode::step (the handshake of the sim protocol and `yars describe`).
#include <string>
#include <vector>

#include "yars/core/robot_model.hpp"

namespace yars {

struct ChannelInfo {
  std::string name;
  double min = -1, max = 1;
  std::string unit;  // "1" (normalised), "m", "rad", "rad/s", "N", "N m", "m/s", "s"
};

struct MotorChannelInfo : ChannelInfo {
  double min_rad = 0, max_rad = 0;  // joint angle at command -1 and +1
};

struct RobotDescription {
  std::string robot;
  double mass_kg = 0;
  double control_period_s = 0.008;
  std::vector<ChannelInfo> sensors;      // <dof>.angle per motor, then <sensor>.contact
  std::vector<MotorChannelInfo> motors;  // <dof>.cmd
  std::vector<ChannelInfo> observables;  // x y z roll pitch yaw vx vy vz, <dof>.q/.qd/.torque,
                                         // <sensor>.paw_force, t, fell
};

RobotDescription describe(const RobotModel& model);

// Index of the first per-DOF observable (<dof>.q); the layout is fixed, see describe().
inline constexpr int kObservablePoseCount = 9;

}  // namespace yars
