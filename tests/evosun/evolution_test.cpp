#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "evolution_fixture.hpp"
#include "evosun/core/selection.hpp"

using namespace evosun;
using namespace evosun::test;

TEST_CASE("generation 0: start network plus target_size varied offspring", "[evosun][evolution]") {
  const Evolution evo(single_population_config(10), 7);
  const auto& pop = evo.state().populations.at(0);
  REQUIRE(pop.members.size() == 11);
  CHECK(pop.members[0].genome == make_genome(2, 1));  // the start network stays unchanged
  CHECK(pop.members[0].age == 0);
  for (std::size_t i = 0; i < pop.members.size(); ++i) {
    CHECK(pop.members[i].id == i + 1);
    CHECK(pop.members[i].parent == (i == 0 ? 0 : 1));
    CHECK(!pop.members[i].fitness);
  }
  CHECK(pop.next_id == 12);
  CHECK(evo.state().partners.at(0).id == 1);
  CHECK(evo.generation() == 0);
  CHECK(evo.task_count() == 11);

  // Several start networks share the offspring: 10 over 3 -> 4, 3, 3.
  EvolutionConfig three = single_population_config(10);
  three.populations[0].start = {make_genome(2, 1), make_genome(2, 1), make_genome(2, 1)};
  const Evolution evo3(three, 7);
  std::map<IndividualId, int> children;
  for (const auto& m : evo3.state().populations[0].members) children[m.parent]++;
  CHECK(children == std::map<IndividualId, int>{{0, 3}, {1, 4}, {2, 3}, {3, 3}});
}

TEST_CASE("config errors are reported together and clearly", "[evosun][evolution]") {
  EvolutionConfig c = single_population_config();
  c.populations.push_back(c.populations[0]);  // duplicate name
  c.populations[0].params.p_weight = 2.0;
  Genome bad = make_genome(1, 1);
  bad.synapses.push_back({0, 0, 1.0});  // into an input
  c.populations[1].start = {bad};
  c.trials = 0;
  try {
    Evolution evo(c, 1);
    FAIL("no ConfigError");
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Contains("population #1 'net': duplicate name"));
    CHECK_THAT(what, Catch::Contains("population #0 'net': p_weight = 2: must be a probability"));
    CHECK_THAT(what, Catch::Contains("start network #0: synapse #0 (0 -> 0): target is an INPUT neuron"));
    CHECK_THAT(what, Catch::Contains("trials = 0"));
  }
  EvolutionConfig over = single_population_config();
  over.populations[0].params.max_hidden = 0;
  over.populations[0].start = {make_dense_genome(1, 1, 1, 0.1)};
  CHECK_THROWS_WITH(Evolution(over, 1), Catch::Contains("1 hidden neurons exceed max_hidden = 0"));
  EvolutionConfig unwired = quadruped_config(PairingPolicy::Best);
  unwired.populations[2].start = {make_genome(1, 1)};  // no CPG ports
  CHECK_THROWS_WITH(Evolution(unwired, 1),
                    Catch::Contains("assembly failed: instance 'fore_r': unresolved port '@cpg_rf'"));
  CHECK_THROWS_AS(Evolution(EvolutionConfig{}, 1), ConfigError);
}

TEST_CASE("tasks: ids, trials, shared and per-group seeds, assembled networks", "[evosun][evolution]") {
  EvolutionConfig c = single_population_config(5);
  c.trials = 3;
  const Evolution evo(c, 11);
  const auto tasks = evo.tasks();
  REQUIRE(tasks.size() == 6 * 3);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    CHECK(tasks[k].id == k);
    CHECK(tasks[k].trial == k % 3);
    CHECK(tasks[k].seed == isee::derive_seed(11, {std::uint64_t(isee::Stream::TrialSeed), 0, k % 3}));
    CHECK(tasks[k].members.size() == 1);
    CHECK(tasks[k].members[0].credited);
    CHECK(genome_errors(tasks[k].network).empty());
    CHECK(tasks[k].network.neurons[0].module == "net");
  }
  CHECK(evo.task(4) == tasks[4]);
  CHECK_THROWS_AS(evo.task(18), std::out_of_range);
  c.seeding = TrialSeeding::PerGroup;
  const auto own = Evolution(c, 11).tasks();
  std::set<std::uint64_t> seeds;
  for (const auto& t : own) seeds.insert(t.seed);
  CHECK(seeds.size() == own.size());
}

