#include <catch2/catch.hpp>

#include <cmath>

#include "evosun/core/variation.hpp"
#include "test_support.hpp"

using namespace evosun;
using namespace evosun::test;

namespace {

// All probabilities 0: each test switches on the operator it looks at.
Ens3Params quiet_params() {
  Ens3Params p = default_ens3_params();
  p.p_insert_neuron = p.p_insert_synapse = p.p_delete_neuron = p.p_delete_synapse = 0.0;
  p.p_bias = p.p_weight = 0.0;
  return p;
}

// Binomial tolerance: 5 standard deviations of a count with n draws at probability p.
double tolerance(double n, double p) { return 5.0 * std::sqrt(n * p * (1.0 - p)) + 1.0; }

}  // namespace

TEST_CASE("reflect_toward_zero keeps values within the limit", "[evosun][variation]") {
  CHECK(reflect_toward_zero(1.0, 0.5, 20.0) == 1.5);
  CHECK(reflect_toward_zero(19.0, 2.0, 20.0) == 17.0);  // crosses +limit: step taken toward zero
  CHECK(reflect_toward_zero(19.0, -2.0, 20.0) == 17.0);
  CHECK(reflect_toward_zero(-19.0, -2.0, 20.0) == -17.0);  // symmetric (no ISEE bias bug: not +limit)
  CHECK(reflect_toward_zero(-19.0, 2.0, 20.0) == -17.0);
  CHECK(reflect_toward_zero(5.0, 40.0, 20.0) == -20.0);  // huge step: clamped at the other bound
  CHECK(reflect_toward_zero(-5.0, -40.0, 20.0) == 20.0);
  CHECK(reflect_toward_zero(19.5, 0.5, 20.0) == 19.0);  // reaching the bound exactly reflects too
}

TEST_CASE("weight and bias mutation: probability 0 never, 1 always, rate p on average", "[evosun][variation]") {
  const Genome base = make_dense_genome(3, 4, 2, 0.5);
  Ens3Params p = quiet_params();
  isee::Rng rng(1);
  Genome g = base;
  mutate_weights(g, p, rng);
  mutate_biases(g, p, rng);
  CHECK(g == base);

  p.p_weight = 1.0;
  p.p_bias = 1.0;
  mutate_weights(g, p, rng);
  mutate_biases(g, p, rng);
  for (std::size_t i = 0; i < g.synapses.size(); ++i) CHECK(g.synapses[i].weight != base.synapses[i].weight);
  for (const auto& n : g.neurons) {
    if (n.role == Role::Input)
      CHECK(n.bias == 0.0);  // inputs are buffers: never a bias
    else
      CHECK(n.bias != 0.0);
  }

  p.p_weight = 0.3;
  p.p_bias = 0.7;
  std::size_t changed_w = 0, changed_b = 0, n_w = 0, n_b = 0;
  for (int draw = 0; draw < 400; ++draw) {
    Genome h = base;
    isee::Rng r(1000 + draw);
    mutate_weights(h, p, r);
    mutate_biases(h, p, r);
    for (std::size_t i = 0; i < h.synapses.size(); ++i, ++n_w)
      changed_w += h.synapses[i].weight != base.synapses[i].weight;
    for (std::size_t i = 0; i < h.neurons.size(); ++i)
      if (h.neurons[i].role != Role::Input) ++n_b, changed_b += h.neurons[i].bias != 0.0;
  }
  CHECK(std::abs(double(changed_w) - 0.3 * n_w) < tolerance(n_w, 0.3));
  CHECK(std::abs(double(changed_b) - 0.7 * n_b) < tolerance(n_b, 0.7));
}

TEST_CASE("weight and bias mutation: steps have sigma and never leave the limits", "[evosun][variation]") {
  Ens3Params p = quiet_params();
  p.p_weight = p.p_bias = 1.0;
  p.sigma_weight = 0.2;
  Genome g = make_dense_genome(2, 2, 1, 0.0);
  isee::Rng rng(7);
  double sum2 = 0.0;
  std::size_t n = 0;
  for (int draw = 0; draw < 200; ++draw) {
    Genome h = g;
    mutate_weights(h, p, rng);
    for (const auto& s : h.synapses) sum2 += s.weight * s.weight, ++n;
  }
  CHECK(std::sqrt(sum2 / n) == Approx(0.2).epsilon(0.05));

  p.sigma_weight = 3.0;
  p.sigma_bias = 3.0;
  p.limit_weight = 2.0;
  p.limit_bias = 1.0;
  for (int round = 0; round < 300; ++round) {
    mutate_weights(g, p, rng);
    mutate_biases(g, p, rng);
    for (const auto& s : g.synapses) REQUIRE(std::abs(s.weight) <= 2.0);
    for (const auto& nn : g.neurons) REQUIRE(std::abs(nn.bias) <= 1.0);
  }
}

