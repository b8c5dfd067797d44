// validation_errors: every rule, each message naming the offending element.
#include "hinton/core/validate.hpp"

#include <catch2/catch.hpp>
#include <limits>

using hinton::NetSpec;
using hinton::Role;

namespace {

// A valid base: inputs 1 'rf1.angle', 2 'rf2.angle'; hidden 3; outputs 4 'rf1.cmd', 5 'rf2.cmd'.
NetSpec base() {
  NetSpec spec;
  spec.neurons = {{1, Role::Input, 0.0, "rf1.angle", ""},
                  {2, Role::Input, 0.0, "rf2.angle", ""},
                  {3, Role::Hidden, 0.1, "", "cpg"},
                  {4, Role::Output, -0.2, "rf1.cmd", ""},
                  {5, Role::Output, 0.0, "rf2.cmd", ""}};
  spec.synapses = {{1, 3, 0.5}, {2, 3, -0.5}, {3, 4, 1.0}, {3, 3, 1.1}, {4, 5, 0.2}, {5, 4, -0.2}};
  return spec;
}

// The only error of `spec`.
std::string single_error(const NetSpec& spec) {
  const auto errors = hinton::validation_errors(spec);
  INFO("errors: " << errors.size());
  REQUIRE(errors.size() == 1);
  return errors.front();
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

TEST_CASE("a valid spec has no errors, recurrence and self-loops included", "[hinton][validate]") {
  CHECK(hinton::validation_errors(base()).empty());
  CHECK(hinton::validation_errors(NetSpec{}).empty());
  // Hidden neurons may share names or have none.
  auto spec = base();
  spec.neurons.push_back({6, Role::Hidden, 0.0, "", ""});
  spec.neurons.push_back({7, Role::Hidden, 0.0, "", ""});
  CHECK(hinton::validation_errors(spec).empty());
  // An input and an output may carry the same name (different roles).
  spec.neurons[4].name = "rf1.angle";
  CHECK(hinton::validation_errors(spec).empty());
}

TEST_CASE("duplicate neuron ids", "[hinton][validate]") {
  auto spec = base();
  spec.neurons[4].id = 3;
  spec.synapses.pop_back();
  spec.synapses.pop_back();
  CHECK(single_error(spec) == "neuron #4 (id 3, OUTPUT 'rf2.cmd'): duplicate id 3 (first used by neuron #2)");
}

TEST_CASE("synapses to or from unknown ids", "[hinton][validate]") {
  auto spec = base();
  spec.synapses.push_back({9, 4, 1.0});
  CHECK(single_error(spec) == "synapse #6 (9 -> 4): source 9 is not a neuron id");
  spec = base();
  spec.synapses.push_back({3, 10, 1.0});
  CHECK(single_error(spec) == "synapse #6 (3 -> 10): target 10 is not a neuron id");
}

TEST_CASE("synapse into an input neuron", "[hinton][validate]") {
  auto spec = base();
  spec.synapses.push_back({3, 2, 1.0});
  CHECK_THAT(single_error(spec), Catch::StartsWith("synapse #6 (3 -> 2): target 2 is an INPUT neuron"));
}

TEST_CASE("duplicate synapses", "[hinton][validate]") {
  auto spec = base();
  spec.synapses.push_back({3, 3, -1.0});
  CHECK_THAT(single_error(spec), Catch::StartsWith("synapse #6 (3 -> 3): duplicate of synapse #3"));
}

TEST_CASE("non-finite bias and weight", "[hinton][validate]") {
  auto spec = base();
  spec.neurons[2].bias = kNaN;
  CHECK(single_error(spec) == "neuron #2 (id 3, HIDDEN): bias is not finite (nan)");
  spec = base();
  spec.synapses[1].weight = -kInf;
  CHECK(single_error(spec) == "synapse #1 (2 -> 3): weight is not finite (-inf)");
}

TEST_CASE("input neuron with a non-zero bias", "[hinton][validate]") {
  auto spec = base();
  spec.neurons[1].bias = 0.5;
  CHECK_THAT(single_error(spec),
             Catch::StartsWith("neuron #1 (id 2, INPUT 'rf2.angle'): an INPUT neuron is a buffer") &&
                 Catch::Contains("got 0.5"));
  spec.neurons[1].bias = -0.0;  // -0 == 0
  CHECK(hinton::validation_errors(spec).empty());
}

TEST_CASE("missing and duplicate channel names", "[hinton][validate]") {
  auto spec = base();
  spec.neurons[0].name.clear();
  CHECK_THAT(single_error(spec), Catch::StartsWith("neuron #0 (id 1, INPUT): missing name"));
  spec = base();
  spec.neurons[4].name.clear();
  CHECK_THAT(single_error(spec), Catch::StartsWith("neuron #4 (id 5, OUTPUT): missing name"));
  spec = base();
  spec.neurons[4].name = "rf1.cmd";
  CHECK(single_error(spec) ==
        "neuron #4 (id 5, OUTPUT 'rf1.cmd'): duplicate OUTPUT channel name 'rf1.cmd' (also neuron #3 "
        "(id 4, OUTPUT 'rf1.cmd'))");
  spec = base();
  spec.neurons[1].name = "rf1.angle";
  CHECK_THAT(single_error(spec), Catch::Contains("duplicate INPUT channel name 'rf1.angle'"));
}

TEST_CASE("a role outside the enum", "[hinton][validate]") {
  auto spec = base();
  spec.neurons[2].role = static_cast<Role>(7);
  CHECK_THAT(single_error(spec), Catch::Contains("neuron #2 (id 3, ?)") &&
                                     Catch::Contains("role is not INPUT, HIDDEN or OUTPUT (value 7)"));
}

TEST_CASE("all problems are reported, neurons first", "[hinton][validate]") {
  auto spec = base();
  spec.neurons[0].bias = 1.0;
  spec.neurons[3].name.clear();
  spec.synapses.push_back({4, 1, kNaN});
  const auto errors = hinton::validation_errors(spec);
  REQUIRE(errors.size() == 4);
  CHECK_THAT(errors[0], Catch::StartsWith("neuron #0"));
  CHECK_THAT(errors[1], Catch::StartsWith("neuron #3"));
  CHECK_THAT(errors[2], Catch::Contains("target 1 is an INPUT neuron"));
  CHECK_THAT(errors[3], Catch::Contains("weight is not finite"));
}
