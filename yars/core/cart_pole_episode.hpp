#pragma once
// One episode of a cart-pole robot (RobotModel::cart_pole), internal to yars::Episode: the state,
// the parameters after the episode's settings and randomisation, the noise stream and the last
// observation. Channels (robot_description.cpp): sensors cart.x cart.v pole<i>.angle pole<i>.omega
// (scaled, NEAT's scaling), motor cart.cmd (force = cmd * force_n), observables x vx pole<i>.q
// pole<i>.qd force t fell balanced.
#include <memory>
#include <span>
#include <vector>

#include "common/rng.hpp"
#include "yars/core/cart_pole.hpp"
#include "yars/core/episode.hpp"

namespace yars {

struct CartPoleRun {
  std::shared_ptr<const RobotModel> model;
  EpisodeSpec spec;
  CartPole plant;  // the model's, scaled and randomised for this episode
  CartPoleState state;
  double gravity = -9.8, dt = 0.01, max_angle_rad = 0.628, sensor_noise = 0, force = 0;
  int substeps = 2;
  isee::Rng noise_rng;
  Observation obs;
};

// Throws std::invalid_argument naming a setting the cart-pole has no use for (barriers, a start
// heading, contact sensors, a fall height).
std::unique_ptr<CartPoleRun> start_cart_pole(std::shared_ptr<const RobotModel> model, const EpisodeSpec& spec);
void step_cart_pole(CartPoleRun& run, std::span<const double> motor_commands);
std::vector<BodyPose> cart_pole_poses(const CartPoleRun& run);  // cart, then each pole

}  // namespace yars
