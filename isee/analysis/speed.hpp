#pragma once
// The thesis's test course in simulation (section 3.2): after a flying start, the time the trunk
// needs to cover 1 m along x; speed in cm/s and heading drift per metre. Pure functions over a
// recorded trajectory, so the measurement is testable on synthetic data.
#include <cstdint>
#include <string>
#include <vector>

namespace isee::analysis {

struct Pose {
  double t = 0, x = 0, y = 0, yaw = 0;  // s, m, m, rad
};

struct CourseSpec {
  double flying_start_s = 3.0;  // walk this long before the clock starts (reach a steady gait)
  double distance_m = 1.0;      // the course length along +x
};

struct CourseResult {
  bool reached = false;        // covered distance_m before the trajectory ended
  double time_s = 0;           // time for distance_m (or the time walked, if not reached)
  double speed_cm_s = 0;       // distance / time; if not reached: x progress / time walked
  double drift_deg_per_m = 0;  // |change of heading| per metre along x
  double lateral_m = 0;        // sideways displacement over the course
};

// Throws std::invalid_argument if the trajectory ends before the flying start.
CourseResult measure_course(const std::vector<Pose>& trajectory, const CourseSpec& spec);

}  // namespace isee::analysis
