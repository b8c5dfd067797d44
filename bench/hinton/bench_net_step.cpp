// ns per hinton::step for random recurrent networks of realistic sizes, dense and sparse weights
// side by side (same network, same inputs), plus the representation Auto picks. The numbers
// justify kSparseMaxDensity / kSparseMinNeurons in hinton/core/compiled_net.hpp.
//   bench_net_step [--quick]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"
#include "hinton/core/step.hpp"
#include "tests/hinton/random_net.hpp"

namespace {

struct Case {
  const char* label;
  std::size_t n_input, n_hidden, n_output, n_synapse;
};

// Median over repetitions of the mean time per step, in ns.
double ns_per_step(const hinton::CompiledNet& net, int steps, int repetitions) {
  hinton::NetState state(net);
  std::vector<double> inputs(net.n_input());
  std::vector<double> samples;
  double sink = 0.0;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (int t = 0; t < steps; ++t) {
      inputs.empty() ? void() : void(inputs[t % inputs.size()] = 0.001 * (t % 1000) - 0.5);
      hinton::step(net, state, inputs);
    }
    const auto stop = std::chrono::steady_clock::now();
    sink += state.outputs().sum();
    samples.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / steps);
  }
  if (sink == 12345.678) std::puts("");  // keeps the loop observable
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

const char* name(hinton::Representation r) { return r == hinton::Representation::Sparse ? "sparse" : "dense"; }

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::vector<Case> cases{
      {"20 (thesis leg, 22/44)", 6, 8, 6, 44},
      {"20 dense-ish", 6, 8, 6, 120},
      {"50 @10%", 12, 26, 12, 190},
      {"100 @5%", 20, 60, 20, 400},
      {"100 @10%", 20, 60, 20, 800},
      {"100 @30%", 20, 60, 20, 2400},
      {"200 @10%", 30, 140, 30, 3400},
      {"500 @2%", 40, 420, 40, 4600},
      {"500 @5%", 40, 420, 40, 11500},
      {"500 @20%", 40, 420, 40, 46000},
      {"500 @40%", 40, 420, 40, 92000},
  };
  std::printf("%-24s %8s %8s %8s %12s %12s %8s %7s\n", "network", "neurons", "synapses", "density", "dense ns",
              "sparse ns", "d/s", "auto");
  for (const Case& c : cases) {
    const auto spec = hinton::testing::random_net(42, c.n_input, c.n_hidden, c.n_output, c.n_synapse);
    const auto dense = hinton::compile(spec, {hinton::Representation::Dense});
    const auto sparse = hinton::compile(spec, {hinton::Representation::Sparse});
    const auto automatic = hinton::compile(spec);
    // Roughly 50 ms per measurement whatever the size.
    const double work = static_cast<double>(dense.n_neuron() * dense.n_non_input());
    const int steps = std::max(200, static_cast<int>((quick ? 2e7 : 1e8) / std::max(work, 1.0)));
    const int reps = quick ? 3 : 7;
    const double d = ns_per_step(dense, steps, reps);
    const double s = ns_per_step(sparse, steps, reps);
    std::printf("%-24s %8zu %8zu %7.1f%% %12.1f %12.1f %8.2f %7s\n", c.label, dense.n_neuron(), dense.n_synapse(),
                100.0 * dense.density(), d, s, d / s, name(automatic.representation()));
  }
  return 0;
}
