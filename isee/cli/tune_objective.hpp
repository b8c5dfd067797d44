#pragma once
// What isee tune optimises: a controller's named parameters (as isee sweep names them) scored by
// the test course under randomisation, a fall and a failed gait check counting as penalties, so
// a tuned gait is robust by construction. A candidate's course runs are tasks of a farm
// evaluator (evosun::RunEvaluator: in process, or the workers of a farm), scored by the
// course_speed term, which measures what isee speed measures; the same tasks give the same
// scores wherever they run.
#include <cstdint>
#include <string>
#include <vector>

#include "evosun/run/run_evaluator.hpp"
#include "hinton/core/net_spec.hpp"
#include "isee/analysis/net_params.hpp"
#include "isee/cli/course.hpp"

namespace isee::cli {

inline constexpr double kFallPenaltyCmS = 20.0;       // per fall, as a fraction of the runs
inline constexpr double kGaitCheckPenaltyCmS = 20.0;  // a candidate that fails isee gait

struct TunedParam {
  std::string name;  // as isee sweep names it, e.g. "w:47:28+w:45:39" or "w:45:44+-w:44:45"
  std::vector<analysis::ParamRef> refs;
  double start = 0, lower = 0, upper = 0;
};

// "P" or "P=LO:HI"; without bounds, the start value +- max(50 % of it, 0.1). Throws
// std::invalid_argument naming what is wrong (a parameter the network lacks, bad bounds, a start
// value outside them).
TunedParam parse_tuned_param(const std::string& text, const hinton::NetSpec& net);

// `net` with parameter i set to x[i].
hinton::NetSpec with_values(const hinton::NetSpec& net, const std::vector<TunedParam>& params,
                            const std::vector<double>& x);

// How much of isee gait a candidate must pass.
enum class GaitCheck {
  None,
  Runs,  // the checks of one nominal run (height, tilt, lift-off, stance slip): cheap, for the search
  Full,  // isee gait as it is: 3 runs of 8 s and the halved physics step (noisy on fewer runs)
};

struct TuneSetup {
  hinton::NetSpec net;
  std::vector<TunedParam> params;
  CourseOptions course;  // runs per candidate, randomisation; the seed is the generation's
  GaitCheck gait_check = GaitCheck::Runs;
  std::uint64_t seed = 1;
};

struct CandidateScore {
  double score = 0;  // mean course speed - the penalties (cm/s)
  double mean_cm_s = 0;
  unsigned fell = 0;
  bool gait_ok = true;
};

// The course seed of generation g's runs: every candidate of a generation meets the same
// conditions (common random numbers), and each generation other ones.
std::uint64_t generation_course_seed(std::uint64_t tune_seed, unsigned generation);

// The evaluation of one course run of a candidate (seeded per task): as isee speed's episode
// (the file's settings, the course's conditions), scored by course_speed over the course's
// distance from the flying start. The evaluator of a tuning is made with it.
hinton::EvalSpec course_spec(const TuneSetup& setup, double control_period_s);

// A generation's candidates, all their course runs given to `evaluator` (made with course_spec)
// at once; the gait check, one short nominal run each, in process.
std::vector<CandidateScore> score_candidates(const TuneSetup& setup, evosun::RunEvaluator& evaluator,
                                             const std::vector<std::vector<double>>& xs, unsigned generation);

}  // namespace isee::cli
