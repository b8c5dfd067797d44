// Thesis 3.2 (Fig. 3.3) on the thesis experiments: with port_wiring: interneuron, every synapse
// between two modules of every assembled controller has a leg's interneuron (@leg_<leg>) at one
// end, generation after generation of structural variation; the open variant does not keep it.
#include <catch2/catch.hpp>

#include <map>

#include "common/rng.hpp"
#include "evosun/config/experiment.hpp"
#include "evosun/core/evolution.hpp"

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

}  // namespace

TEST_CASE("port_wiring interneuron: every synapse between modules has a leg interneuron at one end", "[run][ports]") {
  CHECK(violations_after("3.3.3-no-contact.yaml", 12) == 0);
  CHECK(violations_after("3.3.3-no-contact-frozen-cpg.yaml", 12) == 0);
  CHECK(violations_after("3.3.1-empty-legs.yaml", 12) == 0);
  CHECK(violations_after("3.3.2-imposed-legs-barriers.yaml", 12) == 0);
  // The open variant lets the CPG reach other neurons of a leg: the check is not vacuous.
  CHECK(violations_after("3.3.3-no-contact-open.yaml", 12) > 0);
}
