#include "yars/core/ode_world.hpp"

#include "yars/core/ode_thread.hpp"

namespace yars {

OdeWorld::OdeWorld() {
  ensure_ode_thread();
  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  robot_space_ = dSimpleSpaceCreate(nullptr);
  environment_space_ = dSimpleSpaceCreate(nullptr);
  contact_group_ = dJointGroupCreate(0);
}

OdeWorld::~OdeWorld() {
  dJointGroupDestroy(contact_group_);
  dSpaceDestroy(robot_space_);  // spaces destroy their geoms (cleanup mode 1)
  dSpaceDestroy(environment_space_);
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dWorldDestroy(world_);  // destroys bodies and joints
  dThreadingFreeImplementation(threading_);
}

}  // namespace yars
