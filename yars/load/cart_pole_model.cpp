#include "yars/load/cart_pole_model.hpp"

#include <stdexcept>
#include <string>

#include "common/input_error.hpp"

namespace yars {
namespace {

Eigen::Matrix3d box_inertia(double mass, const Eigen::Vector3d& size) {
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  return Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal() * (mass / 12.0);
}

}  // namespace

RobotModel cart_pole_model(const SideFile& side) {
  RobotModel m = side.defaults;
  m.name = side.robot.value_or(side.cart_pole->poles == 1 ? "single-pole" : "double-pole");
  m.cart_pole = side.cart_pole;
  m.contact_sensors_enabled = false;
  const CartPole& p = *m.cart_pole;
  const Eigen::Vector3d cart_size(0.4, 0.25, 0.12);
  const double cart_z = 0.1;  // the cart's centre above the track
  m.bodies.push_back(
      {"cart", p.cart_mass_kg, box_inertia(p.cart_mass_kg, cart_size), {0, 0, cart_z}, Eigen::Matrix3d::Identity()});
  Geom cart;
  cart.type = GeomType::Box;
  cart.size = cart_size;
  cart.body = 0;
  cart.link = "cart";
  cart.rgba = {0.25, 0.35, 0.6, 1};
  m.geoms.push_back(cart);
  const double top = cart_z + cart_size.z() / 2;
  for (int i = 0; i < p.poles; ++i) {
    const double length = p.pole_length_m[i], radius = 0.015 - 0.005 * i;
    const std::string name = "pole" + std::to_string(i + 1);
    // Side by side on the cart, so both are seen; the physics hinges both at the same point.
    const Eigen::Vector3d centre(0, 0.06 * (i == 0 ? -1 : 1), top + length / 2);
    const double mass = p.pole_mass_kg[i];
    const double across = mass * length * length / 12.0, along = mass * radius * radius / 2;
    m.bodies.push_back(
        {name, mass, Eigen::Vector3d(across, across, along).asDiagonal(), centre, Eigen::Matrix3d::Identity()});
    Geom g;
    g.type = GeomType::Capsule;
    g.size = {radius, length, 0};
    g.body = i + 1;
    g.link = name;
    g.rgba = i == 0 ? Eigen::Vector4d(0.85, 0.45, 0.15, 1) : Eigen::Vector4d(0.2, 0.65, 0.3, 1);
    m.geoms.push_back(g);
  }
  try {
    validate(m);
  } catch (const std::invalid_argument& e) {
    throw isee::InputError(side.path.string() + ": " + e.what());
  }
  return m;
}

}  // namespace yars
