// The reductions of thesis 4.1.1 on hand-built networks, and `isee simplify` with verification.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "hinton/core/validate.hpp"
#include "isee/analysis/simplify.hpp"

using namespace isee::analysis;
using hinton::Role;

namespace {

// in(0) -> relay(2) -> out(9); dead-end chain 3 -> 4 (4 feeds nothing, then 3 feeds nothing);
// hidden 5 is silent but feeds the output; hidden 6 has a self-loop and feeds the output.
hinton::NetSpec sample() {
  hinton::NetSpec n;
  n.neurons = {{0, Role::Input, 0, "s", ""},   {2, Role::Hidden, 0, "", ""}, {3, Role::Hidden, 0, "", ""},
               {4, Role::Hidden, 0.2, "", ""}, {5, Role::Hidden, 0, "", ""}, {6, Role::Hidden, 0, "", ""},
               {9, Role::Output, 0.1, "m", ""}};
  n.synapses = {{0, 2, 0.5}, {2, 9, 0.8}, {0, 3, 1.0}, {3, 4, 1.0},  {4, 4, 0.5},
                {5, 9, 0.3}, {0, 6, 0.2}, {6, 6, 0.3}, {6, 9, -0.4}, {0, 9, 0.1}};
  return n;
}

std::map<std::uint32_t, Activity> activity() {
  return {{2, {0.09, 0.09}}, {3, {0.5, 0.6}}, {4, {0.5, 0.6}}, {5, {0.004, 0.004}}, {6, {0.3, 0.31}}};
}

}  // namespace

TEST_CASE("dead ends are removed recursively, self-loops do not count as output", "[analysis][simplify]") {
  std::size_t removed = 0;
  const auto r = remove_dead_ends(sample(), removed);
  CHECK(removed == 2);  // 4, then 3
  for (const auto& n : r.neurons) CHECK((n.id != 3 && n.id != 4));
  CHECK(hinton::validation_errors(r).empty());
}

TEST_CASE("silent hidden neurons go, the others stay", "[analysis][simplify]") {
  std::size_t removed = 0;
  const auto r = remove_silent(sample(), activity(), 0.01, removed);
  CHECK(removed == 1);
  for (const auto& s : r.synapses) CHECK((s.source != 5 && s.target != 5));
}

TEST_CASE("a linear relay becomes a direct synapse with the product weight, added to an existing one",
          "[analysis][simplify]") {
  std::size_t n = 0;
  const auto r = shorten_paths(sample(), activity(), 0.2, n);
  CHECK(n == 1);  // 2 only: 6 has a self-loop, 3 is not linear, 5 has no input
  double w = 0;
  for (const auto& s : r.synapses)
    if (s.source == 0 && s.target == 9) w = s.weight;
  CHECK(w == Approx(0.1 + 0.5 * 0.8));
  CHECK(hinton::validation_errors(r).empty());
  SimplifyCounts c;
  const auto all = simplify(sample(), activity(), SimplifyOptions{}, c);
  CHECK(c.dead_ends == 2);
  CHECK(c.silent == 1);
  CHECK(c.short_cuts == 1);
  CHECK(all.neurons.size() == 3);  // input, 6, output
}

TEST_CASE("isee simplify reduces a padded trot and verifies it still walks", "[analysis][simplify][cli]") {
  const std::string dir = "/tmp/isee-simplify-" + std::to_string(::getpid());
  std::system(("mkdir -p " + dir).c_str());
  // The trot plus a dead end, a silent neuron and a linear relay to rf2 (abduction).
  std::ifstream src(std::string(ISEE_SOURCE_DIR) + "/examples/gaits/cpg-trot.json");
  std::stringstream ss;
  ss << src.rdbuf();
  std::string net = ss.str();
  const auto neurons_end = net.find("],", net.find("\"neurons\""));
  net.insert(neurons_end,
             ", {\"id\": 40, \"role\": \"HIDDEN\", \"bias\": 0.3}, {\"id\": 41, \"role\": \"HIDDEN\", \"bias\": 0.0},"
             " {\"id\": 42, \"role\": \"HIDDEN\", \"bias\": 0.0}");
  const auto synapses_end = net.rfind("]");
  net.insert(synapses_end,
             ", {\"source\": 0, \"target\": 40, \"weight\": 1.0}, {\"source\": 1, \"target\": 41, \"weight\": 0.001},"
             " {\"source\": 41, \"target\": 5, \"weight\": 0.2}, {\"source\": 0, \"target\": 42, \"weight\": 0.3},"
             " {\"source\": 42, \"target\": 5, \"weight\": 0.1}");
  std::ofstream(dir + "/padded.json") << net;
  const std::string cmd = std::string(ISEE_BIN_DIR) + "/isee simplify --net " + dir + "/padded.json --out " + dir +
                          "/simple.json --runs 1 --json > " + dir + "/report.json";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream rep(dir + "/report.json");
  std::stringstream rs;
  rs << rep.rdbuf();
  const auto report = rs.str();
  // Sizes both ways: the padded trot uses no input, so the thesis count is hidden + outputs here.
  CHECK_THAT(report, Catch::Contains("\"before\": {\"hidden\": 7, \"synapses\": 19, \"thesis_neurons\": 19, "
                                     "\"hidden_and_outputs\": 19}"));
  CHECK_THAT(report, Catch::Contains("\"after\": {\"hidden\": 4, \"synapses\": 15, \"thesis_neurons\": 16, "
                                     "\"hidden_and_outputs\": 16}"));
  CHECK_THAT(report, Catch::Contains("\"dead_ends\": 1, \"silent\": 1, \"short_cuts\": 1"));
  const double before = std::stod(report.substr(report.find("\"speed_before_cm_s\": ") + 21));
  const double after = std::stod(report.substr(report.find("\"speed_after_cm_s\": ") + 20));
  INFO(report);
  CHECK(before > 20.0);
  CHECK(std::abs(after - before) < 0.1 * before);  // the simplification loss is small
  const double dev = std::stod(report.substr(report.find("\"max_output_deviation\": ") + 24));
  CHECK(dev < 0.05);
  std::system(("rm -rf " + dir).c_str());
}
