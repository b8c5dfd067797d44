#pragma once
// Everything mutable of one episode (internal to yars/core): the ODE objects, per-episode
// parameters after randomisation, servo targets, the noise stream and the last observation. The
// stage files (build_world, actuate, collide, sense) operate on it; episode.cpp orders them.
#include <memory>
#include <vector>

#include "common/rng.hpp"
#include "yars/core/episode_spec.hpp"
#include "yars/core/ode_world.hpp"
#include "yars/core/robot_model.hpp"

namespace yars {

struct ContactFeedback {
  int sensor = -1;  // index into RobotModel::contact_sensors
  dVector3 normal = {0, 0, 0, 0};
  dJointFeedback feedback = {};
};

struct EpisodeState {
  std::shared_ptr<const RobotModel> model;
  EpisodeSpec spec;
  OdeWorld ode;
  std::vector<dBodyID> bodies;                 // per RobotModel::bodies
  std::vector<dGeomID> geoms;                  // per RobotModel::geoms
  std::vector<dJointID> joints;                // per RobotModel::joints
  std::vector<int> sensor_geom;                // per RobotModel::contact_sensors: its first sensing geometry
  std::vector<dJointFeedback> joint_feedback;  // per joint, read after every physics step

  // Contact joints of the current physics step that touch a sensing geometry. Capacity is reserved
  // once (ODE keeps pointers to the feedback structs), so it never reallocates.
  std::vector<ContactFeedback> contact_feedback;
  std::size_t contact_capacity = 0;

  // Per-episode values (robot defaults, overridden by the spec, randomised).
  int substeps = 1;
  double dt = 0.004;  // physics step, s
  double sensor_noise = 0;
  bool contact_sensors = true;
  double fall_min_height_m = 0, fall_max_tilt_rad = 0;  // Fell below / beyond these
  double mu = 1;
  double soft_erp = 0.2, soft_cfm = 1e-5;  // contact spring-damper at dt
  std::vector<double> max_torque;          // per DOF, N m
  std::vector<double> max_speed;           // per DOF, rad/s (the servo's speed limit, scaled)

  std::vector<double> target;        // per DOF, servo target angle (rad)
  std::vector<double> target_rate;   // per DOF, change of the target over the last tick / period (rad/s)
  std::vector<double> paw_force;     // per contact sensor, N, mean over the last tick's substeps
  std::vector<double> joint_torque;  // per DOF, N m, mean over the last tick's substeps
  std::vector<double> q, qd;         // per DOF, scratch: joint angles (rad) and rates (rad/s)
  isee::Rng noise_rng;
  Observation obs;
};

// Stages (one file each).
void build_world(EpisodeState& s);          // bodies, joints, geoms, environment, start pose
void actuate(EpisodeState& s);              // servo velocity targets before a physics step
void collide(EpisodeState& s);              // contact joints for the coming physics step
void accumulate_feedback(EpisodeState& s);  // paw forces and joint torques after a step
void sense(EpisodeState& s);                // fills s.obs (sensors, observables, status)

double dof_angle(const EpisodeState& s, int dof);                 // rad, sign of RobotModel::Joint::axis
void read_angles(const EpisodeState& s, std::vector<double>& q);  // all DOFs at once (rad)
double dof_rate(const EpisodeState& s, int dof);                  // rad/s

}  // namespace yars
