// The gaits shipped in examples/gaits/ are results that docs/results.md reports: they must still
// walk as reported (a change of the simulator or the network code that breaks them shows here),
// and still pass every gait check of `isee gait`.
#include <catch2/catch.hpp>

#include <regex>

#include "run_binary.hpp"

namespace {

const std::string kGaits = std::string(ISEE_SOURCE_DIR) + "/examples/gaits/";

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
  REQUIRE(std::regex_search(json, m, re));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("shipped gaits walk as docs/results.md reports and pass isee gait", "[cli][gaits]") {
  struct Expect {
    const char* file;
    double min_cm_s;  // mean of 3 nominal course runs, a margin below the reported 10-run mean
  };
  for (const Expect& e :
       {Expect{"evolved.json", 42.0}, Expect{"evolved-tuned.json", 44.0}, Expect{"evolved-small.json", 38.0},
        Expect{"cpg-trot.json", 35.0}, Expect{"frozen-cpg.json", 29.0}, Expect{"3.3.3.json", 46.0},
        Expect{"3.3.2.json", 29.0}, Expect{"3.3.1.json", 28.0}}) {
    INFO(e.file);
    const auto speed = clitest::run("isee", "speed --net " + kGaits + e.file + " --runs 3 --json");
    REQUIRE(speed.code == 0);
    CHECK(json_number(speed.out, "mean_cm_s") >= e.min_cm_s);
    CHECK(std::abs(json_number(speed.out, "drift_deg_per_m")) <= 10.0);  // straight
    const auto gait = clitest::run("isee", "gait --net " + kGaits + e.file + " --json");
    CHECK(gait.code == 0);
    CHECK(gait.out.find("\"pass\": true") != std::string::npos);
  }
}

TEST_CASE("the shipped 3.3.3 gait walks at least 30 cm/s over 20 s episodes (issue 13)", "[cli][gaits]") {
  // From 5 s to 20 s of each episode, on a course longer than it walks: the speed over 15 s.
  const auto speed = clitest::run(
      "isee", "speed --net " + kGaits + "3.3.3.json --runs 3 --flying-start-s 5 --max-s 15 --distance 100 --json");
  REQUIRE(speed.code == 0);
  CHECK(json_number(speed.out, "mean_cm_s") >= 30.0);
  CHECK(json_number(speed.out, "min_cm_s") >= 30.0);
}

TEST_CASE("the shipped 3.3.4 attempt creeps and fails isee gait, as docs/results.md reports", "[cli][gaits]") {
  // Experiment 3.3.4 has no gait yet; its best attempt ships under its name (issue 13), and the
  // report says it fails: if a change made it a gait, the report would be wrong.
  const auto speed = clitest::run("isee", "speed --net " + kGaits + "3.3.4.json --runs 3 --json");
  REQUIRE(speed.code == 0);
  CHECK(json_number(speed.out, "mean_cm_s") >= 7.0);
  CHECK(json_number(speed.out, "mean_cm_s") <= 12.0);
  const auto gait = clitest::run("isee", "gait --net " + kGaits + "3.3.4.json --json");
  CHECK(gait.out.find("\"pass\": false") != std::string::npos);
}
