#include "isee/cli/gait_run.hpp"

#include <cmath>

#include "common/input_error.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/analysis/spectrum.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

struct Recorded {
  std::vector<analysis::GaitSample> samples;
  std::vector<double> swing;  // rf1.q, for the stride frequency
};

}  // namespace

GaitVerdict check_controller_gait(const hinton::NetSpec& net, const CourseOptions& course, double seconds,
                                  bool halved_step) {
  const auto gait = gait_settings_of(net);
  const auto model = yars::load_robot(hinton::gait_robot(gait, course.robot));
  const hinton::LocalLanes lanes(model, 2);
  const auto& layout = lanes.ports()[0]->layout();
  const std::size_t ix = observable_index(layout.observables, "x"), iy = observable_index(layout.observables, "y"),
                    iz = observable_index(layout.observables, "z"),
                    iroll = observable_index(layout.observables, "roll"),
                    ipitch = observable_index(layout.observables, "pitch"),
                    iswing = observable_index(layout.observables, "rf1.q");
  std::vector<std::size_t> iforce, ipaw;
  for (const char* leg : kLegs) {
    iforce.push_back(observable_index(layout.observables, std::string(leg) + ".paw_force"));
    ipaw.push_back(observable_index(layout.observables, std::string(leg) + ".paw_x"));
  }
  const double period = layout.control_period_s;
  const auto skip = static_cast<std::uint64_t>(std::llround(course.flying_start_s / period));
  const auto steps = static_cast<std::uint32_t>(skip + std::llround(seconds / period));
  std::vector<hinton::EvalTask> tasks;
  for (unsigned k = 0; k < course.runs; ++k) tasks.push_back(course_task(net, gait, course, k, k, steps));
  std::vector<Recorded> rec(tasks.size());
  hinton::EvaluateOptions opt;
  opt.trace = [&](const hinton::TraceTick& tick) {
    if (tick.observation.step <= skip) return;
    const auto& v = tick.observation.observables;
    analysis::GaitSample s{tick.observation.t, v[ix], v[iy], v[iz], v[iroll], v[ipitch], {}};
    for (std::size_t p = 0; p < iforce.size(); ++p)
      s.paws.push_back({v[iforce[p]], v[ipaw[p]], v[ipaw[p] + 1], v[ipaw[p] + 2], v[ipaw[p] + 3], v[ipaw[p] + 4]});
    rec[tick.task_id].samples.push_back(std::move(s));
    rec[tick.task_id].swing.push_back(v[iswing]);
  };
  const auto results = hinton::evaluate_in_lanes(tasks, lanes.ports(), opt);
  GaitVerdict verdict;
  verdict.pass = true;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    if (results[k].status == hinton::EvalStatus::Error) throw InputError(results[k].error);
    GaitRun run;
    run.seed = tasks[k].spec.trial_seeds[0];
    run.status = std::string(hinton::eval_status_name(results[k].status));
    try {
      if (rec[k].swing.size() < 8) throw std::invalid_argument("too few samples");
      run.report =
          analysis::check_gait(rec[k].samples, analysis::dominant_tone(rec[k].swing, 1.0 / period).frequency_hz);
    } catch (const std::invalid_argument& e) {
      run.report.problems.push_back(std::string("no steady walking to check (") + e.what() + ")");
    }
    if (results[k].status != hinton::EvalStatus::Ok) run.report.problems.push_back("the episode ended: " + run.status);
    verdict.pass = verdict.pass && run.report.ok();
    verdict.runs.push_back(std::move(run));
  }
  if (!halved_step) return verdict;
  // The physics step halved: the same course with twice the substeps.
  CourseOptions normal = course, fine = course;
  verdict.substeps = course.sim.substeps.value_or(gait.substeps.value_or(static_cast<unsigned>(model->substeps)));
  normal.sim.substeps = verdict.substeps;
  fine.sim.substeps = 2 * verdict.substeps;
  verdict.speed_cm_s = run_course({net}, normal).at(0).mean_cm_s;
  verdict.halved_speed_cm_s = run_course({net}, fine).at(0).mean_cm_s;
  verdict.change = verdict.speed_cm_s != 0 ? verdict.halved_speed_cm_s / verdict.speed_cm_s - 1.0 : INFINITY;
  verdict.step_ok = std::abs(verdict.change) <= kMaxStepChange;
  verdict.pass = verdict.pass && verdict.step_ok;
  return verdict;
}

}  // namespace isee::cli
