// hinton::step against values computed by hand from thesis eq. 2.1/2.2.
#include "hinton/core/step.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"

using Catch::Matchers::WithinULP;
using hinton::NetSpec;
using hinton::Role;

namespace {

hinton::Neuron neuron(std::uint32_t id, Role role, double bias = 0.0, std::string name = "") {
  if (name.empty() && role != Role::Hidden) name = "ch" + std::to_string(id);
  return hinton::Neuron{id, role, bias, name, ""};
}

std::vector<hinton::Representation> both() { return {hinton::Representation::Dense, hinton::Representation::Sparse}; }

const std::vector<double> kNoInputs;

// GCC folds tanh of a constant at compile time, correctly rounded, while step() calls glibc's tanh,
// which may differ by 1 ulp; routing the argument through a volatile makes both use glibc.
double tanh_rt(double x) {
  volatile double v = x;
  return std::tanh(v);
}

}  // namespace

TEST_CASE("a fresh state is all zero and step counts", "[hinton][step]") {
  const NetSpec spec{{neuron(1, Role::Output, 0.25)}, {}, "", "", {}};
  const auto net = hinton::compile(spec);
  hinton::NetState state(net);
  CHECK(state.n_neuron() == 1);
  CHECK(state.activations()[0] == 0.0);
  CHECK(state.outputs()[0] == 0.0);
  hinton::step(net, state, kNoInputs);
  CHECK(state.n_step() == 1);
  CHECK(hinton::activation_of(net, state, 1) == 0.25);
  state.reset();
  CHECK(state.n_step() == 0);
  CHECK(hinton::output_of(net, state, 1) == 0.0);
}

TEST_CASE("bias only: o = tanh(theta) from the first step on", "[hinton][step]") {
  const NetSpec spec{{neuron(4, Role::Hidden, -0.7), neuron(9, Role::Output, 1.5)}, {}, "", "", {}};
  for (auto repr : both()) {
    const auto net = hinton::compile(spec, {repr});
    hinton::NetState state(net);
    for (int t = 1; t <= 3; ++t) {
      hinton::step(net, state, kNoInputs);
      CHECK(hinton::output_of(net, state, 4) == tanh_rt(-0.7));
      CHECK(hinton::output_of(net, state, 9) == tanh_rt(1.5));
    }
  }
}

TEST_CASE("self-connection: a(t+1) = theta + w * tanh(a(t))", "[hinton][step]") {
  // Output 1 with bias 0.5 and a self-loop of weight 0.8.
  const NetSpec spec{{neuron(1, Role::Output, 0.5)}, {{1, 1, 0.8}}, "", "", {}};
  for (auto repr : both()) {
    const auto net = hinton::compile(spec, {repr});
    hinton::NetState state(net);
    hinton::step(net, state, kNoInputs);
    CHECK_THAT(hinton::activation_of(net, state, 1), WithinULP(0.5, 0));              // 0.5 + 0.8 * tanh(0)
    CHECK_THAT(hinton::output_of(net, state, 1), WithinULP(0.46211715726000974, 1));  // tanh(0.5)
    hinton::step(net, state, kNoInputs);
    const double a2 = 0.5 + 0.8 * tanh_rt(0.5);
    CHECK_THAT(hinton::activation_of(net, state, 1), WithinULP(a2, 0));
    hinton::step(net, state, kNoInputs);
    const double a3 = 0.5 + 0.8 * tanh_rt(a2);
    CHECK_THAT(hinton::activation_of(net, state, 1), WithinULP(a3, 0));
    CHECK_THAT(hinton::output_of(net, state, 1), WithinULP(tanh_rt(a3), 0));
  }
}

