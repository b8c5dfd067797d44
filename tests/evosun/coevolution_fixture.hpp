#pragma once
// The thesis 3.2 controller in miniature: a fore-leg and a hind-leg population, each instantiated
// twice (right/left) through "$leg", and a CPG coupling population, wired through ports.
#include "evosun/core/blueprint.hpp"
#include "test_support.hpp"

namespace evosun::test {

// Leg module: angle sensor, CPG input port (alias), interneuron port (source), motor.
inline Genome make_leg_genome(double w) {
  Genome g;
  g.neurons = {{0, Role::Input, 0.0, "$leg1.angle", ""},
               {1, Role::Input, 0.0, "@cpg_$leg", ""},
               {2, Role::Hidden, 0.1, "@leg_$leg", ""},
               {3, Role::Output, -0.2, "$leg1.cmd", ""}};
  g.synapses = {{0, 3, w}, {1, 2, 2.0 * w}, {2, 3, 3.0 * w}, {2, 2, 0.5}};
  return g;
}

// CPG module: four source ports (ring oscillator) and four alias inputs from the legs.
inline Genome make_cpg_genome() {
  Genome g;
  const char* legs[] = {"rf", "lf", "rh", "lh"};
  for (std::uint32_t k = 0; k < 4; ++k) {
    g.neurons.push_back({10 + k, Role::Hidden, 0.0, std::string("@cpg_") + legs[k], ""});
    g.neurons.push_back({20 + k, Role::Input, 0.0, std::string("@leg_") + legs[k], ""});
  }
  for (std::uint32_t k = 0; k < 4; ++k) {
    g.synapses.push_back({10 + k, 10 + (k + 1) % 4, 1.5});  // ring
    g.synapses.push_back({20 + k, 10 + k, 0.25});           // feedback from the leg
  }
  return g;
}

inline Blueprint make_quadruped_blueprint() {
  return {{{"fore", "fore_r", {{"leg", "rf"}}},
           {"fore", "fore_l", {{"leg", "lf"}}},
           {"hind", "hind_r", {{"leg", "rh"}}},
           {"hind", "hind_l", {{"leg", "lh"}}},
           {"cpg", "cpg", {}}}};
}

}  // namespace evosun::test
