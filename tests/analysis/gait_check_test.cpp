// Gait checks on synthetic trajectories: a walk passes; shuffling without lift-off, sliding,
// crawling low and tumbling each fail the check made for them.
#include <catch2/catch.hpp>

#include <cmath>

#include "isee/analysis/gait_check.hpp"

using namespace isee::analysis;

namespace {

// A trot at 2 Hz and 0.3 m/s: each paw is down (5 N, not moving) for half a cycle and swings
// forward (0 N) for the other half; diagonal pairs alternate.
std::vector<GaitSample> walk(double seconds = 4.0) {
  std::vector<GaitSample> s;
  const double hz = 2.0, v = 0.3, dt = 0.008;
  const double phase[4] = {0.0, 0.5, 0.0, 0.5};
  std::array<double, 4> paw_x{0.1, -0.1, -0.1, 0.1};
  for (int k = 0; k * dt < seconds; ++k) {
    const double t = k * dt;
    GaitSample g{t, v * t, 0.0, 0.15, 0.02 * std::sin(12 * t), 0.03, {}};
    for (int p = 0; p < 4; ++p) {
      const bool stance = std::fmod(t * hz + phase[p], 1.0) < 0.5;
      if (!stance) paw_x[p] += 2 * v * dt;  // swing at twice the trunk speed
      g.paws.push_back(
          {stance ? 5.0 : 0.0, paw_x[p], p < 2 ? -0.06 : 0.06, stance ? 0.0 : 0.02, stance ? 0.0 : 2 * v, 0.0});
    }
    s.push_back(g);
  }
  return s;
}

}  // namespace

TEST_CASE("gait check: a trot passes every check", "[analysis][gait]") {
  const auto r = check_gait(walk(), 2.0);
  CHECK(r.ok());
  CHECK(r.cycles == 7);
  CHECK(r.trunk_speed_m_s == Approx(0.3).epsilon(0.01));
  CHECK(r.min_height_m == Approx(0.15));
  REQUIRE(r.paws.size() == 4);
  for (const auto& p : r.paws) {
    CHECK(p.liftoff_fraction == 1.0);
    CHECK(p.duty == Approx(0.5).margin(0.02));
    CHECK(p.slip_m_s == 0.0);
  }
  CHECK(r.slip_ratio == 0.0);
}

TEST_CASE("gait check: shuffling with the paws always down fails lift-off and slip", "[analysis][gait]") {
  auto s = walk();
  for (auto& g : s)
    for (auto& p : g.paws) {
      p.force = 5.0;  // never lifted
      p.x = g.x;      // dragged along with the trunk
      p.vx = 0.3;
    }
  const auto r = check_gait(s, 2.0);
  CHECK_FALSE(r.liftoff_ok);
  CHECK_FALSE(r.slip_ok);
  CHECK(r.slip_ratio == Approx(1.0).epsilon(0.01));
  CHECK(r.height_ok);
  CHECK(r.problems.size() == 2);
}

TEST_CASE("gait check: crawling low and tumbling fail height and tilt", "[analysis][gait]") {
  auto low = walk();
  for (auto& g : low) g.z = 0.08;
  const auto a = check_gait(low, 2.0);
  CHECK_FALSE(a.height_ok);
  CHECK(a.tilt_ok);
  CHECK_THAT(a.problems.at(0), Catch::Contains("0.080 m"));

  auto tumble = walk();
  tumble[100].pitch = 0.9;
  const auto b = check_gait(tumble, 2.0);
  CHECK_FALSE(b.tilt_ok);
  CHECK(b.max_abs_pitch_rad == 0.9);
  CHECK_FALSE(b.ok());
}

TEST_CASE("gait check: too short a recording or a bad frequency is an error", "[analysis][gait][errors]") {
  CHECK_THROWS_WITH(check_gait(walk(0.9), 2.0), Catch::Contains("two stride cycles"));
  CHECK_THROWS_AS(check_gait(walk(), 0.0), std::invalid_argument);
  auto uneven = walk();
  uneven[5].paws.pop_back();
  CHECK_THROWS_WITH(check_gait(uneven, 2.0), Catch::Contains("paws"));
}
