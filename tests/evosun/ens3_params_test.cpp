#include <catch2/catch.hpp>

#include <algorithm>

#include "evosun/core/ens3_params.hpp"

using namespace evosun;

namespace {

bool mentions(const std::vector<std::string>& errors, const std::string& field) {
  return std::any_of(errors.begin(), errors.end(), [&](const auto& e) { return e.rfind(field + " = ", 0) == 0; });
}

}  // namespace

TEST_CASE("default_ens3_params are ISEE EvoSun's constructor defaults", "[evosun][params]") {
  const Ens3Params p = default_ens3_params();
  CHECK(p.target_size == 50);
  CHECK(p.gamma == 0.55);
  CHECK(p.p_insert_neuron == 0.2);
  CHECK(p.connectivity == 0.5);
  CHECK(p.p_insert_synapse == 0.3);
  CHECK(p.p_delete_neuron == 0.4);
  CHECK(p.p_delete_synapse == 0.6);
  CHECK(p.max_hidden == 100);
  CHECK((p.p_bias == 0.4 && p.sigma_bias == 0.3 && p.limit_bias == 10.0));
  CHECK((p.p_weight == 0.9 && p.sigma_weight == 0.2 && p.limit_weight == 20.0));
  CHECK((p.cost_neuron == 2.5 && p.cost_synapse == 4.5));
  CHECK(p.keep_best == 1);
  CHECK(p.freeze == Freeze::None);
  CHECK(validation_errors(p).empty());
}

TEST_CASE("validation_errors names every bad field", "[evosun][params]") {
  Ens3Params p = default_ens3_params();
  p.p_bias = 1.5;
  p.connectivity = -0.1;
  p.p_delete_synapse = std::nan("");
  p.sigma_weight = -1.0;
  p.limit_bias = 0.0;
  p.target_size = 0;
  p.cost_neuron = -2.0;
  p.gamma = -1.0;
  const auto errors = validation_errors(p);
  for (const char* field : {"p_bias", "connectivity", "p_delete_synapse", "sigma_weight", "limit_bias", "target_size",
                            "cost_neuron", "gamma"})
    CHECK(mentions(errors, field));
  CHECK(errors.size() == 9);  // target_size = 0 also breaks min_size <= target_size + 1

  Ens3Params sizes = default_ens3_params();
  sizes.min_size = 30;
  sizes.max_size = 30;
  CHECK(mentions(validation_errors(sizes), "max_size"));
  sizes.max_size = 51;
  CHECK(validation_errors(sizes).empty());
  sizes.max_size = 50;  // no room for N = 50 offspring and a parent
  CHECK(mentions(validation_errors(sizes), "max_size"));
  sizes.max_size = 51;
  sizes.keep_best = 26;
  CHECK(mentions(validation_errors(sizes), "keep_best"));
  sizes.keep_best = 1;
  sizes.min_size = 52;
  sizes.max_size = 60;
  CHECK(mentions(validation_errors(sizes), "min_size"));
  sizes.min_size = 0;
  CHECK(mentions(validation_errors(sizes), "min_size"));
  Ens3Params freeze = default_ens3_params();
  freeze.freeze = static_cast<Freeze>(9);
  CHECK(validation_errors(freeze).size() == 1);
}

TEST_CASE("freeze names round-trip and for_each_param visits every field once", "[evosun][params]") {
  for (Freeze f : {Freeze::None, Freeze::Structure, Freeze::Full, Freeze::Ports})
    CHECK(parse_freeze(freeze_name(f)) == f);
  CHECK(!parse_freeze("partial"));
  for (PortWiring w : {PortWiring::Open, PortWiring::Interneuron}) CHECK(parse_port_wiring(port_wiring_name(w)) == w);
  CHECK(!parse_port_wiring("closed"));
  for (Algorithm a : {Algorithm::Ens3, Algorithm::Cmaes}) CHECK(parse_algorithm(algorithm_name(a)) == a);
  CHECK(!parse_algorithm("neat"));
  Ens3Params p = default_ens3_params();
  std::vector<std::string> names;
  for_each_param(p, [&](std::string_view name, auto&) { names.emplace_back(name); });
  CHECK(names.size() == 27);
  std::sort(names.begin(), names.end());
  CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());
  // Writing through the visitor changes the struct (adapters set fields by name).
  for_each_param(p, [](std::string_view name, auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, double>)
      if (name == "gamma") field = 1.6;
  });
  CHECK(p.gamma == 1.6);
}
