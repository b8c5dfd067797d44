#pragma once
// Co-evolution (thesis 3.2): a Blueprint says how one individual of each population is wired into
// the full controller. docs/ens3.md "Co-evolution" is the contract; in short:
//  * an Instance places one population's genome; a genome may be placed several times (the
//    contralateral legs share one network), each with its own name substitutions;
//  * "$key" (longest key of the instance's substitutions matching at that point) or "${key}" in a
//    neuron name is replaced by the value; "$$" is a literal '$'; any other '$' is an error;
//  * a neuron whose name starts with '@' (before and after substitution) is a port. A HIDDEN/OUTPUT port is the
//    source; an INPUT port is an alias of the source port of the same name in another instance:
//    it disappears and its outgoing synapses start at the source neuron instead;
//  * assembled ids are 0, 1, 2, ... in instance order, then neuron order (aliases skipped); each
//    assembled neuron's `module` is its instance name.
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "evosun/core/genome.hpp"

namespace evosun {

struct Instance {
  std::string population;                            // which population supplies the genome
  std::string name;                                  // unique; becomes the `module` of the instance's neurons
  std::map<std::string, std::string> substitutions;  // key -> value for "$key" in neuron names
  bool operator==(const Instance&) const = default;
};

struct Blueprint {
  std::vector<Instance> instances;
  bool operator==(const Blueprint&) const = default;
};

// A blueprint with one instance per population, named after the population, no substitutions
// (the plain case: one population = the whole controller).
Blueprint one_instance_per_population(const std::vector<std::string>& population_names);

// Problems of the blueprint itself against the population names (empty = fine): at least one
// instance, instance names non-empty and unique, known populations, every population used,
// substitution keys made of [A-Za-z0-9_] and non-empty.
std::vector<std::string> blueprint_errors(const Blueprint& blueprint, const std::vector<std::string>& population_names);

// Thrown by substitute() and assemble() for anything that keeps the controller from being built.
struct AssemblyError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

std::string substitute(std::string_view text, const std::map<std::string, std::string>& substitutions);

// Genomes by population name; every population of the blueprint must be present.
using GenomesByPopulation = std::map<std::string, const Genome*, std::less<>>;

// The assembled controller. Throws AssemblyError for: a missing genome, a bad placeholder, an
// unresolved port, a port with two sources, a port aliased to its own instance, the same input
// port twice in one instance, INPUT/OUTPUT neurons without a name, or two INPUT (or two OUTPUT)
// neurons with the same channel name after substitution.
Genome assemble(const Blueprint& blueprint, const GenomesByPopulation& genomes);

}  // namespace evosun