TEST_CASE("insert_synapses: pairs without a synapse, never into inputs, limit respected", "[evosun][variation]") {
  const Genome base = make_genome(3, 2);  // 5 neurons, 2 outputs: 5 * 2 allowed pairs
  Ens3Params p = quiet_params();
  isee::Rng rng(3);
  Genome g = base;
  insert_synapses(g, p, rng);
  CHECK(g.synapses.empty());

  p.p_insert_synapse = 1.0;
  insert_synapses(g, p, rng);
  CHECK(g.synapses.size() == 10);  // every allowed pair, including output self-loops
  CHECK(invariant_errors(g, base).empty());
  for (const auto& s : g.synapses) CHECK(std::abs(s.weight) <= p.limit_weight);
  insert_synapses(g, p, rng);  // nothing left to insert: no duplicates
  CHECK(g.synapses.size() == 10);
  CHECK(invariant_errors(g, base).empty());

  p.max_synapses = 4;
  Genome limited = base;
  insert_synapses(limited, p, rng);
  CHECK(limited.synapses.size() == 4);

  p.max_synapses = 1000;
  p.p_insert_synapse = 0.25;
  std::size_t inserted = 0;
  for (int draw = 0; draw < 500; ++draw) {
    Genome h = base;
    isee::Rng r(50 + draw);
    insert_synapses(h, p, r);
    inserted += h.synapses.size();
    REQUIRE(invariant_errors(h, base).empty());
  }
  CHECK(std::abs(double(inserted) - 0.25 * 5000) < tolerance(5000, 0.25));
}

TEST_CASE("insert_neurons: connected hidden neurons with fresh ids, limits respected", "[evosun][variation]") {
  const Genome base = make_genome(2, 2);
  Ens3Params p = quiet_params();
  isee::Rng rng(11);
  Genome g = base;
  insert_neurons(g, p, rng);
  CHECK(g == base);

  p.p_insert_neuron = 1.0;
  p.connectivity = 1.0;
  insert_neurons(g, p, rng);  // 4 trials on 4 neurons, all kept
  CHECK(count_hidden(g) == 4);
  CHECK(invariant_errors(g, base).empty());
  std::set<std::uint32_t> ids;
  for (const auto& n : g.neurons) ids.insert(n.id);
  CHECK(ids.size() == g.neurons.size());
  for (const auto& n : g.neurons)
    if (n.role == Role::Hidden) CHECK((n.bias == 0.0 && n.name.empty()));
  // The first new neuron (id 4) got every synapse: from the 4 old neurons, a self-loop, and to
  // the 2 outputs; later ones also connect to the hidden neurons before them.
  std::size_t into4 = 0, from4 = 0;
  for (const auto& s : g.synapses) into4 += s.target == 4, from4 += s.source == 4;
  CHECK(into4 == 4 + 1 + 3);  // 4 old + self + from the 3 later hidden neurons
  CHECK(from4 == 1 + 2 + 3);  // self + 2 outputs + to the 3 later hidden neurons

  p.max_hidden = 3;
  Genome capped = base;
  for (int round = 0; round < 5; ++round) insert_neurons(capped, p, rng);
  CHECK(count_hidden(capped) == 3);

  p.max_hidden = 100;
  p.max_synapses = 12;
  for (int round = 0; round < 5; ++round) {
    Genome h = base;
    isee::Rng r(90 + round);
    insert_neurons(h, p, r);
    REQUIRE(h.synapses.size() <= 12);
    REQUIRE(invariant_errors(h, base).empty());
  }
}

