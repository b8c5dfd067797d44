#pragma once
// Is it a gait or an exploit of the simulator? (isee gait, isee report). Per run, after the flying
// start: trunk height and tilt, paw lift-off per stride cycle, stance slip against trunk speed
// (analysis/gait_check.hpp); then the test-course speed with the physics step halved, which must
// stay within 5 %.
#include <cstdint>
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"
#include "isee/analysis/gait_check.hpp"
#include "isee/cli/course.hpp"

namespace isee::cli {

inline constexpr double kMaxStepChange = 0.05;  // speed change allowed when the physics step is halved
inline constexpr const char* kLegs[] = {"rf", "rh", "lh", "lf"};

struct GaitRun {
  std::uint64_t seed = 0;
  std::string status;  // ok, fell
  analysis::GaitReport report;
};

struct GaitVerdict {
  std::vector<GaitRun> runs;
  unsigned substeps = 0;
  double speed_cm_s = 0, halved_speed_cm_s = 0, change = 0;  // the physics-step check
  bool step_ok = false;
  bool pass = false;  // every run's checks and the step check
};

// `course.runs` runs of `seconds` after the flying start, then (with `halved_step`) the course
// with the physics step halved. Throws isee::InputError for a network that cannot run on the robot.
GaitVerdict check_controller_gait(const hinton::NetSpec& net, const CourseOptions& course, double seconds,
                                  bool halved_step = true);

}  // namespace isee::cli
