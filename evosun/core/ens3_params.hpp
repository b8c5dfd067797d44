#pragma once
// ENS3 parameters of one population (thesis 2.3.1; ISEE EvoSun's PopParam). Defaults are ISEE's
// constructor defaults (docs/ens3.md, parameter table; a test keeps table and code equal).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace evosun {

// How much variation a population undergoes.
//   None:      all operators (thesis: structure and parameter evolution).
//   Structure: weights and biases change, neurons and synapses are never inserted or deleted.
//   Full:      no variation and no selection: the members stay as they are (age + 1) and only
//              serve as partners of the other populations (e.g. a hand-designed CPG module).
//   Ports:     as Structure, but of the weights only those from the module's input ports change:
//              a module whose own wiring is fixed adapts its biases and what it hears from the
//              other modules (thesis 4.2.3: the CPG's weights stayed, its biases and the synapses
//              from the interneurons changed).
enum class Freeze : std::uint8_t { None, Structure, Full, Ports };

std::string_view freeze_name(Freeze freeze);                // "none", "structure", "full", "ports"
std::optional<Freeze> parse_freeze(std::string_view name);  // inverse of freeze_name

// What an INPUT port (a neuron named '@...' that stands for another module's neuron, see
// blueprint.hpp) may feed when variation adds synapses.
//   Open:        any neuron of the module (the CPG may drive a motor directly).
//   Interneuron: only the module's own HIDDEN ports, its interneuron (thesis 3.2, Fig. 3.3: each
//                leg module talks to the CPG through its one interneuron), so every synapse
//                between two modules of the assembled controller has an interneuron at one end.
enum class PortWiring : std::uint8_t { Open, Interneuron };

std::string_view port_wiring_name(PortWiring wiring);                // "open", "interneuron"
std::optional<PortWiring> parse_port_wiring(std::string_view name);  // inverse of port_wiring_name

// Which algorithm varies the population.
//   Ens3:  ENS3 (thesis 2.3.1): selection, reproduction, structure and parameter variation.
//   Cmaes: CMA-ES (pagmo2; evosun/core/cmaes_population.hpp) over every weight and bias of the
//          fixed start topology: target_size candidates a generation, drawn around a mean that
//          adapts, with its step size and covariance, to the fitness. Beyond the thesis, for
//          comparing the two on one experiment; the structure and the ENS3 selection and
//          variation parameters do not apply (costs do).
enum class Algorithm : std::uint8_t { Ens3, Cmaes };

std::string_view algorithm_name(Algorithm algorithm);             // "ens3", "cmaes"
std::optional<Algorithm> parse_algorithm(std::string_view name);  // inverse of algorithm_name

struct Ens3Params {
  // Selection (eq. for b_i in docs/ens3.md).
  std::size_t target_size = 50;  // N: expected number of offspring per generation (ISEE popSize)
  double gamma = 0.55;           // selection pressure (ISEE birthGamma); 0 = all equal
  // A parent is ranked by m * its remembered fitness + (1 - m) * this generation's (offspring by
  // theirs alone): one unlucky trial cannot throw out a controller that has worked for
  // generations. 0 = this generation only (ISEE). In [0, 1).
  double fitness_memory = 0.0;
  std::size_t keep_best = 1;  // the best `keep_best` always get >= 1 offspring (ISEE saveNBest)
  std::size_t min_size = 2;   // bounds on parents + offspring of the next generation
  std::size_t max_size = 200;
  // Structure variation, each a per-element probability.
  double p_insert_neuron = 0.2;     // per existing neuron
  double connectivity = 0.5;        // per candidate synapse of a new neuron
  double p_insert_synapse = 0.3;    // per ordered neuron pair without a synapse
  double p_delete_neuron = 0.4;     // per hidden neuron
  double p_delete_synapse = 0.6;    // per synapse
  std::size_t max_hidden = 100;     // limit on hidden neurons
  std::size_t max_synapses = 2000;  // limit on synapses
  // Parameter variation: per element probability, Gaussian step sigma, bound |value| <= limit.
  double p_bias = 0.4;
  double sigma_bias = 0.3;
  double limit_bias = 10.0;
  double p_weight = 0.9;
  double sigma_weight = 0.2;
  double limit_weight = 20.0;
  // A tighter bound for the weights of synapses from an input port (what a module hears from
  // another module): |weight| <= min(limit_weight, limit_port_weight). Lets a CPG with
  // freeze: ports adapt to the legs without the legs being able to stop its rhythm.
  double limit_port_weight = 20.0;
  // Costs: system fitness P = fitness - cost_neuron * hidden - cost_synapse * synapses.
  double cost_neuron = 2.5;
  double cost_synapse = 4.5;
  Freeze freeze = Freeze::None;
  PortWiring port_wiring = PortWiring::Open;
  Algorithm algorithm = Algorithm::Ens3;
  // CMA-ES (algorithm: cmaes): each parameter searches [start - range, start + range] (within its
  // limit), the first step is sigma of that width.
  double cmaes_sigma = 0.25;
  double cmaes_range = 1.0;

  bool operator==(const Ens3Params&) const = default;
};

Ens3Params default_ens3_params();

// One message per bad field, naming it (e.g. "p_bias = 1.5: must be a probability in [0, 1]").
// Empty means valid.
std::vector<std::string> validation_errors(const Ens3Params& params);

// Visits every field as f(name, field&) in declaration order, so adapters (YAML, docs test) can
// address fields by name without a second list that could drift. Field types: std::size_t,
// double, Freeze, PortWiring, Algorithm.
template <class P, class F>
void for_each_param(P& params, F&& f) {
  f("target_size", params.target_size);
  f("gamma", params.gamma);
  f("fitness_memory", params.fitness_memory);
  f("keep_best", params.keep_best);
  f("min_size", params.min_size);
  f("max_size", params.max_size);
  f("p_insert_neuron", params.p_insert_neuron);
  f("connectivity", params.connectivity);
  f("p_insert_synapse", params.p_insert_synapse);
  f("p_delete_neuron", params.p_delete_neuron);
  f("p_delete_synapse", params.p_delete_synapse);
  f("max_hidden", params.max_hidden);
  f("max_synapses", params.max_synapses);
  f("p_bias", params.p_bias);
  f("sigma_bias", params.sigma_bias);
  f("limit_bias", params.limit_bias);
  f("p_weight", params.p_weight);
  f("sigma_weight", params.sigma_weight);
  f("limit_weight", params.limit_weight);
  f("limit_port_weight", params.limit_port_weight);
  f("cost_neuron", params.cost_neuron);
  f("cost_synapse", params.cost_synapse);
  f("freeze", params.freeze);
  f("port_wiring", params.port_wiring);
  f("algorithm", params.algorithm);
  f("cmaes_sigma", params.cmaes_sigma);
  f("cmaes_range", params.cmaes_range);
}

}  // namespace evosun
