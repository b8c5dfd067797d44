#include "isee/analysis/simplify.hpp"

#include <algorithm>
#include <set>

namespace isee::analysis {
namespace {

hinton::NetSpec without(const hinton::NetSpec& net, const std::set<std::uint32_t>& ids) {
  auto out = net;
  std::erase_if(out.neurons, [&](const hinton::Neuron& n) { return ids.count(n.id) > 0; });
  std::erase_if(out.synapses, [&](const hinton::Synapse& s) { return ids.count(s.source) || ids.count(s.target); });
  return out;
}

}  // namespace

hinton::NetSpec remove_dead_ends(const hinton::NetSpec& net, std::size_t& removed) {
  auto cur = net;
  for (;;) {
    std::set<std::uint32_t> dead;
    for (const auto& n : cur.neurons) {
      if (n.role != hinton::Role::Hidden) continue;
      const bool feeds_other = std::any_of(cur.synapses.begin(), cur.synapses.end(), [&](const hinton::Synapse& s) {
        return s.source == n.id && s.target != n.id;
      });
      if (!feeds_other) dead.insert(n.id);
    }
    if (dead.empty()) return cur;
    removed += dead.size();
    cur = without(cur, dead);
  }
}

hinton::NetSpec remove_silent(const hinton::NetSpec& net, const std::map<std::uint32_t, Activity>& activity,
                              double threshold, std::size_t& removed) {
  std::set<std::uint32_t> silent;
  for (const auto& n : net.neurons) {
    if (n.role != hinton::Role::Hidden) continue;
    const auto it = activity.find(n.id);
    if (it != activity.end() && it->second.max_abs_output < threshold) silent.insert(n.id);
  }
  removed += silent.size();
  return without(net, silent);
}

hinton::NetSpec shorten_paths(const hinton::NetSpec& net, const std::map<std::uint32_t, Activity>& activity,
                              double linear_limit, std::size_t& replaced) {
  auto cur = net;
  for (const auto& n : net.neurons) {
    if (n.role != hinton::Role::Hidden || n.bias != 0.0) continue;
    const auto act = activity.find(n.id);
    if (act == activity.end() || act->second.max_abs_activation >= linear_limit) continue;
    std::vector<hinton::Synapse> in, out;
    bool self = false;
    for (const auto& s : cur.synapses) {
      if (s.source == n.id && s.target == n.id)
        self = true;
      else if (s.target == n.id)
        in.push_back(s);
      else if (s.source == n.id)
        out.push_back(s);
    }
    if (self || in.size() != 1 || out.size() != 1) continue;
    const auto a = in[0].source, b = out[0].target;
    if (a == n.id || b == n.id) continue;
    const double w = in[0].weight * out[0].weight;
    cur = without(cur, {n.id});
    auto existing = std::find_if(cur.synapses.begin(), cur.synapses.end(),
                                 [&](const hinton::Synapse& s) { return s.source == a && s.target == b; });
    if (existing != cur.synapses.end())
      existing->weight += w;
    else
      cur.synapses.push_back({a, b, w});
    ++replaced;
  }
  return cur;
}

hinton::NetSpec simplify(const hinton::NetSpec& net, const std::map<std::uint32_t, Activity>& activity,
                         const SimplifyOptions& o, SimplifyCounts& c) {
  auto cur = net;
  for (;;) {
    const auto before = c.dead_ends + c.silent + c.short_cuts;
    cur = remove_dead_ends(cur, c.dead_ends);
    cur = remove_silent(cur, activity, o.silent_threshold, c.silent);
    cur = shorten_paths(cur, activity, o.linear_limit, c.short_cuts);
    if (c.dead_ends + c.silent + c.short_cuts == before) return cur;
  }
}

}  // namespace isee::analysis