TEST_CASE("submit: any order, duplicates ignored, unknown and non-finite rejected", "[evosun][evolution]") {
  Evolution evo(single_population_config(4), 3);
  const auto tasks = evo.tasks();
  CHECK_THROWS_AS(evo.advance(), std::logic_error);
  CHECK_THROWS_WITH(evo.submit({99, 1.0}), Catch::Contains("unknown task 99"));
  CHECK_THROWS_WITH(evo.submit({0, std::nan("")}), Catch::Contains("not finite"));
  CHECK(evo.submit({tasks[2].id, 1.0}));
  CHECK(!evo.submit({tasks[2].id, 5.0}));
  CHECK(evo.state().results[2] == 1.0);
  CHECK(evo.missing_tasks().size() == tasks.size() - 1);
  for (auto it = tasks.rbegin(); it != tasks.rend(); ++it) evo.submit({it->id, double(it->id)});
  CHECK(evo.generation_complete());
  const auto stats = evo.advance();
  CHECK(stats.generation == 0);
  CHECK(evo.generation() == 1);
  CHECK(evo.tasks().front().id == tasks.size());  // ids keep counting: a late old result is unknown
  CHECK_THROWS_AS(evo.submit({0, 1.0}), std::out_of_range);
}

TEST_CASE("advance: re-evaluation, selection over parents and offspring, stats", "[evosun][evolution]") {
  Evolution evo(single_population_config(10), 21);
  FingerprintEvaluator eval;
  const EvolutionState before = evo.state();
  const auto stats = run_generation(evo, eval);
  const Population& evaluated = stats.evaluated.at(0);
  // Fitness and system fitness are attached to every evaluated member.
  double best = -1e300;
  IndividualId best_id = 0;
  for (const auto& m : evaluated.members) {
    REQUIRE(m.fitness);
    CHECK(*m.system_fitness == Approx(system_fitness(*m.fitness, m.genome, evaluated.params)));
    if (*m.system_fitness > best) best = *m.system_fitness, best_id = m.id;
  }
  const auto& ps = stats.populations.at(0);
  CHECK(ps.best.id == best_id);
  CHECK(ps.size == 11);
  CHECK(ps.best_synapses == ps.best.genome.synapses.size());
  CHECK(evo.state().partners[0].id == best_id);
  // Next generation: survivors (age + 1, fitness cleared, genome unchanged) each followed by offspring.
  const auto& next = evo.state().populations[0].members;
  CHECK(ps.next_size == next.size());
  std::set<IndividualId> old_ids;
  for (const auto& m : before.populations[0].members) old_ids.insert(m.id);
  bool best_survived = false;
  for (std::size_t i = 0; i < next.size(); ++i) {
    const auto& m = next[i];
    CHECK(!m.fitness);
    if (old_ids.contains(m.id)) {
      const auto& old =
          *std::find_if(evaluated.members.begin(), evaluated.members.end(), [&](auto& o) { return o.id == m.id; });
      CHECK(m.genome == old.genome);
      CHECK(m.age == old.age + 1);
      best_survived |= m.id == best_id;
    } else {
      CHECK(m.id >= 12);
      CHECK(m.born == 1);
      CHECK(old_ids.contains(m.parent));
      CHECK(m.age == 0);
    }
  }
  CHECK(best_survived);
}

TEST_CASE("fitness_memory: parents are ranked by the running mix of their measurements", "[evosun][evolution]") {
  EvolutionConfig c = single_population_config(10);
  c.populations[0].params.fitness_memory = 0.75;
  c.trials = 1;
  Evolution evo(c, 21);
  // Generation 0: a newborn is ranked by its own measurement, which it remembers.
  for (const auto& t : evo.tasks()) evo.submit({t.id, 100.0});
  auto stats = evo.advance();
  const auto& params = stats.evaluated[0].params;
  for (const auto& m : stats.evaluated[0].members) {
    REQUIRE(m.remembered_fitness);
    CHECK(*m.remembered_fitness == 100.0);
    CHECK(*m.system_fitness == Approx(system_fitness(100.0, m.genome, params)));
  }
  // Carried over, a parent keeps its memory; a newborn has none.
  std::map<IndividualId, double> remembered;
  for (const auto& m : evo.state().populations[0].members) {
    CHECK(!m.fitness);
    CHECK(m.remembered_fitness.has_value() == (m.age > 0));
    if (m.remembered_fitness) remembered[m.id] = *m.remembered_fitness;
  }
  REQUIRE(!remembered.empty());
  // Generation 1: everybody measures 0. Parents: 0.75 * 100 + 0.25 * 0 = 75; newborns: 0.
  for (const auto& t : evo.tasks()) evo.submit({t.id, 0.0});
  stats = evo.advance();
  for (const auto& m : stats.evaluated[0].members) {
    CHECK(*m.fitness == 0.0);  // what was measured is reported as it is
    const double ranked = remembered.contains(m.id) ? 75.0 : 0.0;
    CHECK(*m.remembered_fitness == Approx(ranked));
    CHECK(*m.system_fitness == Approx(system_fitness(ranked, m.genome, params)));
  }
  // So the best (and the partner) is a parent with its record, not a newborn that merely tied.
  CHECK(remembered.contains(stats.populations[0].best.id));
  CHECK(evo.state().partners[0].id == stats.populations[0].best.id);
}