TEST_CASE("insert_neurons: a neuron without input or output other than a self-loop is removed", "[evosun][variation]") {
  const Genome base = make_genome(2, 1);
  Ens3Params p = quiet_params();
  p.p_insert_neuron = 1.0;
  p.connectivity = 0.3;
  std::size_t kept = 0;
  for (int draw = 0; draw < 300; ++draw) {
    Genome g = base;
    isee::Rng rng(500 + draw);
    insert_neurons(g, p, rng);
    REQUIRE(invariant_errors(g, base).empty());
    for (const auto& n : g.neurons) {
      if (n.role != Role::Hidden) continue;
      ++kept;
      bool in = false, out = false;
      for (const auto& s : g.synapses) {
        in |= s.target == n.id && s.source != n.id;
        out |= s.source == n.id && s.target != n.id;
      }
      REQUIRE((in && out));
    }
  }
  CHECK(kept > 0);

  // connectivity 0: every new neuron is unconnected and removed again.
  p.connectivity = 0.0;
  Genome g = base;
  isee::Rng rng(1);
  insert_neurons(g, p, rng);
  CHECK(g == base);
}

TEST_CASE("delete_synapses removes at rate p and then the isolated hidden neurons", "[evosun][variation]") {
  const Genome base = make_dense_genome(2, 3, 2, 0.1);
  Ens3Params p = quiet_params();
  isee::Rng rng(5);
  Genome g = base;
  delete_synapses(g, p, rng);
  CHECK(g == base);

  p.p_delete_synapse = 1.0;
  delete_synapses(g, p, rng);
  CHECK(g.synapses.empty());
  CHECK(count_hidden(g) == 0);   // isolated now
  CHECK(g.neurons.size() == 4);  // inputs and outputs stay

  p.p_delete_synapse = 0.4;
  std::size_t removed = 0, total = 0;
  for (int draw = 0; draw < 200; ++draw) {
    Genome h = base;
    isee::Rng r(300 + draw);
    delete_synapses(h, p, r);
    removed += base.synapses.size() - h.synapses.size();
    total += base.synapses.size();
    REQUIRE(invariant_errors(h, base).empty());
  }
  CHECK(std::abs(double(removed) - 0.4 * total) < tolerance(total, 0.4));

  // A hidden neuron with only a self-loop left counts as isolated.
  Genome loop = make_genome(1, 1);
  loop.neurons.push_back({7, Role::Hidden, 0.0, "", ""});
  loop.synapses = {{7, 7, 1.0}, {0, 1, 1.0}};
  remove_isolated_hidden(loop);
  CHECK(count_hidden(loop) == 0);
  CHECK(loop.synapses.size() == 1);
}

TEST_CASE("delete_neurons removes hidden neurons with their synapses only", "[evosun][variation]") {
  const Genome base = make_dense_genome(2, 5, 2, 0.1);
  Ens3Params p = quiet_params();
  isee::Rng rng(9);
  Genome g = base;
  delete_neurons(g, p, rng);
  CHECK(g == base);
  p.p_delete_neuron = 1.0;
  delete_neurons(g, p, rng);
  CHECK(count_hidden(g) == 0);
  CHECK(g.synapses.size() == 4 * 2);  // the dense synapses among 2 inputs + 2 outputs into outputs
  CHECK(invariant_errors(g, base).empty());

  p.p_delete_neuron = 0.5;
  std::size_t removed = 0;
  for (int draw = 0; draw < 400; ++draw) {
    Genome h = base;
    isee::Rng r(700 + draw);
    delete_neurons(h, p, r);
    removed += 5 - count_hidden(h);
  }
  CHECK(std::abs(double(removed) - 0.5 * 2000) < tolerance(2000, 0.5));
}

