#pragma once
// The cart-pole family, the reference problems of neuroevolution: one or two poles hinged on a cart
// that a force pushes along a track. Wieland's equations of motion (A. Wieland, "Evolving neural
// network controllers for unstable systems", IJCNN 1991), integrated with fourth-order Runge-Kutta
// as in the code of Gomez and of Stanley's NEAT, which the published evaluation counts come from.
// Pure functions of the parameters and the state; yars::Episode runs them as a robot (cart_pole.cpp
// and cart_pole_episode.cpp), so the farm evolves pole balancers the way it evolves gaits.
#include <array>

namespace yars {

struct CartPole {
  int poles = 2;  // 1 or 2
  double cart_mass_kg = 1.0;
  std::array<double, 2> pole_mass_kg = {0.1, 0.01};
  std::array<double, 2> pole_length_m = {1.0, 0.1};  // full lengths; the equations use half of each
  double force_n = 10.0;                             // the motor command in [-1, 1] times this
  double cart_friction = 5e-4;                       // mu_c, cart on the track (Coulomb)
  double pole_friction = 2e-6;                       // mu_p, every pole's hinge (viscous)
  double track_half_m = 2.4;                         // the cart fails beyond +-this
  double start_angle_rad = 0.07;                     // the long pole's start angle (NEAT's 4 degrees)
  // What the network sees, each state value divided by its scale (NEAT's scaling of the
  // double-pole inputs): cart x, cart velocity, pole angle, pole angular velocity.
  double scale_x_m = 4.8, scale_v_m_s = 2.0, scale_angle_rad = 0.52, scale_omega_rad_s = 2.0;
  bool operator==(const CartPole&) const = default;
};

struct CartPoleState {
  double x = 0, v = 0;                   // cart position (m) and velocity (m/s)
  std::array<double, 2> angle = {0, 0};  // from upright, rad; positive leans towards +x
  std::array<double, 2> omega = {0, 0};  // rad/s
  bool operator==(const CartPoleState&) const = default;
};

// The time derivative of the state under `force` (N): (v, a, omega, alpha) packed like the state.
// `gravity` is the acceleration along world z (m/s^2, -9.8 on earth).
CartPoleState cart_pole_derivative(const CartPole& p, double gravity, const CartPoleState& s, double force);

// One fourth-order Runge-Kutta step of length dt (s).
CartPoleState cart_pole_rk4(const CartPole& p, double gravity, const CartPoleState& s, double force, double dt);

// The state a balancing run starts from: the long pole at start_angle_rad, all else at rest.
CartPoleState cart_pole_start(const CartPole& p);

// Whether the state has failed: the cart beyond the track or a pole tilted more than max_angle_rad.
bool cart_pole_failed(const CartPole& p, const CartPoleState& s, double max_angle_rad);

}  // namespace yars
