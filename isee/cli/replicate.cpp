#include "isee/cli/replicate.hpp"

#include "common/input_error.hpp"
#include "isee/cli/best_controller.hpp"
#include "isee/cli/gait_run.hpp"

namespace isee::cli {
namespace {

CourseOptions randomised(const ReplicateOptions& o, unsigned runs) {
  CourseOptions c;
  c.runs = runs;
  c.sim.rand_body_mass = o.mass;
  c.sim.rand_motor_strength = o.strength;
  return c;
}

bool walks(const CourseSummary& s, const ReplicateOptions& o) {
  return s.mean_cm_s >= o.min_speed_cm_s && s.drift_deg_per_m <= o.max_drift_deg_per_m;
}

}  // namespace

SeedReport measure_seed_run(evosun::RunStore& store, const ReplicateOptions& o) {
  auto rows = store.generations();
  if (o.generations) std::erase_if(rows, [&](const evosun::GenerationRow& r) { return r.index >= *o.generations; });
  if (rows.empty()) throw InputError("run '" + store.record().run_id + "' has no evaluated generation yet");
  SeedReport report;
  report.seed = store.record().seed;
  report.generations = rows.back().index + 1;
  std::vector<std::uint64_t> evaluations_to(rows.size()), index(rows.size());
  std::vector<double> wall_to(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    report.evaluations += rows[i].evaluations;
    report.wall_s += rows[i].wall_time_s;
    evaluations_to[i] = report.evaluations;
    wall_to[i] = report.wall_s;
    index[i] = rows[i].index;
  }
  const auto every = std::max(1u, o.every);
  std::optional<hinton::NetSpec> best_net;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (index[i] % every != 0 && i + 1 != rows.size()) continue;
    const auto best = best_controller(store, index[i]);
    const auto course = run_course({best.controller}, randomised(o, o.runs)).at(0);
    SampledGeneration g{index[i], course.mean_cm_s, course.drift_deg_per_m, std::nullopt};
    // The gait check costs more than the course: only where a gait would change the report.
    const bool could_be_first = !report.first;
    const bool could_be_best = !report.best || course.mean_cm_s > report.best->at.speed_cm_s;
    if (walks(course, o) && (could_be_first || could_be_best)) {
      CourseOptions check;
      check.runs = 3;
      g.gait = check_controller_gait(best.controller, check, 8.0).pass;
      if (*g.gait) {
        const GaitAt at{index[i], evaluations_to[i], wall_to[i], course.mean_cm_s};
        if (could_be_first) report.first = at;
        if (could_be_best) {
          report.best = BestGait{at, {}, {}, analysis::net_size(best.controller)};
          best_net = best.controller;
        }
      }
    }
    report.sampled.push_back(g);
  }
  if (best_net) {
    CourseOptions nominal;
    nominal.runs = o.final_runs;
    report.best->nominal = run_course({*best_net}, nominal).at(0);
    report.best->randomised = run_course({*best_net}, randomised(o, o.final_runs)).at(0);
  }
  return report;
}

}  // namespace isee::cli