TEST_CASE("vary: deterministic per seed, freeze modes, invariants over long chains", "[evosun][variation]") {
  const Genome base = make_genome(3, 2);
  const Ens3Params p = default_ens3_params();
  auto varied = [&](std::uint64_t seed, const Ens3Params& params) {
    Genome g = base;
    for (int round = 0; round < 20; ++round) {
      isee::Rng rng(isee::derive_seed(seed, {std::uint64_t(round)}));
      vary(g, params, rng);
    }
    return g;
  };
  CHECK(varied(1, p) == varied(1, p));
  CHECK(varied(1, p) != varied(2, p));

  Ens3Params full = p;
  full.freeze = Freeze::Full;
  CHECK(varied(3, full) == base);

  Ens3Params structure = p;
  structure.freeze = Freeze::Structure;
  const Genome dense = make_dense_genome(2, 3, 2, 0.5);
  Genome g = dense;
  isee::Rng rng(4);
  vary(g, structure, rng);
  CHECK(g.neurons.size() == dense.neurons.size());
  REQUIRE(g.synapses.size() == dense.synapses.size());
  for (std::size_t i = 0; i < g.synapses.size(); ++i) {
    CHECK(g.synapses[i].source == dense.synapses[i].source);
    CHECK(g.synapses[i].target == dense.synapses[i].target);
  }
  CHECK(g != dense);  // weights and biases did change

  Ens3Params tight = p;
  tight.max_hidden = 4;
  tight.max_synapses = 15;
  tight.p_delete_neuron = 0.05;
  tight.p_delete_synapse = 0.05;
  Genome chain = base;
  for (int round = 0; round < 300; ++round) {
    isee::Rng r(isee::derive_seed(77, {std::uint64_t(round)}));
    vary(chain, tight, r);
    REQUIRE(count_hidden(chain) <= 4);
    REQUIRE(chain.synapses.size() <= 15);
    REQUIRE(invariant_errors(chain, base).empty());
    REQUIRE(genome_errors(chain).empty());
  }
}

TEST_CASE("port neurons are never deleted by variation", "[evosun][variation]") {
  Genome g = make_genome(1, 1);
  g.neurons.push_back({5, Role::Hidden, 0.0, "@drive", ""});  // isolated port
  g.neurons.push_back({6, Role::Hidden, 0.0, "", ""});        // isolated plain hidden neuron
  g.synapses = {{5, 1, 1.0}, {0, 6, 1.0}, {6, 1, 1.0}};
  Ens3Params p = quiet_params();
  p.p_delete_synapse = 1.0;
  p.p_delete_neuron = 1.0;
  isee::Rng rng(2);
  delete_synapses(g, p, rng);
  CHECK(g.synapses.empty());
  REQUIRE(g.neurons.size() == 3);
  CHECK(g.neurons.back().name == "@drive");
  delete_neurons(g, p, rng);
  CHECK(g.neurons.size() == 3);
}

TEST_CASE("insert_neurons: trial rate p_insert_neuron and synapse rate connectivity", "[evosun][variation]") {
  const Genome base = make_genome(3, 2);  // 5 neurons: 5 trials per call
  Ens3Params p = quiet_params();
  p.p_insert_neuron = 0.3;
  p.connectivity = 1.0;  // every inserted neuron is kept, so hidden count = successful trials
  std::size_t inserted = 0;
  for (int draw = 0; draw < 400; ++draw) {
    Genome g = base;
    isee::Rng rng(900 + draw);
    insert_neurons(g, p, rng);
    inserted += count_hidden(g);
  }
  CHECK(std::abs(double(inserted) - 0.3 * 2000) < tolerance(2000, 0.3));

  // 2 inputs + 2 outputs, p = 1, at most one hidden neuron: the kept neuron's candidates are
  // 4 incoming + self-loop + 2 outgoing, each with prob connectivity.
  p.p_insert_neuron = 1.0;
  p.connectivity = 0.6;
  p.max_hidden = 1;
  std::size_t synapses = 0, kept = 0;
  for (int draw = 0; draw < 1000; ++draw) {
    Genome g = make_genome(2, 2);
    isee::Rng rng(5000 + draw);
    insert_neurons(g, p, rng);
    if (count_hidden(g) == 1) ++kept, synapses += g.synapses.size();
  }
  // A neuron is kept with >= 1 of the 4 inputs and >= 1 of the 2 outputs: q = (1 - 0.4^4)(1 - 0.4^2);
  // a removed one leaves room, so the 4 trials retry: P(one hidden neuron) = 1 - (1 - q)^4.
  const double q = (1 - std::pow(0.4, 4)) * (1 - std::pow(0.4, 2));
  const double p_kept = 1 - std::pow(1 - q, 4);
  CHECK(std::abs(double(kept) - 1000 * p_kept) < tolerance(1000, p_kept));
  // E[synapses | kept] = E[in | in >= 1] + 0.6 + E[out | out >= 1].
  const double expected = 4 * 0.6 / (1 - std::pow(0.4, 4)) + 0.6 + 2 * 0.6 / (1 - std::pow(0.4, 2));
  CHECK(double(synapses) / kept == Approx(expected).epsilon(0.05));
}

