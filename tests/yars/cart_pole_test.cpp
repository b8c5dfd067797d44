// The cart-pole robots: Wieland's equations conserve what physics says they must (momentum and
// energy without friction and force), RK4 converges at its order, and the episodes behave as a
// robot of yars does (channels, falls, settings, randomisation, determinism, viewer poses).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include "test_util.hpp"
#include "yars/core/cart_pole.hpp"
#include "yars/core/robot_description.hpp"
#include "yars/load/side_file.hpp"

namespace {

using namespace yars;

constexpr double kG = -9.8;

CartPole frictionless(int poles) {
  CartPole p;
  p.poles = poles;
  p.cart_friction = 0;
  p.pole_friction = 0;
  return p;
}

// Horizontal momentum of cart and poles (each pole a uniform rod, its centre at half its length).
double momentum(const CartPole& p, const CartPoleState& s) {
  double sum = p.cart_mass_kg * s.v;
  for (int i = 0; i < p.poles; ++i)
    sum += p.pole_mass_kg[i] * (s.v + 0.5 * p.pole_length_m[i] * s.omega[i] * std::cos(s.angle[i]));
  return sum;
}

double energy(const CartPole& p, const CartPoleState& s) {
  double e = 0.5 * p.cart_mass_kg * s.v * s.v;
  for (int i = 0; i < p.poles; ++i) {
    const double m = p.pole_mass_kg[i], l = 0.5 * p.pole_length_m[i], c = std::cos(s.angle[i]);
    const double vx = s.v + l * s.omega[i] * c, vz = -l * s.omega[i] * std::sin(s.angle[i]);
    e += 0.5 * m * (vx * vx + vz * vz) + 0.5 * (m * l * l / 3.0) * s.omega[i] * s.omega[i] - m * kG * l * c;
  }
  return e;
}

CartPoleState run(const CartPole& p, CartPoleState s, double seconds, double dt, double force = 0) {
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < n; ++k) s = cart_pole_rk4(p, kG, s, force, dt);
  return s;
}

TEST_CASE("cart-pole: upright at rest is an equilibrium", "[yars][cart_pole]") {
  for (int poles : {1, 2}) {
    const CartPole p;
    CartPoleState s;
    s.angle = {0, 0};
    const auto d = cart_pole_derivative(p, kG, s, 0.0);
    CHECK(d.v == 0.0);
    CHECK(d.omega[0] == 0.0);
    CHECK(d.omega[1] == 0.0);
    CHECK(run(p, s, 10, 0.01) == s);
    (void)poles;
  }
}

TEST_CASE("cart-pole: without friction and force, momentum and energy are conserved", "[yars][cart_pole]") {
  for (int poles : {1, 2}) {
    INFO(poles << " pole(s)");
    const CartPole p = frictionless(poles);
    CartPoleState s;
    s.angle = {0.3, -0.2};  // swinging through large angles, far from the linear regime
    s.omega = {0.5, 1.0};
    s.v = 0.2;
    const double p0 = momentum(p, s), e0 = energy(p, s);
    CartPoleState t = s;
    for (int k = 0; k < 200; ++k) {  // 2 s: the poles swing well beyond the start
      t = cart_pole_rk4(p, kG, t, 0.0, 0.01);
      REQUIRE(momentum(p, t) == Approx(p0).margin(1e-9));
      REQUIRE(energy(p, t) == Approx(e0).epsilon(1e-5));
    }
    CHECK(std::abs(t.angle[0] - s.angle[0]) > 0.5);
  }
}

TEST_CASE("cart-pole: a push changes the momentum by force x time", "[yars][cart_pole]") {
  const CartPole p = frictionless(2);
  const CartPoleState s = cart_pole_start(p);
  const CartPoleState t = run(p, s, 0.5, 0.01, 3.0);
  CHECK(momentum(p, t) - momentum(p, s) == Approx(1.5).margin(1e-9));
}

