// `isee best` (the best controller of a run as a network file) and `isee assemble` (an
// experiment's start controller): the written controller is the one the run evaluated, so
// evaluating it again with the recorded trial seeds gives the recorded fitness bit for bit.
#include <catch2/catch.hpp>

#include <map>

#include "evosun/config/experiment.hpp"
#include "evosun/store/run_store.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/eval/gait_settings.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "tests/run/cli_util.hpp"
#include "yars/load/robot_loader.hpp"

using Catch::Matchers::Contains;
using runtest::quoted;
using runtest::run_isee;
using runtest::ScratchDir;
using runtest::testdata;

namespace {

// Fitness of `net` under the experiment's evaluation with the given trial seeds (mean of trials).
double evaluate(const hinton::NetSpec& net, const evosun::Experiment& e, const std::vector<std::uint64_t>& seeds) {
  hinton::LocalSimPort port(yars::load_robot(e.robot), 1);
  hinton::EvalTask task;
  task.network = net;
  task.spec = e.evaluation;
  task.spec.trial_seeds = seeds;
  std::vector<hinton::EvalTask> tasks{task};
  return hinton::evaluate(tasks, port, {}).at(0).fitness;
}

}  // namespace

TEST_CASE("isee best writes the run's best controller with its settings and provenance", "[run][cli][best]") {
  ScratchDir tmp("best");
  const auto dir = (tmp / "tiny").string();
  REQUIRE(run_isee(tmp, "run " + quoted(testdata("tiny_aibo.yaml").string()) + " --run-dir " + quoted(dir) +
                            " --seed 5 --inline --workers 1")
              .code == 0);
  const auto out = (tmp / "best.json").string();
  const auto r = run_isee(tmp, "best " + quoted(dir) + " --out " + quoted(out));
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("generation 1"));
  const auto net = hinton::load_net_file(out);
  CHECK(net.metadata.at("evolved.run_id") == "tiny-seed5");
  CHECK(net.metadata.at("evolved.generation") == "1");
  CHECK(net.metadata.at("evolved.seed") == "5");
  CHECK_THAT(net.metadata.at("evolved.command"), Contains("run "));
  const auto gait = hinton::read_gait_settings(net);
  CHECK(gait.robot == std::optional<std::string>("aibo"));
  CHECK(gait.sensor_noise == std::optional<double>(0.01));
  CHECK(gait.net_updates_per_tick == std::optional<std::uint32_t>(1));

  // The best group of the last generation: the highest task fitness (one trial each here).
  auto store = evosun::RunStore::open(dir);
  double best = -1e300;
  std::uint64_t seed = 0;
  for (const auto& t : store.tasks(1))
    if (t.fitness > best) {
      best = t.fitness;
      seed = t.seed;
    }
  CHECK(std::stod(net.metadata.at("evolved.fitness")) == best);
  const auto e = evosun::load_experiment(testdata("tiny_aibo.yaml"));
  CHECK(evaluate(net, e, {seed}) == best);

  // --genomes: each population's member alone, identical to the run's stored network.
  const auto gdir = tmp / "genomes";
  REQUIRE(run_isee(tmp, "best " + quoted(dir) + " --out " + quoted(out) + " --genomes " + quoted(gdir.string())).code ==
          0);
  for (const char* pop : {"fore_leg", "hind_leg", "cpg"}) {
    const auto g = hinton::load_net_file(gdir / (std::string(pop) + ".json"));
    const auto id = std::stoull(
        net.metadata.at("evolved.members")
            .substr(net.metadata.at("evolved.members").find(std::string(pop) + ":") + std::string(pop).size() + 1));
    const auto stored = store.network(pop, id);
    REQUIRE(stored);
    CHECK(g.neurons == stored->neurons);
    CHECK(g.synapses == stored->synapses);
    CHECK(g.metadata.at("evolved.run_id") == "tiny-seed5");
  }

  // An earlier generation on request; errors name what is missing.
  REQUIRE(run_isee(tmp, "best " + quoted(dir) + " --generation 0 --out " + quoted(out)).code == 0);
  CHECK(hinton::load_net_file(out).metadata.at("evolved.generation") == "0");
  const auto missing = run_isee(tmp, "best " + quoted(dir) + " --generation 9 --out " + quoted(out));
  CHECK(missing.code == 1);
  CHECK_THAT(missing.err, Contains("no generation 9"));
  const auto norun = run_isee(tmp, "best " + quoted((tmp / "none").string()) + " --out " + quoted(out));
  CHECK(norun.code == 1);
  CHECK_THAT(norun.err, Contains("holds no run"));
}

TEST_CASE("isee assemble writes an experiment's start controller", "[run][cli][best]") {
  ScratchDir tmp("assemble");
  const auto out = (tmp / "start.json").string();
  const auto r = run_isee(tmp, "assemble " + quoted(testdata("tiny_aibo.yaml").string()) + " --out " + quoted(out));
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto net = hinton::load_net_file(out);
  // Four leg modules (3 angle inputs + 3 motor outputs each; the CPG port is an alias and
  // disappears) and the CPG's four neurons.
  CHECK(net.neurons.size() == 4 * 6 + 4);
  CHECK(net.metadata.at("robot") == "aibo");
  CHECK(net.metadata.at("sim.sensor_noise") == "0.01");
  const auto bad = run_isee(tmp, "assemble /nonexistent/x.yaml --out " + quoted(out));
  CHECK(bad.code == 1);
  CHECK_THAT(bad.err, Contains("x.yaml"));
}