TEST_CASE("fitness_memory 0 leaves no memory, and values from 1 up or below 0 are rejected", "[evosun][evolution]") {
  Evolution evo(single_population_config(10), 21);
  FingerprintEvaluator eval;
  const auto stats = run_generation(evo, eval);
  for (const auto& m : stats.evaluated[0].members) CHECK(!m.remembered_fitness);
  Ens3Params p = default_ens3_params();
  for (double bad : {1.0, -0.1, std::nan("")}) {
    p.fitness_memory = bad;
    const auto errors = validation_errors(p);
    REQUIRE(errors.size() == 1);
    CHECK_THAT(errors[0], Catch::Contains("fitness_memory") && Catch::Contains("[0, 1)"));
  }
}

TEST_CASE("pairing best: each member with the others' best of the previous generation",
          "[evosun][evolution][pairing]") {
  Evolution evo(quadruped_config(PairingPolicy::Best), 5);
  const auto& s = evo.state();
  const std::size_t sizes =
      s.populations[0].members.size() + s.populations[1].members.size() + s.populations[2].members.size();
  CHECK(evo.task_count() == sizes * 2);
  for (const auto& t : evo.tasks()) {
    REQUIRE(t.members.size() == 3);
    CHECK(std::count_if(t.members.begin(), t.members.end(), [](auto& m) { return m.credited; }) == 1);
    for (const auto& m : t.members)
      if (!m.credited) CHECK(m.id == s.partners[m.population].id);  // generation 0: the first member
    CHECK(genome_errors(t.network).empty());
    CHECK(t.network.neurons.size() >= 16);  // 16 + hidden neurons inserted into the legs
  }
  FingerprintEvaluator eval;
  const auto stats = run_generation(evo, eval);
  for (std::size_t p = 0; p < 3; ++p) CHECK(evo.state().partners[p].id == stats.populations[p].best.id);
  for (const auto& t : evo.tasks())
    for (const auto& m : t.members)
      if (!m.credited) CHECK(m.id == stats.populations[m.population].best.id);
}

TEST_CASE("pairing alternating: the groups of best, one evolving population changes partner per generation",
          "[evosun][evolution][pairing]") {
  Evolution evo(quadruped_config(PairingPolicy::Alternating), 5);
  Evolution best(quadruped_config(PairingPolicy::Best), 5);
  REQUIRE(evo.task_count() == best.task_count());  // generation 0: the same groups
  for (std::size_t k = 0; k < evo.task_count(); ++k) CHECK(evo.tasks()[k].members == best.tasks()[k].members);
  FingerprintEvaluator eval;
  // Populations 0 (fore) and 1 (hind) evolve, 2 (cpg) is frozen: turns go fore, hind, fore, ...
  for (std::size_t g = 0; g < 4; ++g) {
    std::vector<Individual> before = evo.state().partners;
    const auto stats = run_generation(evo, eval);
    const std::size_t turn = g % 2;
    const auto& after = evo.state().partners;
    for (std::size_t p = 0; p < 3; ++p) {
      if (p == turn)
        CHECK(after[p].id == stats.populations[p].best.id);
      else
        CHECK(after[p].id == before[p].id);
    }
    // The new partner team was evaluated together: the one whose turn it was, with the others'
    // unchanged partners, in the generation just run.
    bool team_evaluated = false;
    for (const auto& ind : stats.evaluated[turn].members) team_evaluated |= ind.id == after[turn].id;
    CHECK(team_evaluated);
    for (const auto& t : evo.tasks())
      for (const auto& m : t.members)
        if (!m.credited) CHECK(m.id == after[m.population].id);
  }
  CHECK(pairing_name(PairingPolicy::Alternating) == "alternating");
  CHECK(parse_pairing("alternating") == PairingPolicy::Alternating);
}
TEST_CASE("pairing index: i-th members together, smaller populations cycle, mean credit",
          "[evosun][evolution][pairing]") {
  EvolutionConfig c = quadruped_config(PairingPolicy::Index);
  c.trials = 1;
  Evolution evo(c, 5);
  const auto& s = evo.state();
  const std::size_t n_fore = s.populations[0].members.size(), n_hind = s.populations[1].members.size();
  REQUIRE(n_fore == 7);
  REQUIRE(n_hind == 5);
  const auto tasks = evo.tasks();
  REQUIRE(tasks.size() == 7);
  for (std::size_t k = 0; k < 7; ++k) {
    CHECK(tasks[k].members[0].id == s.populations[0].members[k].id);
    CHECK(tasks[k].members[1].id == s.populations[1].members[k % 5].id);
    CHECK(tasks[k].members[2].id == s.populations[2].members[0].id);
    for (const auto& m : tasks[k].members) CHECK(m.credited);
  }
  for (const auto& t : tasks) evo.submit({t.id, double(t.id)});  // fitness = group index
  const auto stats = evo.advance();
  const auto& hind = stats.evaluated[1].members;
  CHECK(*hind[0].fitness == Approx((0.0 + 5.0) / 2));  // groups 0 and 5
  CHECK(*hind[1].fitness == Approx((1.0 + 6.0) / 2));
  CHECK(*hind[4].fitness == 4.0);
  CHECK(*stats.evaluated[2].members[0].fitness == Approx(3.0));  // the CPG is in all 7 groups
  CHECK(pairing_name(PairingPolicy::Index) == "index");
  CHECK(parse_pairing("best") == PairingPolicy::Best);
}

