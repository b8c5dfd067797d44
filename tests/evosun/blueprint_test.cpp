#include <catch2/catch.hpp>

#include <algorithm>

#include "coevolution_fixture.hpp"
#include "evosun/core/blueprint.hpp"

using namespace evosun;
using namespace evosun::test;

namespace {

const hinton::Neuron& by_name(const Genome& g, const std::string& name) {
  const auto it = std::find_if(g.neurons.begin(), g.neurons.end(), [&](const auto& n) { return n.name == name; });
  REQUIRE(it != g.neurons.end());
  return *it;
}

bool has_synapse(const Genome& g, std::uint32_t s, std::uint32_t t, double w) {
  return std::any_of(g.synapses.begin(), g.synapses.end(),
                     [&](const auto& x) { return x.source == s && x.target == t && x.weight == w; });
}

}  // namespace

TEST_CASE("substitute: $key with longest match, ${key}, $$ and errors", "[evosun][blueprint]") {
  const std::map<std::string, std::string> subs = {{"leg", "rf"}, {"leg1", "X"}, {"side", "r"}};
  CHECK(substitute("$leg.angle", subs) == "rf.angle");
  CHECK(substitute("$leg1.angle", subs) == "X.angle");  // longest key wins
  CHECK(substitute("${leg}1.angle", subs) == "rf1.angle");
  CHECK(substitute("@cpg_$leg", subs) == "@cpg_rf");
  CHECK(substitute("cost$$ $side", subs) == "cost$ r");
  CHECK(substitute("plain", {}) == "plain");
  CHECK(substitute("$leg1.angle", {{"leg", "rf"}}) == "rf1.angle");
  CHECK_THROWS_WITH(substitute("$arm", subs), Catch::Contains("no substitution matches at '$arm'"));
  CHECK_THROWS_WITH(substitute("${arm}", subs), Catch::Contains("no substitution for '${arm}'"));
  CHECK_THROWS_WITH(substitute("${leg", subs), Catch::Contains("without closing"));
  CHECK_THROWS_AS(substitute("end$", subs), AssemblyError);
}

TEST_CASE("blueprint_errors checks instances against the populations", "[evosun][blueprint]") {
  const std::vector<std::string> pops = {"fore", "hind", "cpg"};
  CHECK(blueprint_errors(make_quadruped_blueprint(), pops).empty());
  Blueprint bad = make_quadruped_blueprint();
  bad.instances[1].name = "fore_r";      // duplicate
  bad.instances[2].population = "tail";  // unknown
  bad.instances[3].substitutions["bad key"] = "x";
  const auto errors = blueprint_errors(bad, pops);
  auto has = [&](const std::string& text) {
    return std::any_of(errors.begin(), errors.end(), [&](const auto& e) { return e.find(text) != std::string::npos; });
  };
  CHECK(has("duplicate instance name"));
  CHECK(has("unknown population 'tail'"));
  CHECK(has("substitution key 'bad key'"));
  CHECK(blueprint_errors({}, pops).size() == 4);  // no instances + 3 unused populations
}

TEST_CASE("assemble: the quadruped controller from 3 populations", "[evosun][blueprint]") {
  const Genome fore = make_leg_genome(1.0), hind = make_leg_genome(-1.0), cpg = make_cpg_genome();
  const GenomesByPopulation genomes = {{"fore", &fore}, {"hind", &hind}, {"cpg", &cpg}};
  const Genome net = assemble(make_quadruped_blueprint(), genomes);

  // 4 legs x 3 neurons (the alias input disappears) + 4 CPG ports (its 4 alias inputs disappear).
  REQUIRE(net.neurons.size() == 16);
  for (std::uint32_t i = 0; i < net.neurons.size(); ++i) CHECK(net.neurons[i].id == i);
  CHECK(net.synapses.size() == 4 * 4 + 8);
  CHECK(by_name(net, "rf1.angle").module == "fore_r");
  CHECK(by_name(net, "lh1.cmd").module == "hind_l");
  CHECK(by_name(net, "@cpg_lf").module == "cpg");
  CHECK(by_name(net, "rf1.angle").role == Role::Input);
  CHECK(by_name(net, "@leg_rh").bias == 0.1);
  CHECK(by_name(net, "lf1.cmd").bias == -0.2);
  for (const auto& n : net.neurons) CHECK(n.name.find('$') == std::string::npos);

  // Alias leg <- CPG: the leg's "@cpg_lf" input is gone; its synapse now starts at the CPG port.
  const auto cpg_lf = by_name(net, "@cpg_lf").id;
  const auto leg_lf = by_name(net, "@leg_lf").id;
  CHECK(has_synapse(net, cpg_lf, leg_lf, 2.0));
  // Alias CPG <- leg: the CPG's "@leg_lf" input is gone; its synapse starts at the leg interneuron.
  CHECK(has_synapse(net, leg_lf, cpg_lf, 0.25));
  CHECK(has_synapse(net, by_name(net, "rh1.angle").id, by_name(net, "rh1.cmd").id, -1.0));
  CHECK(has_synapse(net, by_name(net, "@cpg_lh").id, by_name(net, "@cpg_rf").id, 1.5));  // ring closes
  CHECK(genome_errors(net).empty());
  CHECK(std::count_if(net.neurons.begin(), net.neurons.end(), [](const auto& n) { return n.role == Role::Input; }) ==
        4);
}

