// The episode flags of isee speed, sweep, gait and replay accept exactly what the simulator
// accepts: their values are judged by the one settings validation, with its message.
#include <catch2/catch.hpp>

#include "tests/cli/run_binary.hpp"

using clitest::run;

namespace {
const std::string kGait = std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json";
}

TEST_CASE("episode flags are judged by the settings validation, naming the setting", "[cli][course][errors]") {
  auto o = run("isee", "speed --net " + kGait + " --runs 1 --mass 0.95");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Catch::Contains("randomization.body_mass = 0.95 is outside [0, 0.9]"));
  o = run("isee", "gait --net " + kGait + " --runs 1 --friction 2");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Catch::Contains("randomization.ground_friction = 2 is outside [0, 0.9]"));
  o = run("isee", "speed --net " + kGait + " --runs 1 --noise x");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Catch::Contains("'x' is not a number"));
  o = run("isee", "speed --net " + kGait + " --runs 1 --substeps 0");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Catch::Contains("substeps"));
}

TEST_CASE("isee speed --friction randomises the ground friction per run", "[cli][course]") {
  const auto plain = run("isee", "speed --net " + kGait + " --runs 2 --json");
  const auto rough = run("isee", "speed --net " + kGait + " --runs 2 --friction 0.3 --json");
  REQUIRE(plain.code == 0);
  REQUIRE(rough.code == 0);
  CHECK(plain.out != rough.out);  // same seeds, other friction draws: other runs
  CHECK_THAT(rough.out, Catch::Contains("\"mean_cm_s\""));
}
