#include "evosun/core/pairing.hpp"

#include <algorithm>
#include <stdexcept>

namespace evosun {

std::string_view pairing_name(PairingPolicy policy) {
  switch (policy) {
    case PairingPolicy::Best: return "best";
    case PairingPolicy::Index: return "index";
    case PairingPolicy::Alternating: return "alternating";
  }
  return "?";
}

std::optional<PairingPolicy> parse_pairing(std::string_view name) {
  for (PairingPolicy p : {PairingPolicy::Best, PairingPolicy::Index, PairingPolicy::Alternating})
    if (pairing_name(p) == name) return p;
  return std::nullopt;
}

std::vector<Group> make_groups(PairingPolicy policy, const std::vector<Population>& populations,
                               const std::vector<IndividualId>& partners) {
  std::vector<Group> groups;
  const std::size_t n_pop = populations.size();
  for (const auto& pop : populations)
    if (pop.members.empty()) throw std::logic_error("make_groups: population '" + pop.name + "' is empty");
  if (policy == PairingPolicy::Best || policy == PairingPolicy::Alternating) {
    for (std::size_t p = 0; p < n_pop; ++p) {
      for (const auto& member : populations[p].members) {
        Group group;
        for (std::size_t q = 0; q < n_pop; ++q)
          group.push_back(q == p ? GroupMember{p, member.id, true} : GroupMember{q, partners.at(q), false});
        groups.push_back(std::move(group));
      }
    }
    return groups;
  }
  std::size_t n_groups = 0;
  for (const auto& pop : populations) n_groups = std::max(n_groups, pop.members.size());
  for (std::size_t k = 0; k < n_groups; ++k) {
    Group group;
    for (std::size_t p = 0; p < n_pop; ++p) {
      const auto& members = populations[p].members;
      group.push_back({p, members[k % members.size()].id, true});
    }
    groups.push_back(std::move(group));
  }
  return groups;
}

}  // namespace evosun