TEST_CASE("cart-pole: fourth-order Runge-Kutta converges at its order", "[yars][cart_pole]") {
  const CartPole p = frictionless(2);  // the cart's Coulomb friction is not smooth where v = 0
  const CartPoleState s0 = cart_pole_start(p);
  const auto fine = run(p, s0, 1.0, 0.0001);
  const double e1 = std::abs(run(p, s0, 1.0, 0.01).angle[1] - fine.angle[1]);
  const double e2 = std::abs(run(p, s0, 1.0, 0.005).angle[1] - fine.angle[1]);
  INFO("error at 10 ms " << e1 << ", at 5 ms " << e2);
  CHECK(e1 < 1e-4);       // the benchmark's 10 ms step is accurate
  CHECK(e1 / e2 > 10.0);  // halving the step gains at least the order 3.3 (16 = order 4 in the limit)
}

TEST_CASE("cart-pole: a leaning pole falls away and pushes the cart back", "[yars][cart_pole]") {
  CartPole p;
  p.poles = 1;
  CartPoleState s = cart_pole_start(p);
  const auto d = cart_pole_derivative(p, kG, s, 0.0);
  CHECK(d.omega[0] > 0.0);  // leans towards +x, falls further towards +x
  CHECK(d.v < 0.0);         // the hinge's reaction pushes the cart towards -x
  // The linearised rate of a rod on a free cart: omega^2 = g (M + m) / (l (4/3 M + m/3)).
  const double l = 0.5, M = 1.0, m = 0.1;
  const double rate = std::sqrt(9.8 * (M + m) / (l * (4.0 / 3.0 * M + m / 3.0)));
  const auto t = run(p, s, 0.3, 0.001);
  CHECK(t.angle[0] == Approx(0.07 * std::cosh(rate * 0.3)).epsilon(0.01));
  CHECK_FALSE(cart_pole_failed(p, s, 0.628));
  s.angle[0] = 0.7;
  CHECK(cart_pole_failed(p, s, 0.628));
  s.angle[0] = 0;
  s.x = 2.5;
  CHECK(cart_pole_failed(p, s, 0.628));
  s.x = std::nan("");
  CHECK(cart_pole_failed(p, s, 0.628));
}

// A hand-made linear controller of the single pole (a PD law on angle and position).
std::vector<double> balance_single(const RobotDescription& d, const Observation& o) {
  const auto& s = o.sensors;
  const double x = s[test::index_of(d.sensors, "cart.x")], v = s[test::index_of(d.sensors, "cart.v")];
  const double a = s[test::index_of(d.sensors, "pole1.angle")], w = s[test::index_of(d.sensors, "pole1.omega")];
  return {std::clamp(2.0 * a + 0.5 * w + 0.2 * x + 0.4 * v, -1.0, 1.0)};
}