TEST_CASE("two-neuron loop updates synchronously", "[hinton][step]") {
  // 1 (hidden, bias 0.5) -> 2 (output) with +1, 2 -> 1 with -1: each reads the other's old output.
  const NetSpec spec{{neuron(1, Role::Hidden, 0.5), neuron(2, Role::Output)}, {{1, 2, 1.0}, {2, 1, -1.0}}, "", "", {}};
  for (auto repr : both()) {
    const auto net = hinton::compile(spec, {repr});
    hinton::NetState state(net);
    hinton::step(net, state, kNoInputs);  // a1 = 0.5, a2 = 1 * o1(0) = 0
    CHECK(hinton::activation_of(net, state, 1) == 0.5);
    CHECK(hinton::activation_of(net, state, 2) == 0.0);
    hinton::step(net, state, kNoInputs);  // a1 = 0.5 - o2(1) = 0.5, a2 = tanh(0.5)
    CHECK(hinton::activation_of(net, state, 1) == 0.5);
    CHECK_THAT(hinton::activation_of(net, state, 2), WithinULP(tanh_rt(0.5), 0));
    hinton::step(net, state, kNoInputs);  // a1 = 0.5 - tanh(tanh(0.5)), a2 = tanh(0.5)
    CHECK_THAT(hinton::activation_of(net, state, 1), WithinULP(0.5 - tanh_rt(tanh_rt(0.5)), 0));
    CHECK_THAT(hinton::activation_of(net, state, 2), WithinULP(tanh_rt(0.5), 0));
  }
}

TEST_CASE("input -> hidden -> output: inputs act in their own step, each hidden adds one step", "[hinton][step]") {
  // 0 (input) -> 1 (hidden) -> 2 (output), and 0 -> 3 (output) directly.
  const NetSpec spec{
      {neuron(0, Role::Input), neuron(1, Role::Hidden), neuron(2, Role::Output), neuron(3, Role::Output)},
      {{0, 1, 1.0}, {1, 2, 1.0}, {0, 3, 2.0}},
      "",
      "",
      {}};
  for (auto repr : both()) {
    const auto net = hinton::compile(spec, {repr});
    hinton::NetState state(net);
    const std::vector<double> x1{0.5}, x2{0.0}, x3{-1.0};
    hinton::step(net, state, x1);
    CHECK(hinton::output_of(net, state, 0) == 0.5);           // buffer: o = sensor value
    CHECK(hinton::output_of(net, state, 1) == tanh_rt(0.5));  // sees this step's input
    CHECK(hinton::output_of(net, state, 2) == 0.0);           // one step behind
    CHECK(hinton::output_of(net, state, 3) == tanh_rt(1.0));  // direct: same step
    hinton::step(net, state, x2);
    CHECK(hinton::output_of(net, state, 0) == 0.0);
    CHECK(hinton::output_of(net, state, 1) == 0.0);
    CHECK(hinton::output_of(net, state, 2) == tanh_rt(tanh_rt(0.5)));
    CHECK(hinton::output_of(net, state, 3) == 0.0);
    hinton::step(net, state, x3);
    CHECK(hinton::output_of(net, state, 1) == tanh_rt(-1.0));
    CHECK(hinton::output_of(net, state, 2) == 0.0);
    CHECK(hinton::output_of(net, state, 3) == tanh_rt(-2.0));
  }
}

TEST_CASE("inputs changing every step with biases", "[hinton][step]") {
  // Inputs 5 and 7; output 8 = tanh(0.1 + 0.5 x5 - 0.25 x7 + 0.5 o8(t)).
  const NetSpec spec{{neuron(7, Role::Input), neuron(8, Role::Output, 0.1), neuron(5, Role::Input)},
                     {{5, 8, 0.5}, {7, 8, -0.25}, {8, 8, 0.5}},
                     "",
                     "",
                     {}};
  const std::vector<std::vector<double>> inputs{{1.0, 2.0}, {-1.0, 0.5}, {0.25, -3.0}};  // (x5, x7)
  for (auto repr : both()) {
    const auto net = hinton::compile(spec, {repr});
    REQUIRE(net.id_at(0) == 5);  // inputs in ascending id order
    REQUIRE(net.id_at(1) == 7);
    hinton::NetState state(net);
    double o8 = 0.0;
    for (const auto& x : inputs) {
      hinton::step(net, state, x);
      const double a8 = 0.1 + 0.5 * x[0] - 0.25 * x[1] + 0.5 * o8;
      CHECK(hinton::output_of(net, state, 5) == x[0]);
      CHECK(hinton::output_of(net, state, 7) == x[1]);
      CHECK_THAT(hinton::activation_of(net, state, 8), Catch::Matchers::WithinAbs(a8, 1e-15));
      o8 = tanh_rt(a8);
    }
  }
}

