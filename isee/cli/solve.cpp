#include "isee/cli/solve.hpp"

#include <algorithm>

#include "common/input_error.hpp"

namespace isee::cli {
namespace {

// The first credited member of a task's group ("pop:12,pop2:7(partner)" -> "pop:12").
std::string first_credited(const std::string& members) {
  std::size_t at = 0;
  while (at < members.size()) {
    const auto end = std::min(members.find(',', at), members.size());
    const std::string m = members.substr(at, end - at);
    if (m.find("(partner)") == std::string::npos) return m;
    at = end + 1;
  }
  return {};
}

}  // namespace

SolveReport measure_solve(evosun::RunStore& store, double target) {
  const auto generations = store.generations();
  if (generations.empty()) throw InputError("the run has no evaluated generation yet");
  SolveReport r;
  r.seed = store.record().seed;
  r.generations = generations.size();
  r.best_fitness = store.best_task_fitness();
  std::uint64_t evaluations = 0;
  double wall = 0;
  for (const auto& g : generations) {
    evaluations += g.evaluations;
    wall += g.wall_time_s;
    if (r.solved) continue;
    for (const auto& t : store.tasks(g.index)) {
      if (t.fitness < target) continue;
      Solved s{g.index, evaluations, wall, first_credited(t.members), {}};
      if (const auto colon = s.solver.find(':'); colon != std::string::npos)
        if (const auto net = store.network(s.solver.substr(0, colon), std::stoull(s.solver.substr(colon + 1))))
          s.size = analysis::net_size(*net);
      r.solved = s;
      break;
    }
  }
  r.evaluations = evaluations;
  r.wall_s = wall;
  return r;
}

}  // namespace isee::cli