TEST_CASE("cart-pole robots: channels, a fall, a balance", "[yars][cart_pole]") {
  const auto single = load_robot("single-pole"), dbl = load_robot("double-pole");
  const auto d1 = describe(*single), d2 = describe(*dbl);
  CHECK(d2.sensors.size() == 6);
  CHECK(d1.sensors.size() == 4);
  REQUIRE(d2.motors.size() == 1);
  CHECK(d2.motors[0].name == "cart.cmd");
  CHECK(d2.control_period_s == 0.02);
  CHECK(d2.mass_kg == Approx(1.11));
  CHECK(test::index_of(d2.observables, "balanced") == static_cast<int>(d2.observables.size()) - 1);

  SECTION("left alone, the double pole fails within seconds") {
    EpisodeSpec spec;
    spec.max_steps = 1000;
    Episode e(dbl, spec);
    CHECK(e.observation().sensors[test::index_of(d2.sensors, "pole1.angle")] == Approx(0.07 / 0.52));
    int steps = 0;
    while (!e.observation().done) {
      e.step(std::vector<double>{0.0});
      ++steps;
    }
    CHECK(e.observation().status == EpisodeStatus::Fell);
    CHECK(steps < 150);
    CHECK(e.observation().observables[test::index_of(d2.observables, "balanced")] == 0.0);
    CHECK(e.observation().observables[test::index_of(d2.observables, "fell")] == 1.0);
    CHECK_THROWS_AS(e.step(std::vector<double>{0.0}), std::logic_error);
  }
  SECTION("a PD law balances the single pole to the step limit") {
    EpisodeSpec spec;
    spec.max_steps = 5000;  // 100 s
    Episode e(single, spec);
    while (!e.observation().done) e.step(balance_single(d1, e.observation()));
    CHECK(e.observation().status == EpisodeStatus::StepLimit);
    CHECK(e.observation().step == 5000);
    CHECK(std::abs(e.observation().observables[0]) < 0.5);  // the cart stays near the centre
  }
  SECTION("bad commands and settings are refused by name") {
    Episode e(dbl, EpisodeSpec{});
    CHECK_THROWS_WITH(e.step(std::vector<double>{0.0, 0.0}), "expected 1 motor commands, got 2");
    CHECK_THROWS_WITH(e.step(std::vector<double>{std::nan("")}), "motor command 'cart.cmd' is not finite");
    EpisodeSpec barriers;
    barriers.environment.terrain = Terrain::Barriers;
    CHECK_THROWS_WITH(Episode(dbl, barriers), "the cart-pole has no terrain (barriers)");
    EpisodeSpec yaw;
    yaw.randomization.start_yaw_rad = 0.1;
    CHECK_THROWS_WITH(Episode(dbl, yaw), "the cart-pole has no start heading (randomization.start_yaw_rad)");
    EpisodeSpec height;
    height.fall_min_height_m = 0.1;
    CHECK_THROWS_AS(Episode(dbl, height), std::invalid_argument);
    EpisodeSpec speed;
    speed.scale_motor_speed = 1.2;  // a force pushes the cart: there is no servo to speed up
    CHECK_THROWS_WITH(Episode(dbl, speed),
                      "the cart-pole has no servo speed limit (scale.motor_speed: a force pushes the cart)");
  }
}

TEST_CASE("cart-pole episodes: settings and randomisation take effect, seeds repeat", "[yars][cart_pole]") {
  const auto dbl = load_robot("double-pole");
  auto trajectory = [&](const EpisodeSpec& spec) {
    Episode e(dbl, spec);
    test::TrajectoryHash h;
    h.add(e.observation());
    for (int k = 0; k < 50 && !e.observation().done; ++k) h.add(e.step(std::vector<double>{0.3}));
    return h.h;
  };
  EpisodeSpec base;
  base.seed = 7;
  CHECK(trajectory(base) == trajectory(base));
  EpisodeSpec other_seed = base;
  other_seed.seed = 8;
  CHECK(trajectory(other_seed) == trajectory(base));  // nothing random without randomisation or noise
  EpisodeSpec rnd = base;
  rnd.randomization.start_joint_rad = 0.05;
  rnd.randomization.body_mass = 0.2;
  CHECK(trajectory(rnd) != trajectory(base));
  EpisodeSpec rnd8 = rnd;
  rnd8.seed = 8;
  CHECK(trajectory(rnd8) != trajectory(rnd));
  CHECK(trajectory(rnd) == trajectory(rnd));

  // Start offsets are where the robot starts.
  EpisodeSpec start = base;
  start.randomization.start_position_m = 1.0;
  const Episode e(dbl, start);
  CHECK(e.observation().observables[0] != 0.0);
  CHECK(std::abs(e.observation().observables[0]) <= 1.0);

  // Weaker motors push less: the cart moves less far in the same time.
  const auto single = load_robot("single-pole");
  auto cart_x_after = [&](std::optional<double> strength) {
    EpisodeSpec s = base;
    s.scale_motor_strength = strength;
    Episode ep(single, s);
    for (int k = 0; k < 5; ++k) ep.step(std::vector<double>{0.2});
    return ep.observation().observables[0];
  };
  CHECK(cart_x_after(0.5) < 0.6 * cart_x_after(std::nullopt));
  CHECK(cart_x_after(0.5) > 0.0);
  // Without gravity the poles do not fall: a pole's angle changes only through the push.
  EpisodeSpec still = base;
  still.gravity_scale = 0.0;
  Episode zero_g(dbl, still);
  for (int k = 0; k < 100; ++k) zero_g.step(std::vector<double>{0.0});
  CHECK(zero_g.observation().observables[2] == Approx(0.07).margin(1e-6));

  // Sensor noise: sigma 0 leaves the readings exact, sigma > 0 perturbs them.
  EpisodeSpec noisy = base;
  noisy.sensor_noise = 0.05;
  const Episode n(dbl, noisy);
  CHECK(n.observation().sensors[2] != Approx(0.07 / 0.52).margin(1e-9));
  // More integration substeps: the same motion, integrated more finely.
  EpisodeSpec fine = base;
  fine.substeps = 8;
  CHECK(trajectory(fine) != trajectory(base));
}