TEST_CASE("dense layout: inputs, hidden, outputs, each by ascending id", "[hinton][step]") {
  const NetSpec spec{{neuron(30, Role::Output), neuron(2, Role::Hidden), neuron(10, Role::Input),
                      neuron(1, Role::Output), neuron(20, Role::Input)},
                     {},
                     "",
                     "",
                     {}};
  const auto net = hinton::compile(spec);
  CHECK(net.n_input() == 2);
  CHECK(net.n_hidden() == 1);
  CHECK(net.n_output() == 2);
  const std::vector<std::uint32_t> expected{10, 20, 2, 1, 30};
  for (std::size_t p = 0; p < expected.size(); ++p) CHECK(net.id_at(p) == expected[p]);
  CHECK(net.position_of(30) == 4u);
  CHECK_FALSE(net.position_of(3).has_value());
  std::vector<std::uint32_t> by_id;
  for (auto p : net.positions_by_id()) by_id.push_back(net.id_at(p));
  CHECK(by_id == std::vector<std::uint32_t>{1, 2, 10, 20, 30});

  hinton::NetState state(net);
  CHECK(hinton::output_neuron_values(net, state).size() == 2);
  CHECK_THROWS_WITH(hinton::output_of(net, state, 3), Catch::Contains("no neuron with id 3"));
}

TEST_CASE("step rejects a wrong input count and a foreign state", "[hinton][step]") {
  const NetSpec spec{{neuron(0, Role::Input), neuron(1, Role::Output)}, {{0, 1, 1.0}}, "", "", {}};
  const auto net = hinton::compile(spec);
  hinton::NetState state(net);
  const std::vector<double> two{1.0, 2.0};
  CHECK_THROWS_WITH(hinton::step(net, state, two),
                    Catch::Contains("2 input values") && Catch::Contains("1 INPUT neurons"));
  const auto other = hinton::compile(NetSpec{{neuron(0, Role::Output)}, {}, "", "", {}});
  hinton::NetState foreign(other);
  const std::vector<double> one{1.0};
  CHECK_THROWS_AS(hinton::step(net, foreign, one), std::invalid_argument);
}

TEST_CASE("compile refuses an invalid spec with every message", "[hinton][step]") {
  const NetSpec spec{{neuron(0, Role::Input), neuron(0, Role::Output)}, {{0, 0, 1.0}, {5, 0, 1.0}}, "", "", {}};
  CHECK_THROWS_AS(hinton::compile(spec), std::invalid_argument);
  CHECK_THROWS_WITH(hinton::compile(spec),
                    Catch::Contains("duplicate id 0") && Catch::Contains("source 5 is not a neuron id"));
}

TEST_CASE("an empty network and a network of inputs only step fine", "[hinton][step]") {
  const auto empty = hinton::compile(NetSpec{});
  hinton::NetState s0(empty);
  hinton::step(empty, s0, kNoInputs);
  CHECK(s0.n_neuron() == 0);
  const auto inputs_only = hinton::compile(NetSpec{{neuron(3, Role::Input)}, {}, "", "", {}});
  hinton::NetState s1(inputs_only);
  const std::vector<double> x{0.75};
  hinton::step(inputs_only, s1, x);
  CHECK(hinton::output_of(inputs_only, s1, 3) == 0.75);
}
