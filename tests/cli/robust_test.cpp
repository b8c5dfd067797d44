// isee robust: the shipped gait over motor strength, the map and its heat map, and bad flags.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "tests/cli/run_binary.hpp"

using Catch::Matchers::Contains;
using clitest::run;

namespace {
const std::string kGait = std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json";
}

TEST_CASE("isee robust: weaker motors never walk the shipped gait faster, nor fall less", "[cli][robust]") {
  const auto o = run(
      "isee", "robust --net " + kGait + " --runs 3 --axes strength --axis strength=0.6,0.8,1,1.2 --map none --json");
  INFO(o.err);
  REQUIRE(o.code == 0);
  const auto j = nlohmann::json::parse(o.out);
  REQUIRE(j["axes"].size() == 1);
  CHECK(j["axes"][0]["axis"] == "strength");
  const auto& cells = j["axes"][0]["cells"];
  REQUIRE(cells.size() == 4);
  for (std::size_t k = 1; k < cells.size(); ++k) {
    INFO("strength " << cells[k - 1]["value"] << " -> " << cells[k]["value"]);
    CHECK(cells[k]["mean_cm_s"].get<double>() >= cells[k - 1]["mean_cm_s"].get<double>());
    CHECK(cells[k]["fell"].get<unsigned>() <= cells[k - 1]["fell"].get<unsigned>());
  }
  // A span that matters: at 60 % strength the gait does not walk (measured: it falls), at 120 % it does.
  CHECK(cells[0]["mean_cm_s"].get<double>() < 10);
  CHECK(cells[3]["mean_cm_s"].get<double>() > 40);
  CHECK(cells[2]["runs"] == 3);
}

TEST_CASE("isee robust: the map crosses two axes, and its heat map has a cell for each", "[cli][robust]") {
  const std::string svg = "/tmp/isee-robust-" + std::to_string(::getpid()) + ".svg";
  const auto o = run("isee", "robust --net " + kGait +
                                 " --runs 1 --axes mass --axis mass=1 --axis strength=0.8,1 --axis friction=0.6,1,1.4"
                                 " --map strength,friction --svg " +
                                 svg);
  INFO(o.err);
  REQUIRE(o.code == 0);
  CHECK_THAT(o.out, Contains("x body mass") && Contains("1 (nominal)"));
  CHECK_THAT(o.out, Contains("x motor strength down, x ground friction across"));
  const auto text = clitest::slurp(svg);
  std::size_t cells = 0;
  for (auto at = text.find("class=\"cell\""); at != std::string::npos; at = text.find("class=\"cell\"", at + 1))
    ++cells;
  CHECK(cells == 2 * 3);
  std::remove(svg.c_str());
}

TEST_CASE("isee robust: bad flags are named", "[cli][robust][errors]") {
  auto o = run("isee", "robust --net " + kGait + " --axes speed");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("--axes: unknown axis 'speed'"));
  o = run("isee", "robust --net " + kGait + " --axis strength=20");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("scale.motor_strength = 20 is outside [0, 10]"));
  o = run("isee", "robust --net " + kGait + " --map strength,strength");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("two different axes"));
  o = run("isee", "robust --net " + kGait + " --map none --svg /tmp/never.svg");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("--svg draws the map"));
  o = run("isee", "robust --net /nonexistent.json --map none --axes mass --axis mass=1");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("/nonexistent.json"));
}