namespace {

// A leg module as the thesis draws it: a sensor, the CPG's port (an INPUT alias), the leg's
// interneuron (a HIDDEN port), a plain hidden neuron and a motor.
Genome leg_module() {
  Genome g;
  g.neurons = {{0, Role::Input, 0.0, "rf1.angle", ""},
               {1, Role::Input, 0.0, "@cpg_rf", ""},
               {2, Role::Hidden, 0.0, "@leg_rf", ""},
               {3, Role::Hidden, 0.0, "", ""},
               {4, Role::Output, 0.0, "rf1.cmd", ""}};
  g.synapses = {{1, 2, 1.0}, {2, 3, 1.0}, {3, 4, 1.0}};
  return g;
}

}  // namespace

TEST_CASE("port_wiring interneuron: an input port feeds only the module's interneuron, whatever variation adds",
          "[evosun][variation][ports]") {
  Ens3Params p = default_ens3_params();
  p.p_insert_neuron = 0.5;
  p.p_insert_synapse = 0.5;
  p.connectivity = 0.8;
  p.p_delete_neuron = p.p_delete_synapse = 0.05;
  p.cost_neuron = p.cost_synapse = 0.0;
  p.port_wiring = PortWiring::Interneuron;
  CHECK(start_genome_errors(leg_module(), p).empty());
  // Open wiring reaches the motor and plain neurons from the port within a few rounds; the rule never does.
  bool open_reached_others = false;
  for (PortWiring wiring : {PortWiring::Open, PortWiring::Interneuron}) {
    p.port_wiring = wiring;
    Genome g = leg_module();
    for (int round = 0; round < 200; ++round) {
      isee::Rng rng(isee::derive_seed(5, {std::uint64_t(round)}));
      vary(g, p, rng);
      REQUIRE(genome_errors(g).empty());
      for (const auto& s : g.synapses) {
        if (s.source != 1) continue;
        const bool to_interneuron = s.target == 2;
        if (wiring == PortWiring::Interneuron) REQUIRE(to_interneuron);
        if (wiring == PortWiring::Open && !to_interneuron) open_reached_others = true;
      }
    }
    CHECK(start_genome_errors(g, p).empty());
  }
  CHECK(open_reached_others);
}

TEST_CASE("port_wiring interneuron: a start network that breaks the rule is refused, naming the synapse",
          "[evosun][variation][ports][errors]") {
  Genome g = leg_module();
  g.synapses.push_back({1, 4, 0.5});  // the CPG straight to the motor
  Ens3Params p = default_ens3_params();
  CHECK(start_genome_errors(g, p).empty());  // open wiring: fine
  p.port_wiring = PortWiring::Interneuron;
  const auto errors = start_genome_errors(g, p);
  REQUIRE(errors.size() == 1);
  CHECK_THAT(errors[0], Catch::Contains("synapse 1 (@cpg_rf) -> 4") && Catch::Contains("port_wiring = interneuron"));
  // Sensors may feed anything, and the interneuron may feed anything.
  CHECK(may_connect(g.neurons[0], g.neurons[4], PortWiring::Interneuron));
  CHECK(may_connect(g.neurons[2], g.neurons[4], PortWiring::Interneuron));
  CHECK_FALSE(may_connect(g.neurons[1], g.neurons[3], PortWiring::Interneuron));
  CHECK(may_connect(g.neurons[1], g.neurons[2], PortWiring::Interneuron));
}

namespace {

// A CPG module: two oscillator neurons (hidden ports) with their own synapses, and two input
// ports (the legs' interneurons) feeding them.
Genome cpg_module() {
  Genome cpg;
  cpg.neurons = {{0, Role::Hidden, 0.01, "@cpg_rf", ""},
                 {1, Role::Hidden, 0.0, "@cpg_lh", ""},
                 {2, Role::Input, 0.0, "@leg_rf", ""},
                 {3, Role::Input, 0.0, "@leg_lh", ""}};
  cpg.synapses = {{0, 0, 1.04}, {1, 0, 0.14}, {0, 1, -0.14}, {1, 1, 1.04}, {2, 0, 0.05}, {3, 1, 0.05}};
  return cpg;
}

}  // namespace

