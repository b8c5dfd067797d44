// The sine trot walks forward, and its speed has converged at the default physics step: halving
// the step changes it by less than 5 %.
#include <catch2/catch.hpp>

#include <cmath>

#include "test_util.hpp"

using namespace yars;

TEST_CASE("gait: the sine trot walks forward along +x faster than 10 cm/s", "[yars][gait]") {
  const auto m = test::aibo();
  const auto r = test::run(m, {}, 1250, test::sine_script(*m), true);
  REQUIRE(r.last.status == EpisodeStatus::StepLimit);
  const double speed = test::gait_speed(m, {});
  CHECK(speed > 0.10);
  const auto& end = r.last.observables;
  CHECK(end[0] > 1.0);                                             // metres forward in 10 s
  CHECK(std::abs(end[1]) < 0.35 * end[0]);                         // mostly straight
  for (const auto& o : r.trace) REQUIRE(o.observables[2] > 0.14);  // upright all the time
  // Paws alternate: every switch opens and closes during the walk.
  for (int c = 12; c < 16; ++c) {
    int changes = 0;
    for (std::size_t k = 1; k < r.trace.size(); ++k) changes += r.trace[k].sensors[c] != r.trace[k - 1].sensors[c];
    CHECK(changes > 20);
  }
}

TEST_CASE("gait: speed within 5 % when the physics step is halved (default 4 ms -> 2 ms)",
          "[yars][gait][convergence]") {
  const auto m = test::aibo();
  REQUIRE(m->substeps == 2);
  EpisodeSpec fine;
  fine.substeps = 2 * m->substeps;
  const double v_default = test::gait_speed(m, {});
  const double v_fine = test::gait_speed(m, fine);
  INFO("default " << v_default << " m/s, half step " << v_fine << " m/s");
  REQUIRE(v_default > 0.10);
  CHECK(std::abs(v_default - v_fine) / v_fine < 0.05);
}

TEST_CASE("gait: the no-paw variant and the generic sine script run too", "[yars][gait]") {
  const auto nopaws = load_robot("aibo-nopaws");
  CHECK(test::gait_speed(nopaws, {}) > 0.10);
  const auto arm = load_robot("arm");
  CHECK_FALSE(has_aibo_layout(*arm));
  const auto c0 = sine_gait_commands(*arm, 0.5);  // 0.5 sin(2 pi 0.5 t)
  REQUIRE(c0.size() == 1);
  CHECK(c0[0] == Approx(kGenericSineAmplitude * std::sin(M_PI * 0.5)));
}
