// Thesis 3.2 (Fig. 3.3) on the thesis experiments: with port_wiring: interneuron, every synapse
// between two modules of every assembled controller has a leg's interneuron (@leg_<leg>) at one
// end, generation after generation of structural variation; the open variant does not keep it.
#include <catch2/catch.hpp>

#include <map>

#include "common/rng.hpp"
#include "evosun/config/experiment.hpp"
#include "evosun/core/evolution.hpp"
#include "hinton/core/step.hpp"

namespace {

// Synapses between two modules with no leg interneuron at either end, over a generation's tasks.
std::size_t cross_module_violations(const std::vector<evosun::EvalTask>& tasks) {
  std::size_t bad = 0;
  for (const auto& task : tasks) {
    std::map<std::uint32_t, const hinton::Neuron*> by_id;
    for (const auto& n : task.network.neurons) by_id.emplace(n.id, &n);
    for (const auto& s : task.network.synapses) {
      const auto& a = *by_id.at(s.source);
      const auto& b = *by_id.at(s.target);
      REQUIRE_FALSE(a.module.empty());  // every assembled neuron names its module
      if (a.module == b.module) continue;
      const bool interneuron = a.name.rfind("@leg_", 0) == 0 || b.name.rfind("@leg_", 0) == 0;
      if (!interneuron) ++bad;
    }
  }
  return bad;
}

// Evolves `generations` generations of the experiment's populations on a made-up fitness (any
// fitness serves: the rule is about what variation may build) and counts violations.
std::size_t violations_after(const char* experiment, int generations) {
  auto e = evosun::load_experiment(std::string(ISEE_SOURCE_DIR) + "/experiments/" + experiment);
  for (auto& pop : e.evolution.populations)  // more structure variation than the experiment: a harder test
    if (pop.params.freeze == evosun::Freeze::None) {
      pop.params.p_insert_synapse = 0.05;
      pop.params.p_insert_neuron = 0.1;
    }
  evosun::Evolution evo(e.evolution, e.seed);
  std::size_t bad = 0;
  for (int g = 0; g < generations; ++g) {
    const auto tasks = evo.tasks();
    bad += cross_module_violations(tasks);
    for (const auto& t : tasks)
      evo.submit({t.id, static_cast<double>(isee::derive_seed(t.seed, {t.id}) % 1000) / 1000.0});
    evo.advance();
  }
  return bad;
}

// The smallest peak-to-peak swing of the CPG's @cpg_* neurons over steps 3000-4000 (8 s at
// 125 Hz, after the transient) when every input port is held at `input`.
double cpg_swing(const evosun::Genome& cpg, double input) {
  const auto net = hinton::compile(cpg);
  hinton::NetState state(net);
  std::vector<double> inputs(net.n_input(), input);
  std::map<std::size_t, std::pair<double, double>> range;  // position -> (min, max)
  for (int k = 0; k < 4000; ++k) {
    hinton::step(net, state, inputs);
    if (k < 3000) continue;
    for (std::size_t pos = net.n_input(); pos < net.n_neuron(); ++pos) {
      if (net.name_at(pos).rfind("@cpg_", 0) != 0) continue;
      auto [it, fresh] = range.try_emplace(pos, state.outputs()[pos], state.outputs()[pos]);
      it->second.first = std::min(it->second.first, state.outputs()[pos]);
      it->second.second = std::max(it->second.second, state.outputs()[pos]);
    }
  }
  REQUIRE(range.size() == 4);
  double smallest = 1e9;
  for (const auto& [pos, r] : range) smallest = std::min(smallest, r.second - r.first);
  return smallest;
}

// The CPG with every bias at +-bias and every synapse from an input port at weight `port`.
evosun::Genome pushed_to(evosun::Genome cpg, double bias, double port) {
  std::map<std::uint32_t, bool> is_input;
  for (auto& n : cpg.neurons) {
    is_input[n.id] = n.role == hinton::Role::Input;
    if (n.role != hinton::Role::Input) n.bias = bias;
  }
  for (auto& syn : cpg.synapses)
    if (is_input.at(syn.source)) syn.weight = port;
  return cpg;
}

}  // namespace

TEST_CASE("the adapting CPG of the thesis experiments keeps its rhythm whatever its bounds let the legs do",
          "[run][ports][cpg]") {
  // Thesis 4.2.3: the legs may shift the CPG, but a CPG they can switch off lets evolution stop the
  // robot (docs/results.md). Worst case: biases and port weights at their bounds, the interneurons
  // held at +-1 (a robot standing still), every sign.
  for (const char* experiment :
       {"3.3.1-empty-legs.yaml", "3.3.2-imposed-legs-barriers.yaml", "3.3.3-no-contact.yaml"}) {
    INFO(experiment);
    const auto e = evosun::load_experiment(std::string(ISEE_SOURCE_DIR) + "/experiments/" + experiment);
    const auto& cpg = e.evolution.populations.back();
    REQUIRE(cpg.name == "cpg");
    REQUIRE(cpg.params.freeze == evosun::Freeze::Ports);
    const double b = cpg.params.limit_bias, w = std::min(cpg.params.limit_weight, cpg.params.limit_port_weight);
    CHECK(b + w <= 0.02);
    CHECK(cpg_swing(cpg.start.front(), 0.0) > 0.9);  // the free rhythm: tanh-held amplitude near 0.5
    // Offsets of one sign on every neuron are the worst case: they pull the oscillator toward a
    // stable resting point. (Where bias and input cancel, rest at zero is an unstable balance that
    // only exact arithmetic keeps; the start biases and sensor noise break it.)
    for (double sign : {-1.0, 1.0})
      for (double input : {0.0, sign}) CHECK(cpg_swing(pushed_to(cpg.start.front(), sign * b, w), input) > 0.3);
    // Not vacuous: the unbounded start of an earlier version (0.05) stops the rhythm, and so
    // would a looser bias bound.
    CHECK(cpg_swing(pushed_to(cpg.start.front(), 0.0, 0.05), 1.0) < 0.05);
    CHECK(cpg_swing(pushed_to(cpg.start.front(), 0.025, w), 0.0) < 0.05);
  }
}

TEST_CASE("port_wiring interneuron: every synapse between modules has a leg interneuron at one end", "[run][ports]") {
  CHECK(violations_after("3.3.3-no-contact.yaml", 12) == 0);
  CHECK(violations_after("3.3.3-no-contact-frozen-cpg.yaml", 12) == 0);
  CHECK(violations_after("3.3.1-empty-legs.yaml", 12) == 0);
  CHECK(violations_after("3.3.2-imposed-legs-barriers.yaml", 12) == 0);
  // The open variant lets the CPG reach other neurons of a leg: the check is not vacuous.
  CHECK(violations_after("3.3.3-no-contact-open.yaml", 12) > 0);
}
