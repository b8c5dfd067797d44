// hinton::step on random recurrent networks against the naive ReferenceNet, both representations;
// determinism and the no-allocation guarantee of step().
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <vector>

#include "common/rng.hpp"
#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"
#include "hinton/core/step.hpp"
#include "tests/hinton/malloc_counter.hpp"
#include "tests/hinton/random_net.hpp"
#include "tests/hinton/reference_net.hpp"

namespace {

struct Shape {
  std::size_t n_input, n_hidden, n_output, n_synapse;
};

enum class Compare { EveryStep, FreeRunning };

// Max |difference| of outputs and activations over `steps` steps with uniform inputs in
// [-1.5, 1.5]. EveryStep restarts the reference from hinton's state before each step, so one
// step's error is measured even where chaotic dynamics would amplify rounding differences;
// FreeRunning lets both run on their own (meaningful for contracting networks only).
double max_deviation(const hinton::NetSpec& spec, hinton::Representation repr, int steps, std::uint64_t seed,
                     Compare mode) {
  const auto net = hinton::compile(spec, {repr});
  REQUIRE(net.representation() == repr);
  hinton::NetState state(net);
  hinton::testing::ReferenceNet reference(spec);
  isee::Rng rng(seed);
  std::vector<double> inputs(net.n_input());
  double worst = 0.0;
  for (int t = 0; t < steps; ++t) {
    for (double& x : inputs) x = rng.uniform(-1.5, 1.5);
    if (mode == Compare::EveryStep) {
      for (const auto& n : spec.neurons) reference.set_activation(n.id, hinton::activation_of(net, state, n.id));
    }
    hinton::step(net, state, inputs);
    reference.step(inputs);
    for (const auto& n : spec.neurons) {
      worst = std::max(worst, std::abs(hinton::output_of(net, state, n.id) - reference.output(n.id)));
      worst = std::max(worst, std::abs(hinton::activation_of(net, state, n.id) - reference.activation(n.id)));
    }
  }
  return worst;
}

const char* name(hinton::Representation repr) { return repr == hinton::Representation::Dense ? "dense" : "sparse"; }

}  // namespace

TEST_CASE("random recurrent networks match the naive eq. 2.1/2.2 to 1e-12", "[hinton][step]") {
  const std::vector<Shape> shapes{{0, 0, 2, 4},     {3, 0, 2, 6}, {4, 5, 3, 30},      {12, 20, 12, 900},
                                  {8, 60, 12, 640}, {2, 1, 1, 8}, {20, 200, 30, 3000}};
  std::uint64_t seed = 11;
  for (const auto& s : shapes) {
    // N(0, 1) weights: chaotic for the larger shapes, so compared step by step.
    const auto chaotic = hinton::testing::random_net(seed++, s.n_input, s.n_hidden, s.n_output, s.n_synapse);
    // Weights small against the fan-in: contracting, so whole trajectories must agree.
    const double fan_in = std::max(1.0, double(s.n_synapse) / double(s.n_hidden + s.n_output));
    const auto calm =
        hinton::testing::random_net(seed++, s.n_input, s.n_hidden, s.n_output, s.n_synapse, 0.5 / std::sqrt(fan_in));
    for (auto repr : {hinton::Representation::Dense, hinton::Representation::Sparse}) {
      INFO("shape " << s.n_input << "/" << s.n_hidden << "/" << s.n_output << " with " << s.n_synapse << " synapses, "
                    << name(repr));
      CHECK(max_deviation(chaotic, repr, 150, seed, Compare::EveryStep) < 1e-12);
      CHECK(max_deviation(calm, repr, 150, seed, Compare::FreeRunning) < 1e-12);
    }
  }
}

