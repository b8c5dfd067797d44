#pragma once
// The three reductions of thesis 4.1.1, as pure functions of a network and the activity observed
// while it walked:
//  1. dead ends: hidden neurons whose output reaches no other neuron, removed recursively;
//  2. silent neurons: hidden neurons whose output stayed within |o| < threshold, removed with
//     their synapses (their contribution was below the threshold anyway);
//  3. short cuts (Fig. 4.1): a hidden neuron H with one incoming synapse (A -> H, w1), one outgoing
//     (H -> B, w2), no self-loop, zero bias and an activation that stayed in tanh's linear range is
//     replaced by the synapse A -> B with weight w1 * w2 (added to an existing A -> B).
#include <cstdint>
#include <map>

#include "hinton/core/net_spec.hpp"

namespace isee::analysis {

struct Activity {
  double max_abs_output = 0;      // max |o| observed
  double max_abs_activation = 0;  // max |a| observed
};

struct SimplifyOptions {
  double silent_threshold = 0.01;  // thesis: |o| < 0.01
  double linear_limit = 0.2;       // |a| below this counts as linear (tanh(a) within 1.4% of a)
};

struct SimplifyCounts {
  std::size_t dead_ends = 0, silent = 0, short_cuts = 0;
};

hinton::NetSpec remove_dead_ends(const hinton::NetSpec& net, std::size_t& removed);
hinton::NetSpec remove_silent(const hinton::NetSpec& net, const std::map<std::uint32_t, Activity>& activity,
                              double threshold, std::size_t& removed);
hinton::NetSpec shorten_paths(const hinton::NetSpec& net, const std::map<std::uint32_t, Activity>& activity,
                              double linear_limit, std::size_t& replaced);

// All three, repeated until nothing changes.
hinton::NetSpec simplify(const hinton::NetSpec& net, const std::map<std::uint32_t, Activity>& activity,
                         const SimplifyOptions& options, SimplifyCounts& counts);

}  // namespace isee::analysis