TEST_CASE("cart-pole episodes: poses for viewers follow the cart and the poles", "[yars][cart_pole]") {
  const auto dbl = load_robot("double-pole");
  Episode e(dbl, EpisodeSpec{});
  const auto& m = *dbl;
  REQUIRE(m.bodies.size() == 3);
  for (int k = 0; k < 5; ++k) e.step(std::vector<double>{0.1});
  REQUIRE_FALSE(e.observation().done);
  const auto poses = e.body_poses();
  REQUIRE(poses.size() == 3);
  const double x = e.observation().observables[0];
  CHECK(poses[0].pos.x() == Approx(x));
  for (int i = 0; i < 2; ++i) {
    const double a = e.observation().observables[2 + 2 * i], half = 0.5 * m.cart_pole->pole_length_m[i];
    const Eigen::Vector3d up = poses[i + 1].quat * Eigen::Vector3d::UnitZ();  // the capsule's axis
    CHECK(up.x() == Approx(std::sin(a)));
    CHECK(up.z() == Approx(std::cos(a)));
    // The lower end of the pole stays on the cart's top, at the cart's x.
    const Eigen::Vector3d bottom = poses[i + 1].pos - half * up;
    CHECK(bottom.x() == Approx(x));
    CHECK(bottom.z() == Approx(m.bodies[0].pos.z() + 0.06));
  }
}

TEST_CASE("cart-pole side files: keys checked by name", "[yars][cart_pole]") {
  auto err = [](const std::string& yaml) {
    try {
      parse_side_file(yaml, "p.yaml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(err("cart_pole: {poles: 3}") == "p.yaml: 'cart_pole.poles' must be 1 or 2");
  CHECK(err("cart_pole: {poles: 2, pole_mass_kg: [0.1]}") ==
        "p.yaml: 'cart_pole.pole_mass_kg' must be a list of 2 number(s), one per pole");
  CHECK(err("cart_pole: {poles: 1, pole_length_m: [-1]}") == "p.yaml: 'cart_pole.pole_length_m[0]' must be > 0");
  CHECK(err("cart_pole: {speed: 1}").find("'cart_pole.speed' is not a known key") != std::string::npos);
  CHECK(err("urdf: x.urdf\ncart_pole: {poles: 1}").find("'urdf' is not a known key") != std::string::npos);
  CHECK(err("cart_pole: {sensor_scale: {x_m: 0}}") == "p.yaml: 'cart_pole.sensor_scale.x_m' must be > 0");
  const auto ok = parse_side_file("cart_pole: {poles: 1, pole_mass_kg: [0.2], pole_length_m: [0.5]}", "p.yaml");
  REQUIRE(ok.cart_pole);
  CHECK(ok.cart_pole->pole_mass_kg[0] == 0.2);
  CHECK(ok.cart_pole->pole_length_m[0] == 0.5);
}

}  // namespace