TEST_CASE("dense and sparse runs agree and repeat bit for bit", "[hinton][step]") {
  auto run = [](const hinton::NetSpec& spec, hinton::Representation repr) {
    const auto net = hinton::compile(spec, {repr});
    hinton::NetState state(net);
    isee::Rng rng(99);
    std::vector<double> inputs(net.n_input()), trace;
    for (int t = 0; t < 200; ++t) {
      for (double& x : inputs) x = rng.uniform(-1.0, 1.0);
      hinton::step(net, state, inputs);
      trace.insert(trace.end(), state.outputs().begin(), state.outputs().end());
    }
    return trace;
  };
  // Repeats are checked on a chaotic net (any difference would grow), agreement on a calm one.
  const auto chaotic = hinton::testing::random_net(5, 10, 40, 12, 400);
  const auto calm = hinton::testing::random_net(5, 10, 40, 12, 400, 0.15);
  const auto dense = run(chaotic, hinton::Representation::Dense);
  const auto again = run(chaotic, hinton::Representation::Dense);
  const auto sparse = run(chaotic, hinton::Representation::Sparse);
  const auto sparse_again = run(chaotic, hinton::Representation::Sparse);
  const auto calm_dense = run(calm, hinton::Representation::Dense);
  const auto calm_sparse = run(calm, hinton::Representation::Sparse);
  REQUIRE(dense.size() == sparse.size());
  CHECK(std::memcmp(dense.data(), again.data(), dense.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(sparse.data(), sparse_again.data(), sparse.size() * sizeof(double)) == 0);
  double worst = 0.0;
  for (std::size_t i = 0; i < calm_dense.size(); ++i) {
    worst = std::max(worst, std::abs(calm_dense[i] - calm_sparse[i]));
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("step allocates nothing", "[hinton][step]") {
  for (const Shape& s : {Shape{4, 10, 6, 44}, Shape{20, 240, 40, 6000}}) {
    const auto spec = hinton::testing::random_net(3, s.n_input, s.n_hidden, s.n_output, s.n_synapse);
    for (auto repr : {hinton::Representation::Dense, hinton::Representation::Sparse}) {
      const auto net = hinton::compile(spec, {repr});
      hinton::NetState state(net);
      const std::vector<double> inputs(net.n_input(), 0.3);
      std::size_t allocations = 0;
      {
        hinton::testing::CountAllocations counter;
        for (int t = 0; t < 50; ++t) hinton::step(net, state, inputs);
        state.reset();
        hinton::step(net, state, inputs);
        allocations = counter.count();
      }
      CHECK(allocations == 0);
    }
  }
  // The counter itself works: a vector allocates.
  hinton::testing::CountAllocations counter;
  std::vector<double> v(100);
  CHECK(counter.count() >= 1);
}

TEST_CASE("Auto picks sparse up to 25 % density and dense above", "[hinton][step]") {
  using hinton::Representation;
  // 22 neurons / 44 synapses (the thesis' leg module size): 12.5 % -> sparse.
  CHECK(hinton::choose_representation(22, 16, 44) == Representation::Sparse);
  CHECK(hinton::choose_representation(20, 14, 120) == Representation::Dense);     // 43 %
  CHECK(hinton::choose_representation(100, 80, 2000) == Representation::Sparse);  // 25 %
  CHECK(hinton::choose_representation(100, 80, 2001) == Representation::Dense);
  CHECK(hinton::choose_representation(500, 450, 500 * 450 / 25) == Representation::Sparse);  // 4 %
  CHECK(hinton::choose_representation(500, 450, 500 * 450 / 2) == Representation::Dense);    // 50 %
  CHECK(hinton::choose_representation(3, 0, 0) == Representation::Dense);                    // inputs only
  const auto big = hinton::compile(hinton::testing::random_net(1, 50, 400, 50, 7500));
  CHECK(big.representation() == Representation::Sparse);
  CHECK(big.density() == Approx(7500.0 / (500.0 * 450.0)));
  const auto dense = hinton::compile(hinton::testing::random_net(1, 2, 3, 2, 30));  // 86 %
  CHECK(dense.representation() == Representation::Dense);
  const auto forced = hinton::compile(hinton::testing::random_net(1, 2, 3, 2, 30), {Representation::Sparse});
  CHECK(forced.representation() == Representation::Sparse);
}
