// Same inputs and seed => bit-identical trajectories: twice in one process, in parallel threads,
// in another process (cli_test.cpp), and independent of what other episodes do meanwhile.
#include <catch2/catch.hpp>

#include <thread>

#include "test_util.hpp"

using namespace yars;

namespace {

EpisodeSpec busy_spec(std::uint64_t seed) {
  EpisodeSpec spec;
  spec.seed = seed;
  spec.randomization = {0.1, 0.1, 0.2, 0.05, 0.2, 0.05};
  return spec;
}

std::uint64_t sine_hash(std::uint64_t seed, std::uint32_t steps = 625) {
  const auto m = test::aibo();
  return test::run(m, busy_spec(seed), steps, test::sine_script(*m)).hash;
}

}  // namespace

TEST_CASE("determinism: the same episode twice in one process", "[yars][determinism]") {
  CHECK(sine_hash(5) == sine_hash(5));
  CHECK(sine_hash(5) != sine_hash(6));
}

TEST_CASE("determinism: episodes in two threads at once equal the single-thread result",
          "[yars][determinism][threads]") {
  const std::uint64_t ref_a = sine_hash(11), ref_b = sine_hash(12);
  std::uint64_t a = 0, b = 0, c = 0, d = 0;
  {
    std::jthread t1([&] {
      a = sine_hash(11);
      c = sine_hash(12);
    });
    std::jthread t2([&] {
      b = sine_hash(12);
      d = sine_hash(11);
    });
  }
  CHECK(a == ref_a);
  CHECK(b == ref_b);
  CHECK(c == ref_b);
  CHECK(d == ref_a);
}

TEST_CASE("determinism: interleaving episodes in one thread changes nothing", "[yars][determinism]") {
  const auto m = test::aibo();
  Episode e1(m, busy_spec(3)), e2(m, busy_spec(4));
  test::TrajectoryHash h1, h2;
  for (int k = 0; k < 300; ++k) {
    h1.add(e1.step(sine_gait_commands(*m, e1.observation().t)));
    h2.add(e2.step(sine_gait_commands(*m, e2.observation().t)));
  }
  // Same seeds alone, 300 steps each (test::run also hashes step 0, so compare like with like).
  Episode s1(m, busy_spec(3));
  test::TrajectoryHash r1;
  for (int k = 0; k < 300; ++k) r1.add(s1.step(sine_gait_commands(*m, s1.observation().t)));
  CHECK(h1.h == r1.h);
  CHECK(h1.h != h2.h);
}
