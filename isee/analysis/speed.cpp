#include "isee/analysis/speed.hpp"

#include <cmath>
#include <stdexcept>

namespace isee::analysis {
namespace {

// Heading change from a to b, unwrapped across +-pi.
double heading_change(double a, double b) {
  double d = b - a;
  while (d > M_PI) d -= 2 * M_PI;
  while (d < -M_PI) d += 2 * M_PI;
  return d;
}

}  // namespace

CourseResult measure_course(const std::vector<Pose>& traj, const CourseSpec& spec) {
  std::size_t start = 0;
  while (start < traj.size() && traj[start].t < spec.flying_start_s) ++start;
  if (start + 1 >= traj.size())
    throw std::invalid_argument("the trajectory (" + std::to_string(traj.empty() ? 0.0 : traj.back().t) +
                                " s) ends before the flying start (" + std::to_string(spec.flying_start_s) + " s)");
  const Pose& p0 = traj[start];
  CourseResult r;
  double heading = 0.0;  // accumulated, so a slow turn is not folded back
  for (std::size_t i = start + 1; i < traj.size(); ++i) {
    heading += heading_change(traj[i - 1].yaw, traj[i].yaw);
    const double progress = traj[i].x - p0.x;
    if (progress >= spec.distance_m) {
      // Interpolate the crossing between the two ticks around it.
      const double prev = traj[i - 1].x - p0.x;
      const double frac = progress > prev ? (spec.distance_m - prev) / (progress - prev) : 1.0;
      const double t_cross = traj[i - 1].t + frac * (traj[i].t - traj[i - 1].t);
      r.reached = true;
      r.time_s = t_cross - p0.t;
      r.speed_cm_s = 100.0 * spec.distance_m / r.time_s;
      r.drift_deg_per_m = std::abs(heading) * 180.0 / M_PI / spec.distance_m;
      r.lateral_m = traj[i].y - p0.y;
      return r;
    }
  }
  const Pose& end = traj.back();
  r.time_s = end.t - p0.t;
  const double progress = end.x - p0.x;
  r.speed_cm_s = r.time_s > 0 ? 100.0 * progress / r.time_s : 0.0;
  r.drift_deg_per_m = progress > 0.01 ? std::abs(heading) * 180.0 / M_PI / progress : 0.0;
  r.lateral_m = end.y - p0.y;
  return r;
}

}  // namespace isee::analysis
