// Slow sweep: randomised episodes (masses, motors, friction, start pose) never diverge, and the
// sine trot's speed, averaged over seeds, has converged at the default step (4 ms) against 2 ms
// and 1 ms.
#include <catch2/catch.hpp>

#include <cmath>

#include "../test_util.hpp"
#include "common/rng.hpp"

using namespace yars;

TEST_CASE("slow: randomised sine and random-command episodes never diverge", "[yars][slow]") {
  const auto m = test::aibo();
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    EpisodeSpec spec;
    spec.seed = seed;
    spec.randomization = {0.2, 0.2, 0.3, 0.1, 0.3, 0.1};
    if (seed % 3 == 0) spec.environment.terrain = Terrain::Barriers;
    const auto r = test::run(m, spec, 2500, test::sine_script(*m));
    INFO("seed " << seed);
    CHECK(r.last.status != EpisodeStatus::Diverged);
    isee::Rng rng(seed);
    const auto wild = test::run(m, spec, 2500, [&rng](const Observation&) {
      std::vector<double> c(12);
      for (double& v : c) v = rng.uniform(-1.0, 1.0);
      return c;
    });
    CHECK(wild.last.status != EpisodeStatus::Diverged);
  }
}

TEST_CASE("slow: gait speed converged over seeds at 4, 2 and 1 ms", "[yars][slow][convergence]") {
  const auto m = test::aibo();
  double v[3] = {0, 0, 0};
  constexpr int kSeeds = 6;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed)
    for (int k = 0; k < 3; ++k) {
      EpisodeSpec spec;
      spec.seed = seed;
      spec.randomization.start_position_m = 0.01;  // different start, same robot
      spec.randomization.start_joint_rad = 0.02;
      spec.substeps = m->substeps << k;
      v[k] += test::gait_speed(m, spec, 20.0) / kSeeds;
    }
  INFO("4 ms " << v[0] << ", 2 ms " << v[1] << ", 1 ms " << v[2] << " m/s");
  CHECK(v[0] > 0.10);
  CHECK(std::abs(v[0] - v[1]) / v[1] < 0.05);
  CHECK(std::abs(v[1] - v[2]) / v[2] < 0.05);
}
