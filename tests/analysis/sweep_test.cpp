// Parameters addressed by name for sweeps, and `isee sweep` on the CPG trot.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "isee/analysis/net_params.hpp"
#include "tests/cli/run_binary.hpp"

using namespace isee::analysis;

namespace {
hinton::NetSpec small_net() {
  hinton::NetSpec n;
  n.neurons = {{1, hinton::Role::Input, 0, "a", ""},
               {2, hinton::Role::Hidden, 0.5, "", ""},
               {3, hinton::Role::Output, -1, "m", ""}};
  n.synapses = {{1, 2, 0.25}, {2, 3, 2.0}, {2, 2, 1.0}};
  return n;
}
}  // namespace

TEST_CASE("sweep parameters: biases, weights and groups set together", "[analysis][sweep]") {
  const auto net = small_net();
  const auto refs = parse_params("b:2+w:2:3+w:2:2", net);
  REQUIRE(refs.size() == 3);
  const auto changed = with_value(net, refs, 0.75);
  CHECK(changed.neurons[1].bias == 0.75);
  CHECK(changed.neurons[2].bias == -1);  // untouched
  CHECK(changed.synapses[0].weight == 0.25);
  CHECK(changed.synapses[1].weight == 0.75);
  CHECK(changed.synapses[2].weight == 0.75);
  CHECK_THROWS_WITH(parse_params("b:9", net), Catch::Contains("no neuron 9"));
  CHECK_THROWS_WITH(parse_params("w:3:1", net), Catch::Contains("no synapse 3 -> 1"));
  CHECK_THROWS_WITH(parse_params("x:1", net), Catch::Contains("neither"));
  CHECK_THROWS_WITH(parse_params("b:one", net), Catch::Contains("not a neuron id"));
  // A leading '-' sets minus the value: an antisymmetric pair moves together.
  const auto pair = with_value(net, parse_params("w:1:2+-w:2:3+-b:3", net), 0.5);
  CHECK(pair.synapses[0].weight == 0.5);
  CHECK(pair.synapses[1].weight == -0.5);
  CHECK(pair.neurons[2].bias == -0.5);
  CHECK(pair.synapses[2].weight == 1.0);  // untouched
  CHECK_THROWS_WITH(parse_params("--w:1:2", net), Catch::Contains("neither"));
  CHECK_THROWS_WITH(parse_params("-", net), Catch::Contains("neither"));
}

TEST_CASE("isee sweep reports one speed per value and the nominal knee bias walks", "[analysis][sweep][cli]") {
  const auto o = clitest::run(
      "isee", std::string("sweep --net ") + ISEE_SOURCE_DIR +
                  "/examples/gaits/cpg-trot.json --param b:6+b:9+b:12+b:15 --values 0.2023,0.3 --runs 1 --json");
  REQUIRE(o.code == 0);
  const auto& json = o.out;
  const auto first = json.find("\"mean_cm_s\": ");
  const auto second = json.find("\"mean_cm_s\": ", first + 1);
  REQUIRE(second != std::string::npos);
  CHECK(std::stod(json.substr(first + 13)) > 30.0);   // nominal
  CHECK(std::stod(json.substr(second + 13)) < 10.0);  // knees bent too far: no gait
  CHECK(clitest::run("isee", std::string("sweep --net ") + ISEE_SOURCE_DIR +
                                 "/examples/gaits/cpg-trot.json --param w:99:1 --values 1")
            .code == 1);
}
