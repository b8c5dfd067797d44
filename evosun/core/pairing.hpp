#pragma once
// Partner choice for co-evolution (pagmo's topology idea): which individuals of the populations
// are evaluated together in one assembled controller (a group), and which of them the group's
// fitness is credited to. docs/ens3.md "Pairing".
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "evosun/core/population.hpp"

namespace evosun {

// Best:  one group per member of every population: the member (credited) together with the
//        partner of every other population (not credited). The partner is the best individual of
//        that population in the previous generation; in generation 0 its first member.
// Alternating: the groups of Best, but after a generation only one evolving population (not fully
//        frozen; round robin by generation) takes its new best as partner, the others keep theirs.
//        With Best, two populations that both change partner at once form a team nobody has
//        evaluated, and the co-evolution can lose a working gait in one generation; here every
//        partner team was evaluated together in the generation that chose it.
// Index: ISEE MIN/MAX_SYNC style: group k holds member k mod |p| of every population p, for
//        k = 0 .. max_p |p| - 1 (smaller populations cycle); every member is credited. A member
//        placed in several groups gets the mean of their fitness values.
enum class PairingPolicy : std::uint8_t { Best, Index, Alternating };

std::string_view pairing_name(PairingPolicy policy);                // "best", "index", "alternating"
std::optional<PairingPolicy> parse_pairing(std::string_view name);  // inverse

struct GroupMember {
  std::size_t population = 0;  // index into the populations
  IndividualId id = 0;
  bool credited = false;  // receives the group's fitness
  bool operator==(const GroupMember&) const = default;
};

using Group = std::vector<GroupMember>;  // one member per population, in population order

// `partners[p]` = id of population p's partner (used by Best only). Groups are ordered: Best by
// population then member order; Index by k.
std::vector<Group> make_groups(PairingPolicy policy, const std::vector<Population>& populations,
                               const std::vector<IndividualId>& partners);

}  // namespace evosun
