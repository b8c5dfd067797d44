// The CPG of the thesis experiments (experiments/networks/cpg-so2-ports.json, thesis 3.3.1,
// Fig. 3.4/3.5): frequency set by phi, four signals a quarter period apart, and the coupling
// that holds the two oscillators in antiphase when something pushes one of them.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"
#include "hinton/core/step.hpp"
#include "hinton/io/net_json.hpp"

using namespace hinton;

namespace {

NetSpec cpg() { return load_net_file(std::string(ISEE_SOURCE_DIR) + "/experiments/networks/cpg-so2-ports.json"); }

// Outputs of neurons 0..3 over `steps` updates; `push(t)` is the input of port @leg_lf (id 6).
std::vector<std::array<double, 4>> run(const NetSpec& spec, int steps, double (*push)(int) = nullptr) {
  const auto net = compile(spec);
  NetState s(net);
  std::vector<std::array<double, 4>> out;
  std::vector<double> in(4, 0.0);  // the four @leg_* input ports, ids 4..7
  for (int t = 0; t < steps; ++t) {
    in[2] = push ? push(t) : 0.0;
    step(net, s, in);
    out.push_back({output_of(net, s, 0), output_of(net, s, 1), output_of(net, s, 2), output_of(net, s, 3)});
  }
  return out;
}

// Upward crossings of neuron k through its mean over [from, end) (the bias shifts the mean off 0).
std::vector<double> crossings(const std::vector<std::array<double, 4>>& y, int k, int from) {
  double mean = 0;
  for (std::size_t t = from; t < y.size(); ++t) mean += y[t][k] / (y.size() - from);
  std::vector<double> ups;
  for (std::size_t t = from + 1; t < y.size(); ++t) {
    const double a = y[t - 1][k] - mean, b = y[t][k] - mean;
    if (a < 0 && b >= 0) ups.push_back(t - 1 + a / (a - b));
  }
  return ups;
}

// Mean period (updates) of neuron k after `from`.
double period(const std::vector<std::array<double, 4>>& y, int k, int from) {
  const auto ups = crossings(y, k, from);
  REQUIRE(ups.size() >= 3);
  return (ups.back() - ups.front()) / (ups.size() - 1);
}

// How much later neuron k follows neuron 0, in degrees [0, 360), after `from`.
double lag_deg(const std::vector<std::array<double, 4>>& y, int k, int from) {
  const auto u0 = crossings(y, 0, from), uk = crossings(y, k, from);
  REQUIRE(u0.size() >= 2);
  REQUIRE(!uk.empty());
  const double t0 = u0.front(), p = period(y, 0, from);
  double tk = uk.front();
  while (tk < t0) tk += p;
  return std::fmod(360.0 * (tk - t0) / p, 360.0);
}

}  // namespace

TEST_CASE("CPG: phi sets the frequency, about 2 pi / phi updates per period", "[hinton][cpg]") {
  const NetSpec spec = cpg();
  double w_self = 0, w_cross = 0;  // alpha cos phi and alpha sin phi of the first oscillator
  for (const auto& s : spec.synapses) {
    if (s.source == 0 && s.target == 0) w_self = s.weight;
    if (s.source == 1 && s.target == 0) w_cross = s.weight;
  }
  CHECK(std::abs(w_cross) == Approx(0.14));  // the thesis's initial CPG (thesis 4.3)
  CHECK(std::hypot(w_self, w_cross) == Approx(1.05));
  const double phi = std::atan2(w_cross, w_self);
  const auto y = run(spec, 3000);
  const double p = period(y, 0, 1000);
  // phi = 0.1337 rad per update -> 47 updates; alpha > 1 and the tanh slow it a little.
  CHECK(p > 2 * std::numbers::pi / phi);
  CHECK(p < 1.1 * 2 * std::numbers::pi / phi);
  CHECK(125.0 / p == Approx(2.55).margin(0.1));  // Hz at the Aibo's 125 Hz
  // Twice the phi runs twice as fast.
  auto fast = cpg();
  const double alpha = 1.05;
  for (auto& s : fast.synapses)
    if (s.source / 2 == s.target / 2 && s.source < 4 && s.target < 4) {
      if (s.source == s.target)
        s.weight = alpha * std::cos(2 * phi);
      else
        s.weight = (s.source % 2 == 1 ? 1 : -1) * alpha * std::sin(2 * phi);
    }
  CHECK(period(run(fast, 3000), 0, 1000) == Approx(p / 2).epsilon(0.1));
}

TEST_CASE("CPG: four signals a quarter period apart, the second oscillator in antiphase", "[hinton][cpg]") {
  const auto y = run(cpg(), 3000);
  for (std::size_t t = 0; t < y.size(); ++t) {
    REQUIRE(y[t][2] == Approx(-y[t][0]).margin(1e-12));  // odd tanh, opposite start bias: mirrored
    REQUIRE(y[t][3] == Approx(-y[t][1]).margin(1e-12));
  }
  CHECK(lag_deg(y, 1, 1500) == Approx(270).margin(10));  // @cpg_lh leads @cpg_rf by a quarter period
  CHECK(lag_deg(y, 2, 1500) == Approx(180).margin(1));   // @cpg_lf in antiphase
  CHECK(lag_deg(y, 3, 1500) == Approx(90).margin(10));   // @cpg_rh lags by a quarter period
  double amp = 0;
  for (std::size_t t = 1500; t < y.size(); ++t) amp = std::max(amp, std::abs(y[t][0]));
  CHECK(amp > 0.3);
  CHECK(amp < 0.6);
}

TEST_CASE("CPG: the coupling pulls a pushed oscillator back into antiphase", "[hinton][cpg]") {
  // A leg pushes the second oscillator through its return port for 20 updates.
  auto spec = cpg();
  for (auto& s : spec.synapses)
    if (s.source == 6) s.weight = 0.5;
  auto push = [](int t) { return t >= 1000 && t < 1020 ? 1.0 : 0.0; };
  const auto coupled = run(spec, 4000, push);
  auto uncoupled_spec = spec;
  std::erase_if(uncoupled_spec.synapses,
                [](const Synapse& s) { return s.source < 4 && s.target < 4 && s.source / 2 != s.target / 2; });
  const auto uncoupled = run(uncoupled_spec, 4000, push);
  // Without coupling the push shifts the second oscillator for good; with it, the antiphase
  // returns within a few periods.
  CHECK(std::abs(lag_deg(uncoupled, 2, 2500) - 180) > 15);
  CHECK(std::abs(lag_deg(coupled, 2, 2500) - 180) < 8);
}
