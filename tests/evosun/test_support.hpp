#pragma once
// Shared fixtures of the evosun tests: small genomes, an independent invariant check, and a naive
// eq. 2.1 network step for synthetic fitness functions.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "evosun/core/genome.hpp"

namespace evosun::test {

using hinton::Neuron;
using hinton::Role;
using hinton::Synapse;

// Inputs get ids 0..n_in-1 and names "in<k>", outputs follow with names "out<k>".
inline Genome make_genome(int n_in, int n_out) {
  Genome g;
  std::uint32_t id = 0;
  for (int k = 0; k < n_in; ++k) g.neurons.push_back({id++, Role::Input, 0.0, "in" + std::to_string(k), ""});
  for (int k = 0; k < n_out; ++k) g.neurons.push_back({id++, Role::Output, 0.0, "out" + std::to_string(k), ""});
  return g;
}

// A genome with hidden neurons and a dense set of synapses (every allowed pair), weights w.
inline Genome make_dense_genome(int n_in, int n_hidden, int n_out, double w) {
  Genome g = make_genome(n_in, n_out);
  std::uint32_t id = static_cast<std::uint32_t>(n_in + n_out);
  for (int k = 0; k < n_hidden; ++k) g.neurons.push_back({id++, Role::Hidden, 0.0, "", ""});
  for (const auto& s : g.neurons)
    for (const auto& t : g.neurons)
      if (t.role != Role::Input) g.synapses.push_back({s.id, t.id, w});
  return g;
}

// The structural invariants every varied genome must keep, checked independently of the core:
// unique ids, endpoints exist, no synapse into an input (hence no input self-loop), no duplicate
// pairs, and `reference`'s INPUT/OUTPUT neurons unchanged and in place.
inline std::vector<std::string> invariant_errors(const Genome& g, const Genome& reference) {
  std::vector<std::string> errors;
  std::map<std::uint32_t, Role> roles;
  for (const auto& n : g.neurons)
    if (!roles.emplace(n.id, n.role).second) errors.push_back("duplicate id " + std::to_string(n.id));
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (const auto& s : g.synapses) {
    if (!roles.contains(s.source) || !roles.contains(s.target))
      errors.push_back("dangling synapse");
    else if (roles[s.target] == Role::Input)
      errors.push_back("synapse into input " + std::to_string(s.target));
    if (!pairs.emplace(s.source, s.target).second) errors.push_back("duplicate synapse");
  }
  std::vector<Neuron> io, io_ref;
  for (const auto& n : g.neurons)
    if (n.role != Role::Hidden) io.push_back(n);
  for (const auto& n : reference.neurons)
    if (n.role != Role::Hidden) io_ref.push_back(n);
  // Biases of outputs may change; ids, roles and names may not.
  if (io.size() != io_ref.size()) errors.push_back("input/output neurons added or removed");
  for (std::size_t i = 0; i < std::min(io.size(), io_ref.size()); ++i)
    if (io[i].id != io_ref[i].id || io[i].role != io_ref[i].role || io[i].name != io_ref[i].name)
      errors.push_back("input/output neuron changed");
  return errors;
}

// Naive eq. 2.1/2.2: a_i(t+1) = bias_i + sum_j w_ij o_j(t); o = tanh(a), inputs are buffers.
class NaiveNet {
 public:
  explicit NaiveNet(const Genome& g) : g_(g) {
    for (std::size_t i = 0; i < g.neurons.size(); ++i) index_[g.neurons[i].id] = i;
    out_.assign(g.neurons.size(), 0.0);
  }
  // Sets the inputs (by name), advances one step, returns the new output of neuron `name`.
  double step(const std::map<std::string, double>& inputs, const std::string& output) {
    std::vector<double> a(out_.size(), 0.0);
    for (std::size_t i = 0; i < g_.neurons.size(); ++i) a[i] = g_.neurons[i].bias;
    for (const auto& s : g_.synapses) a[index_.at(s.target)] += s.weight * out_[index_.at(s.source)];
    for (std::size_t i = 0; i < g_.neurons.size(); ++i) {
      const auto& n = g_.neurons[i];
      out_[i] = n.role == Role::Input ? (inputs.contains(n.name) ? inputs.at(n.name) : 0.0) : std::tanh(a[i]);
    }
    for (std::size_t i = 0; i < g_.neurons.size(); ++i)
      if (g_.neurons[i].name == output) return out_[i];
    return 0.0;
  }

 private:
  const Genome& g_;
  std::map<std::uint32_t, std::size_t> index_;
  std::vector<double> out_;
};

}  // namespace evosun::test
