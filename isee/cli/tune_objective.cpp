#include "isee/cli/tune_objective.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/app.hpp"
#include "common/parse_number.hpp"
#include "common/rng.hpp"
#include "isee/cli/gait_run.hpp"

namespace isee::cli {
namespace {

double number(const std::string& text, const std::string& what) {
  const auto v = isee::parse_number(text);
  if (!v || !std::isfinite(*v)) throw std::invalid_argument(what + " '" + text + "' is not a number");
  return *v;
}

}  // namespace

TunedParam parse_tuned_param(const std::string& text, const hinton::NetSpec& net) {
  TunedParam p;
  const auto eq = text.find('=');
  p.name = text.substr(0, eq);
  p.refs = analysis::parse_params(p.name, net);
  p.start = analysis::value_of(net, p.refs);
  if (eq == std::string::npos) {
    const double half = std::max(0.5 * std::abs(p.start), 0.1);
    p.lower = p.start - half;
    p.upper = p.start + half;
    return p;
  }
  const std::string bounds = text.substr(eq + 1);
  const auto colon = bounds.find(':', 1);  // from 1: a lower bound may start with '-'
  if (colon == std::string::npos) throw std::invalid_argument("'" + text + "': bounds are LO:HI, e.g. 0.5:1.2");
  p.lower = number(bounds.substr(0, colon), "'" + text + "': the lower bound");
  p.upper = number(bounds.substr(colon + 1), "'" + text + "': the upper bound");
  if (!(p.lower < p.upper)) throw std::invalid_argument("'" + text + "': the lower bound must be below the upper");
  if (p.start < p.lower || p.start > p.upper)
    throw std::invalid_argument("'" + text + "': the network's value " + std::to_string(p.start) +
                                " is outside the bounds");
  return p;
}

hinton::NetSpec with_values(const hinton::NetSpec& net, const std::vector<TunedParam>& params,
                            const std::vector<double>& x) {
  auto out = net;
  for (std::size_t i = 0; i < params.size(); ++i) out = analysis::with_value(out, params[i].refs, x.at(i));
  return out;
}

std::uint64_t generation_course_seed(std::uint64_t tune_seed, unsigned generation) {
  // Kept below 2^32 so that a user can repeat a generation's runs with isee speed --seed.
  return 1 + derive_seed(tune_seed, {0x636f75727365, generation}) % 4'000'000'000ULL;  // "course"
}

hinton::EvalSpec course_spec(const TuneSetup& setup, double dt) {
  const auto& o = setup.course;
  // One task's episode is course_task's (as isee speed runs it) with the seed of the task.
  auto spec = course_task(setup.net, gait_settings_of(setup.net), o, 0, 0,
                          static_cast<std::uint32_t>(std::ceil((o.flying_start_s + o.max_s) / dt)))
                  .spec;
  // Counted from the first observation at or after the flying start, as measure_course does.
  std::uint32_t first = static_cast<std::uint32_t>(o.flying_start_s / dt);
  while (static_cast<double>(first) * dt < o.flying_start_s) ++first;
  while (first > 0 && static_cast<double>(first - 1) * dt >= o.flying_start_s) --first;
  spec.warmup_steps = first > 0 ? first - 1 : 0;
  spec.terms = {{hinton::TermKind::CourseSpeed, "x", 1.0, "course", 0.0, o.distance_m}};
  return spec;
}

std::vector<CandidateScore> score_candidates(const TuneSetup& setup, evosun::RunEvaluator& evaluator,
                                             const std::vector<std::vector<double>>& xs, unsigned generation) {
  std::vector<hinton::NetSpec> nets;
  for (const auto& x : xs) nets.push_back(with_values(setup.net, setup.params, x));
  const std::uint64_t course_seed = generation_course_seed(setup.seed, generation);
  const unsigned runs = setup.course.runs;
  std::vector<evosun::EvalTask> tasks;
  for (std::size_t i = 0; i < nets.size(); ++i)
    for (unsigned k = 0; k < runs; ++k) {
      evosun::EvalTask t;
      t.id = (std::uint64_t{generation} << 24) + i * runs + k;  // unique over the search
      t.generation = generation;
      t.network = nets[i];
      t.seed = course_seed + k;  // run k of every candidate meets the same conditions
      tasks.push_back(std::move(t));
    }
  const auto outcomes = evaluator.evaluate(tasks);
  std::vector<CandidateScore> out;
  for (std::size_t i = 0; i < nets.size(); ++i) {
    CandidateScore s;
    for (unsigned k = 0; k < runs; ++k) {
      const auto& r = outcomes.at(i * runs + k).result;
      if (r.status == hinton::EvalStatus::Error) throw InputError(r.error);
      s.mean_cm_s += r.terms.at(0).value / runs;
      s.fell += r.status == hinton::EvalStatus::Fell;
    }
    s.score = s.mean_cm_s - kFallPenaltyCmS * s.fell / std::max(1u, runs);
    out.push_back(s);
  }
  if (setup.gait_check == GaitCheck::None) return out;
  // An exploit of the simulator (a shin crawler, a skater; with Full also a dt-dependent
  // vibration) never wins. The checks run in process; a farm keeps serving its workers meanwhile.
  evaluator.while_idle([&] {
    const bool full = setup.gait_check == GaitCheck::Full;
    CourseOptions check;
    check.robot = setup.course.robot;
    check.runs = full ? 3 : 1;
    check.seed = full ? 1 : course_seed;  // Full: as isee gait runs it
    for (std::size_t i = 0; i < nets.size(); ++i) {
      out[i].gait_ok = check_controller_gait(nets[i], check, full ? 8.0 : 6.0, full).pass;
      if (!out[i].gait_ok) out[i].score -= kGaitCheckPenaltyCmS;
    }
  });
  return out;
}

}  // namespace isee::cli
