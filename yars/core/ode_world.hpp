#pragma once
// RAII owner of one episode's ODE objects: world with its own stepping threading implementation
// (worlds stepping in parallel threads must not share one; see docs/robot.md), the robot's and the
// environment's collision spaces, and the contact joint group. Bodies, joints and geoms die with
// the world and the spaces.
#include <ode/ode.h>

namespace yars {

class OdeWorld {
 public:
  OdeWorld();
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  dWorldID world() const { return world_; }
  dSpaceID robot_space() const { return robot_space_; }
  dSpaceID environment_space() const { return environment_space_; }
  dJointGroupID contact_group() const { return contact_group_; }

 private:
  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID robot_space_ = nullptr;
  dSpaceID environment_space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
};

}  // namespace yars