TEST_CASE("assemble: contralateral instances share one genome symmetrically", "[evosun][blueprint]") {
  Genome fore = make_leg_genome(0.7);
  fore.neurons.push_back({9, Role::Hidden, 0.3, "", ""});  // an evolved hidden neuron, unnamed
  fore.synapses.push_back({0, 9, -0.4});
  fore.synapses.push_back({9, 3, 0.9});
  const Genome hind = make_leg_genome(-1.0), cpg = make_cpg_genome();
  const Genome net = assemble(make_quadruped_blueprint(), {{"fore", &fore}, {"hind", &hind}, {"cpg", &cpg}});
  // Both fore instances: same weights on corresponding synapses, own sensors and motors.
  auto weights_of = [&](const std::string& module) {
    std::vector<std::tuple<std::string, std::string, double>> w;
    auto local = [&](std::uint32_t id) {
      const auto& n = net.neurons[id];
      std::string name = n.module == module ? n.name : "(" + n.module + ")";
      for (const std::string side : {"rf", "lf"})
        if (auto at = name.find(side); at != std::string::npos) name.replace(at, 2, "LEG");
      return name + (net.neurons[id].role == Role::Hidden && net.neurons[id].name.empty() ? "hidden" : "");
    };
    for (const auto& s : net.synapses)
      if (net.neurons[s.target].module == module) w.emplace_back(local(s.source), local(s.target), s.weight);
    return w;
  };
  CHECK(weights_of("fore_r").size() == 6);
  CHECK(weights_of("fore_r") == weights_of("fore_l"));
  CHECK(by_name(net, "rf1.cmd").id != by_name(net, "lf1.cmd").id);
}

TEST_CASE("assemble: clear errors for broken wiring", "[evosun][blueprint]") {
  const Genome fore = make_leg_genome(1.0), hind = make_leg_genome(-1.0), cpg = make_cpg_genome();
  const GenomesByPopulation genomes = {{"fore", &fore}, {"hind", &hind}, {"cpg", &cpg}};
  Blueprint no_cpg = make_quadruped_blueprint();
  no_cpg.instances.pop_back();
  CHECK_THROWS_WITH(assemble(no_cpg, genomes), Catch::Contains("unresolved port '@cpg_rf'"));

  Blueprint two_cpg = make_quadruped_blueprint();
  two_cpg.instances.push_back({"cpg", "cpg2", {}});
  CHECK_THROWS_WITH(assemble(two_cpg, genomes), Catch::Contains("port '@cpg_rf' has two sources"));

  Blueprint same_leg = make_quadruped_blueprint();
  same_leg.instances[1].substitutions["leg"] = "rf";
  CHECK_THROWS_WITH(assemble(same_leg, genomes),
                    Catch::Contains("duplicate INPUT channel 'rf1.angle' in instances 'fore_r' and 'fore_l'"));

  // Both instances read the same (unsubstituted) sensor channel.
  Genome shared = fore;
  shared.neurons[0].name = "shared.angle";
  const Blueprint two_fore = {{{"fore", "a", {{"leg", "rf"}}}, {"fore", "b", {{"leg", "lf"}}}, {"cpg", "cpg", {}}}};
  CHECK_THROWS_WITH(assemble(two_fore, {{"fore", &shared}, {"cpg", &cpg}}),
                    Catch::Contains("duplicate INPUT channel 'shared.angle' in instances 'a' and 'b'"));

  Genome own = make_leg_genome(1.0);
  own.neurons.push_back({8, Role::Hidden, 0.0, "@cpg_$leg", ""});  // source and alias in one instance
  Blueprint single = {{{"fore", "only", {{"leg", "rf"}}}}};
  CHECK_THROWS_WITH(assemble(single, {{"fore", &own}}), Catch::Contains("aliased to a neuron of its own instance"));

  Genome twice = make_leg_genome(1.0);
  twice.neurons.push_back({8, Role::Input, 0.0, "@cpg_$leg", ""});
  Genome source;
  source.neurons = {{0, Role::Hidden, 0.0, "@cpg_rf", ""}, {1, Role::Input, 0.0, "@leg_rf", ""}};
  CHECK_THROWS_WITH(
      assemble({{{"fore", "leg", {{"leg", "rf"}}}, {"cpg", "cpg", {}}}}, {{"fore", &twice}, {"cpg", &source}}),
      Catch::Contains("input port '@cpg_rf' appears twice"));

  Genome unnamed = make_leg_genome(1.0);
  unnamed.neurons[3].name = "";
  CHECK_THROWS_WITH(
      assemble({{{"fore", "leg", {{"leg", "rf"}}}, {"cpg", "cpg", {}}}}, {{"fore", &unnamed}, {"cpg", &source}}),
      Catch::Contains("OUTPUT neuron 3 has no channel name"));

  CHECK_THROWS_WITH(assemble(make_quadruped_blueprint(), {{"fore", &fore}, {"cpg", &cpg}}),
                    Catch::Contains("no genome for population 'hind'"));
  Genome bad_placeholder = fore;
  bad_placeholder.neurons[0].name = "$arm.angle";
  CHECK_THROWS_WITH(assemble(make_quadruped_blueprint(), {{"fore", &bad_placeholder}, {"hind", &hind}, {"cpg", &cpg}}),
                    Catch::Contains("instance 'fore_r'"));

  Genome sneaky = fore;
  sneaky.neurons[2].name = "$leg";  // becomes "@x": a port that is not visibly one in the genome
  CHECK_THROWS_WITH(assemble({{{"fore", "leg", {{"leg", "@x"}}}}}, {{"fore", &sneaky}}),
                    Catch::Contains("must not turn a name into a port"));
}
