// Every network evosun hands out must be accepted by hinton's own validation (built only when
// the hinton_core target exists).
#include <catch2/catch.hpp>

#include "evolution_fixture.hpp"
#include "hinton/core/validate.hpp"

using namespace evosun;
using namespace evosun::test;

TEST_CASE("assembled task networks pass hinton::validation_errors over a co-evolution run", "[evosun][hinton]") {
  for (PairingPolicy pairing : {PairingPolicy::Best, PairingPolicy::Index}) {
    EvolutionConfig c = quadruped_config(pairing);
    for (auto& pop : c.populations) {
      pop.params.p_insert_neuron = 0.3;  // grow the networks so that the check has something to see
      pop.params.p_insert_synapse = 0.3;
      pop.params.p_delete_synapse = 0.1;
    }
    Evolution evo(c, 61);
    FingerprintEvaluator eval;
    for (int g = 0; g < 6; ++g) {
      for (const auto& t : evo.tasks()) {
        const auto errors = hinton::validation_errors(t.network);
        INFO("generation " << g << " task " << t.id << ": " << (errors.empty() ? "" : errors.front()));
        REQUIRE(errors.empty());
      }
      run_generation(evo, eval);
    }
  }
}
