#include "yars/core/cart_pole.hpp"

#include <cmath>

namespace yars {

// Wieland's equations, one pole i with half-length l_i and mass m_i on a cart of mass M:
//   F_i  = m_i l_i w_i^2 sin(t_i) + 3/4 m_i cos(t_i) (mu_p w_i / (m_i l_i) + g sin(t_i))
//   m'_i = m_i (1 - 3/4 cos^2(t_i))
//   a    = (F - mu_c sgn(v) + sum F_i) / (M + sum m'_i)
//   al_i = -3/4 (a cos(t_i) + g sin(t_i) + mu_p w_i / (m_i l_i)) / l_i
// with g negative (along world z), so an upright pole falls away from the vertical.
CartPoleState cart_pole_derivative(const CartPole& p, double gravity, const CartPoleState& s, double force) {
  double effective_force = force - p.cart_friction * (s.v > 0 ? 1.0 : s.v < 0 ? -1.0 : 0.0);
  double effective_mass = p.cart_mass_kg;
  std::array<double, 2> hinge{};  // mu_p w / (m l) per pole
  for (int i = 0; i < p.poles; ++i) {
    const double l = 0.5 * p.pole_length_m[i], m = p.pole_mass_kg[i];
    const double c = std::cos(s.angle[i]), sn = std::sin(s.angle[i]);
    hinge[i] = p.pole_friction * s.omega[i] / (m * l);
    effective_force += m * l * s.omega[i] * s.omega[i] * sn + 0.75 * m * c * (hinge[i] + gravity * sn);
    effective_mass += m * (1.0 - 0.75 * c * c);
  }
  CartPoleState d;
  d.x = s.v;
  d.v = effective_force / effective_mass;
  for (int i = 0; i < p.poles; ++i) {
    const double l = 0.5 * p.pole_length_m[i];
    d.angle[i] = s.omega[i];
    d.omega[i] = -0.75 * (d.v * std::cos(s.angle[i]) + gravity * std::sin(s.angle[i]) + hinge[i]) / l;
  }
  return d;
}

namespace {

CartPoleState plus(const CartPoleState& s, const CartPoleState& d, double h) {
  CartPoleState out = s;
  out.x += h * d.x;
  out.v += h * d.v;
  for (int i = 0; i < 2; ++i) {
    out.angle[i] += h * d.angle[i];
    out.omega[i] += h * d.omega[i];
  }
  return out;
}

}  // namespace

CartPoleState cart_pole_rk4(const CartPole& p, double gravity, const CartPoleState& s, double force, double dt) {
  const CartPoleState k1 = cart_pole_derivative(p, gravity, s, force);
  const CartPoleState k2 = cart_pole_derivative(p, gravity, plus(s, k1, dt / 2), force);
  const CartPoleState k3 = cart_pole_derivative(p, gravity, plus(s, k2, dt / 2), force);
  const CartPoleState k4 = cart_pole_derivative(p, gravity, plus(s, k3, dt), force);
  CartPoleState out = s;
  out.x += dt / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x);
  out.v += dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
  for (int i = 0; i < p.poles; ++i) {
    out.angle[i] += dt / 6 * (k1.angle[i] + 2 * k2.angle[i] + 2 * k3.angle[i] + k4.angle[i]);
    out.omega[i] += dt / 6 * (k1.omega[i] + 2 * k2.omega[i] + 2 * k3.omega[i] + k4.omega[i]);
  }
  return out;
}

CartPoleState cart_pole_start(const CartPole& p) {
  CartPoleState s;
  s.angle[0] = p.start_angle_rad;
  return s;
}

bool cart_pole_failed(const CartPole& p, const CartPoleState& s, double max_angle_rad) {
  if (!(std::abs(s.x) <= p.track_half_m)) return true;  // also NaN
  for (int i = 0; i < p.poles; ++i)
    if (!(std::abs(s.angle[i]) <= max_angle_rad)) return true;
  return false;
}

}  // namespace yars