TEST_CASE("freeze: a fully frozen population never changes, structure freeze keeps topology", "[evosun][evolution]") {
  EvolutionConfig c = quadruped_config(PairingPolicy::Best);
  c.populations[1].params.freeze = Freeze::Structure;
  Evolution evo(c, 8);
  const auto cpg0 = evo.state().populations[2].members;
  REQUIRE(cpg0.size() == 1);
  const Genome hind_start = make_leg_genome(-0.5);
  FingerprintEvaluator eval;
  for (int g = 0; g < 4; ++g) run_generation(evo, eval);
  const auto& cpg = evo.state().populations[2].members;
  REQUIRE(cpg.size() == 1);
  CHECK(cpg[0].genome == cpg0[0].genome);
  CHECK(cpg[0].age == 4);
  for (const auto& m : evo.state().populations[1].members) {
    REQUIRE(m.genome.synapses.size() == hind_start.synapses.size());
    REQUIRE(m.genome.neurons.size() == hind_start.neurons.size());
    for (std::size_t i = 0; i < hind_start.synapses.size(); ++i)
      CHECK((m.genome.synapses[i].source == hind_start.synapses[i].source &&
             m.genome.synapses[i].target == hind_start.synapses[i].target));
  }
  // Mutations of the shared fore genome appear in both fore instances; port neurons survive.
  for (const auto& t : evo.tasks()) REQUIRE(genome_errors(t.network).empty());
}

TEST_CASE("set_params takes effect at the next advance, bad names and values are rejected", "[evosun][evolution]") {
  Evolution evo(single_population_config(10), 4);
  FingerprintEvaluator eval;
  run_generation(evo, eval);
  Ens3Params p = evo.state().populations[0].params;
  p.freeze = Freeze::Full;
  evo.set_params("net", p);
  CHECK(evo.state().populations[0].params == p);
  const auto members = evo.state().populations[0].members;
  run_generation(evo, eval);
  REQUIRE(evo.state().populations[0].members.size() == members.size());
  for (std::size_t i = 0; i < members.size(); ++i)
    CHECK(evo.state().populations[0].members[i].genome == members[i].genome);
  CHECK_THROWS_AS(evo.set_params("nope", p), std::out_of_range);
  p.p_bias = -1.0;
  CHECK_THROWS_WITH(evo.set_params("net", p), Catch::Contains("population 'net': p_bias = -1"));
}

TEST_CASE("run_generation rejects an evaluator that leaves tasks unanswered", "[evosun][evolution]") {
  struct Lazy : Evaluator {
    std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks) override { return {{tasks[0].id, 1.0}}; }
  } lazy;
  Evolution evo(single_population_config(3), 1);
  CHECK_THROWS_WITH(run_generation(evo, lazy), Catch::Contains("left 3 of 4 tasks without a result, first task 1"));
}
