// scripts/demo-scaling: the end-to-end worker scaling of issue 16 (isee run with 1 and with 2
// workers, in interleaved pairs): each pair's two runs evaluate the same tasks, each gets a line
// with the host's steal time during its runs, and the summary gives the median and range; bad
// flags are named.
#include <catch2/catch.hpp>

#include <regex>

#include "tests/cli/run_binary.hpp"

using Catch::Matchers::Contains;

namespace {

const std::string kSource = ISEE_SOURCE_DIR;

clitest::Outcome demo_scaling(const std::string& args) {
  return clitest::run_command("/usr/bin/python3 " + kSource + "/scripts/demo-scaling --bin " + ISEE_BIN_DIR + " " +
                              args);
}

}  // namespace

TEST_CASE("demo-scaling runs interleaved pairs of 1 and 2 workers on the same tasks and summarises them",
          "[cli][scaling]") {
  const auto r = demo_scaling("--pairs 2 --generations 1 --experiment " + kSource + "/experiments/demo.yaml");
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  // Generation 0 of the demo: 35 tasks, whatever the number of workers.
  const std::regex pair(R"(pair (\d): 1 worker ([0-9.]+) s \(evolution ([0-9.]+) s\), 2 workers ([0-9.]+) s )"
                        R"(\(evolution ([0-9.]+) s\), 35 evaluations each, ratio ([0-9.]+) \(evolution ([0-9.]+)\), )"
                        R"(host steal ([0-9.]+ %|n/a) and ([0-9.]+ %|n/a))");
  int pairs = 0;
  for (std::sregex_iterator it(r.out.begin(), r.out.end(), pair), end; it != end; ++it, ++pairs) {
    const auto& m = *it;
    CHECK(std::stoi(m[1]) == pairs + 1);
    const double one = std::stod(m[2]), two = std::stod(m[4]);
    CHECK(std::stod(m[3]) <= one);  // the evolution is part of the whole command
    CHECK(std::stod(m[5]) <= two);
    CHECK(std::stod(m[6]) == Approx(one / two).epsilon(0.05));  // printed rounded to 0.1 s
    for (int k : {8, 9})                                        // a share of the CPU time, where /proc/stat tells it
      if (m[k] != "n/a") CHECK((std::stod(m[k]) >= 0.0 && std::stod(m[k]) <= 100.0));
  }
  CHECK(pairs == 2);
  CHECK_THAT(r.out, Contains("for 1 generations, 2 pair(s): ratio ") && Contains("(goal >= 1.8)"));
  // Linux tells the steal time; the summary gives it, and warns only above 5 %.
  const std::regex summary(R"(host steal: median ([0-9.]+) %, most ([0-9.]+) % of the CPU time)");
  std::smatch s;
  REQUIRE(std::regex_search(r.out, s, summary));
  CHECK(std::stod(s[1]) <= std::stod(s[2]));
  CHECK((std::stod(s[2]) > 5.0) == (r.out.find("warning: the hypervisor ran other guests") != std::string::npos));
}

TEST_CASE("demo-scaling names a bad flag, a missing experiment and a missing binary", "[cli][scaling][errors]") {
  CHECK_THAT(demo_scaling("--pairs 0").err, Contains("demo-scaling: --pairs must be at least 1"));
  CHECK_THAT(demo_scaling("--generations 0").err, Contains("demo-scaling: --generations must be at least 1"));
  CHECK_THAT(demo_scaling("--experiment /nonexistent.yaml").err,
             Contains("demo-scaling: no experiment file /nonexistent.yaml"));
  const auto r = clitest::run_command("/usr/bin/python3 " + kSource + "/scripts/demo-scaling --bin /nonexistent");
  CHECK(r.code != 0);
  CHECK_THAT(r.err, Contains("demo-scaling: no isee in /nonexistent"));
}
