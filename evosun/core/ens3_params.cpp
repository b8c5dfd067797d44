#include "evosun/core/ens3_params.hpp"

#include <cmath>
#include <sstream>

namespace evosun {

std::string_view freeze_name(Freeze freeze) {
  switch (freeze) {
    case Freeze::None: return "none";
    case Freeze::Structure: return "structure";
    case Freeze::Full: return "full";
    case Freeze::Ports: return "ports";
  }
  return "?";
}

std::optional<Freeze> parse_freeze(std::string_view name) {
  for (Freeze f : {Freeze::None, Freeze::Structure, Freeze::Full, Freeze::Ports})
    if (freeze_name(f) == name) return f;
  return std::nullopt;
}

std::string_view port_wiring_name(PortWiring wiring) {
  switch (wiring) {
    case PortWiring::Open: return "open";
    case PortWiring::Interneuron: return "interneuron";
  }
  return "?";
}

std::optional<PortWiring> parse_port_wiring(std::string_view name) {
  for (PortWiring w : {PortWiring::Open, PortWiring::Interneuron})
    if (port_wiring_name(w) == name) return w;
  return std::nullopt;
}

std::string_view algorithm_name(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::Ens3: return "ens3";
    case Algorithm::Cmaes: return "cmaes";
  }
  return "?";
}

std::optional<Algorithm> parse_algorithm(std::string_view name) {
  for (Algorithm a : {Algorithm::Ens3, Algorithm::Cmaes})
    if (algorithm_name(a) == name) return a;
  return std::nullopt;
}

Ens3Params default_ens3_params() { return Ens3Params{}; }

namespace {

template <class T>
std::string field(std::string_view name, T value) {
  std::ostringstream out;
  out << name << " = " << value;
  return out.str();
}

void check_probability(std::vector<std::string>& errors, std::string_view name, double p) {
  if (!(p >= 0.0 && p <= 1.0)) errors.push_back(field(name, p) + ": must be a probability in [0, 1]");
}

void check_non_negative(std::vector<std::string>& errors, std::string_view name, double v) {
  if (!(std::isfinite(v) && v >= 0.0)) errors.push_back(field(name, v) + ": must be finite and >= 0");
}

void check_positive(std::vector<std::string>& errors, std::string_view name, double v) {
  if (!(std::isfinite(v) && v > 0.0)) errors.push_back(field(name, v) + ": must be finite and > 0");
}

}  // namespace

std::vector<std::string> validation_errors(const Ens3Params& p) {
  std::vector<std::string> errors;
  if (p.target_size < 1) errors.push_back(field("target_size", p.target_size) + ": must be >= 1");
  check_non_negative(errors, "gamma", p.gamma);
  if (!(p.fitness_memory >= 0.0 && p.fitness_memory < 1.0))
    errors.push_back(field("fitness_memory", p.fitness_memory) + ": must be in [0, 1)");
  if (p.min_size < 1) errors.push_back(field("min_size", p.min_size) + ": must be >= 1");
  // Removing the last offspring of an individual also removes the parent (size drops by 2), and
  // giving a first offspring to a non-surviving best adds 2, so the bounds need a gap of one.
  if (p.max_size < p.min_size + 1)
    errors.push_back(field("max_size", p.max_size) + ": must be >= min_size + 1 = " + std::to_string(p.min_size + 1));
  // N offspring need room next to at least one parent, and a lower bound above N + 1 would
  // force extra offspring every generation.
  if (p.target_size + 1 > p.max_size)
    errors.push_back(field("max_size", p.max_size) +
                     ": must be >= target_size + 1 = " + std::to_string(p.target_size + 1));
  if (p.min_size > p.target_size + 1)
    errors.push_back(field("min_size", p.min_size) +
                     ": must be <= target_size + 1 = " + std::to_string(p.target_size + 1));
  if (2 * p.keep_best > p.max_size)
    errors.push_back(field("keep_best", p.keep_best) +
                     ": each kept individual needs 2 places (itself + one offspring), "
                     "so 2 * keep_best must be <= max_size = " +
                     std::to_string(p.max_size));
  check_probability(errors, "p_insert_neuron", p.p_insert_neuron);
  check_probability(errors, "connectivity", p.connectivity);
  check_probability(errors, "p_insert_synapse", p.p_insert_synapse);
  check_probability(errors, "p_delete_neuron", p.p_delete_neuron);
  check_probability(errors, "p_delete_synapse", p.p_delete_synapse);
  check_probability(errors, "p_bias", p.p_bias);
  check_non_negative(errors, "sigma_bias", p.sigma_bias);
  check_positive(errors, "limit_bias", p.limit_bias);
  check_probability(errors, "p_weight", p.p_weight);
  check_non_negative(errors, "sigma_weight", p.sigma_weight);
  check_positive(errors, "limit_weight", p.limit_weight);
  check_positive(errors, "limit_port_weight", p.limit_port_weight);
  check_non_negative(errors, "cost_neuron", p.cost_neuron);
  check_non_negative(errors, "cost_synapse", p.cost_synapse);
  if (freeze_name(p.freeze) == "?")
    errors.push_back("freeze = " + std::to_string(static_cast<int>(p.freeze)) +
                     ": must be none, structure, full or ports");
  if (port_wiring_name(p.port_wiring) == "?")
    errors.push_back("port_wiring = " + std::to_string(static_cast<int>(p.port_wiring)) +
                     ": must be open or interneuron");
  if (algorithm_name(p.algorithm) == "?")
    errors.push_back("algorithm = " + std::to_string(static_cast<int>(p.algorithm)) + ": must be ens3 or cmaes");
  if (!(p.cmaes_sigma > 0.0 && p.cmaes_sigma <= 1.0))
    errors.push_back(field("cmaes_sigma", p.cmaes_sigma) + ": must be in (0, 1]");
  check_positive(errors, "cmaes_range", p.cmaes_range);
  if (p.algorithm == Algorithm::Cmaes) {
    if (p.target_size < 5)
      errors.push_back(field("target_size", p.target_size) + ": algorithm cmaes needs at least 5 candidates");
    if (p.freeze != Freeze::None)
      errors.push_back("freeze = " + std::string(freeze_name(p.freeze)) +
                       ": algorithm cmaes varies every weight and bias of a fixed structure: freeze must be none");
  }
  return errors;
}

}  // namespace evosun