TEST_CASE("freeze ports: topology and the module's own weights stay, biases and input-port weights change",
          "[evosun][variation][ports]") {
  const Genome cpg = cpg_module();
  Ens3Params p = default_ens3_params();
  p.freeze = Freeze::Ports;
  p.p_weight = 1.0;
  p.p_bias = 1.0;
  Genome g = cpg;
  for (int round = 0; round < 10; ++round) {
    isee::Rng rng(isee::derive_seed(9, {std::uint64_t(round)}));
    vary(g, p, rng);
  }
  REQUIRE(g.neurons.size() == cpg.neurons.size());
  REQUIRE(g.synapses.size() == cpg.synapses.size());
  for (std::size_t i = 0; i < g.synapses.size(); ++i) {
    CHECK(g.synapses[i].source == cpg.synapses[i].source);
    CHECK(g.synapses[i].target == cpg.synapses[i].target);
    const bool from_port = cpg.synapses[i].source >= 2;
    if (from_port)
      CHECK(g.synapses[i].weight != cpg.synapses[i].weight);
    else
      CHECK(g.synapses[i].weight == cpg.synapses[i].weight);  // the oscillator itself stays
  }
  CHECK(g.neurons[0].bias != cpg.neurons[0].bias);
  CHECK(g.neurons[1].bias != cpg.neurons[1].bias);
}

TEST_CASE("limit_port_weight bounds what a module hears from another, under every operator, and not its own weights",
          "[evosun][variation][ports]") {
  const Genome cpg = cpg_module();
  Ens3Params p = default_ens3_params();
  p.limit_port_weight = 0.1;
  p.sigma_weight = 0.5;  // steps five times the bound: only the bound keeps the weights inside
  p.p_weight = 1.0;
  p.cost_neuron = p.cost_synapse = 0.0;
  REQUIRE(start_genome_errors(cpg, p).empty());
  for (Freeze freeze : {Freeze::Ports, Freeze::None}) {
    p.freeze = freeze;
    p.p_insert_neuron = p.p_insert_synapse = freeze == Freeze::None ? 0.3 : 0.0;
    p.p_delete_synapse = freeze == Freeze::None ? 0.05 : 0.0;
    Genome g = cpg;
    double largest_port = 0.0, largest_own = 0.0;
    for (int round = 0; round < 300; ++round) {
      isee::Rng rng(isee::derive_seed(11, {std::uint64_t(round)}));
      vary(g, p, rng);
      REQUIRE(start_genome_errors(g, p).empty());
      for (const auto& s : g.synapses) {
        const double w = std::abs(s.weight);
        if (s.source >= 2 && s.source <= 3) {
          REQUIRE(w <= 0.1);
          largest_port = std::max(largest_port, w);
        } else {
          largest_own = std::max(largest_own, w);
        }
      }
    }
    CHECK(largest_port > 0.05);  // the port weights moved up to their bound
    CHECK(largest_own > 1.0);    // the module's own weights are not held by it
  }
}

TEST_CASE("limit_port_weight: a start network beyond it is refused, naming the synapse and the limit",
          "[evosun][variation][ports][errors]") {
  Genome g = leg_module();
  Ens3Params p = default_ens3_params();
  p.limit_port_weight = 1.5;
  g.synapses.push_back({1, 4, 1.6});  // the port @cpg_rf, beyond the port bound (its 1 -> 2 of 1.0 is within)
  const auto errors = start_genome_errors(g, p);
  REQUIRE(errors.size() == 1);
  CHECK_THAT(errors[0], Catch::Contains("synapse 1 -> 4") && Catch::Contains("limit_port_weight = 1.5"));
  CHECK(weight_limit(g.neurons[1], p) == 1.5);
  CHECK(weight_limit(g.neurons[0], p) == p.limit_weight);  // a sensor is no port
  p.limit_weight = 0.2;
  CHECK(weight_limit(g.neurons[1], p) == 0.2);  // the tighter bound applies
  p.limit_port_weight = 0.0;
  CHECK_THAT(validation_errors(p)[0], Catch::Contains("limit_port_weight"));
}
