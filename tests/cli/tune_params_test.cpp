// scripts/tune-params: every weight and bias of a controller's copied modules becomes one isee
// tune parameter set together with its copies (equal values at the same place), and isee tune
// takes the list; a module without a copy, or a network that is not assembled, is named.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "tests/cli/run_binary.hpp"

using Catch::Matchers::Contains;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kSource = ISEE_SOURCE_DIR;
const std::string kGait = kSource + "/examples/gaits/3.3.3.json";

clitest::Outcome tune_params(const std::string& args) {
  return clitest::run_command("/usr/bin/python3 " + kSource + "/scripts/tune-params " + args);
}

}  // namespace

TEST_CASE("tune-params sets each parameter of a leg genome together with its copy, and isee tune takes them",
          "[cli][tune]") {
  const auto r = tune_params(kGait);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Contains("95 parameters over 2 group(s) of copies: rf+lf; rh+lh"));
  // The gait's values, to check that every group joins equal parameters of different modules.
  const auto net = json::parse(clitest::slurp(kGait));
  std::map<int, std::string> module;
  std::map<int, double> bias;
  std::map<std::pair<int, int>, double> weight;
  for (const auto& n : net["neurons"]) {
    module[n["id"]] = n["module"];
    bias[n["id"]] = n["bias"];
  }
  for (const auto& s : net["synapses"]) weight[{s["source"], s["target"]}] = s["weight"];
  const std::regex param(R"(--param (\S+)=(\S+):(\S+))"), part(R"((w):(\d+):(\d+)|(b):(\d+))");
  std::size_t params = 0, weights = 0;
  std::set<std::string> seen;
  for (std::sregex_iterator p(r.out.begin(), r.out.end(), param), end; p != end; ++p, ++params) {
    const std::string group = (*p)[1];
    CHECK(seen.insert(group).second);  // no parameter twice
    std::vector<double> values;
    std::set<std::string> modules;
    for (std::sregex_iterator q(group.begin(), group.end(), part); q != end; ++q) {
      const auto& m = *q;
      if (m[1] == "w") {
        const int s = std::stoi(m[2]), t = std::stoi(m[3]);
        REQUIRE(weight.count({s, t}) == 1);
        values.push_back(weight[{s, t}]);
        modules.insert(module[t]);
        ++weights;
      } else {
        const int id = std::stoi(m[5]);
        values.push_back(bias[id]);
        modules.insert(module[id]);
      }
    }
    REQUIRE(values.size() == 2);
    CHECK(modules.size() == 2);
    CHECK(values[0] == values[1]);
    // Bounds: the value +- 0.5 (the default --half), as printed with 6 significant digits.
    CHECK(std::stod((*p)[2]) == Approx(values[0] - 0.5).margin(1e-5));
    CHECK(std::stod((*p)[3]) == Approx(values[0] + 0.5).margin(1e-5));
  }
  CHECK(params == 95);
  CHECK(weights == 2 * (95 - 20));  // 20 biases: 10 hidden and output neurons per leg genome
  // isee tune reads the whole list (two candidates, one run each).
  const fs::path dir = fs::temp_directory_path() / ("isee-tune-params-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto t = clitest::run("isee", "tune --net " + kGait + " " + r.out.substr(0, r.out.find('\n')) +
                                          " --budget 2 --runs 1 --final-runs 1 --population 5 --run-dir " +
                                          (dir / "run").string() + " --out " + (dir / "tuned.json").string());
  INFO(t.out << t.err);
  CHECK(t.code == 0);
  CHECK(fs::exists(dir / "tuned.json"));
  fs::remove_all(dir);
}

TEST_CASE("tune-params names a module without a copy and a network without modules", "[cli][tune]") {
  const auto cpg = tune_params(kGait + " --modules cpg");
  CHECK(cpg.code != 0);
  CHECK_THAT(cpg.err, Contains("module 'cpg' has no copy"));
  const auto none = tune_params(kGait + " --modules rx");
  CHECK(none.code != 0);
  CHECK_THAT(none.err, Contains("no module 'rx'") && Contains("rf, "));
  const auto flat = tune_params(kSource + "/examples/gaits/cpg-trot.json");
  CHECK(flat.code != 0);
  CHECK_THAT(flat.err, Contains("has no module"));
  const auto half = tune_params(kGait + " --half 0");
  CHECK(half.code != 0);
  CHECK_THAT(half.err, Contains("--half must be above 0"));
  const auto rf = tune_params(kGait + " --modules rf --half 0.2");
  REQUIRE(rf.code == 0);
  CHECK_THAT(rf.err, Contains("45 parameters over 1 group(s) of copies: rf+lf"));
}
