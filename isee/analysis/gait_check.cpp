#include "isee/analysis/gait_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace isee::analysis {
namespace {

std::string fmt(const char* f, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

GaitReport check_gait(const std::vector<GaitSample>& s, double stride_hz, const GaitLimits& lim) {
  if (!(stride_hz > 0.0)) throw std::invalid_argument("stride frequency must be > 0");
  if (s.size() < 3) throw std::invalid_argument("too few samples for a gait check");
  const double span = s.back().t - s.front().t;
  const auto cycles = static_cast<unsigned>(std::floor(span * stride_hz));
  if (cycles < 2) throw std::invalid_argument("fewer than two stride cycles recorded");
  const std::size_t n_paws = s.front().paws.size();
  for (const auto& x : s)
    if (x.paws.size() != n_paws) throw std::invalid_argument("samples have different numbers of paws");

  GaitReport r;
  r.stride_hz = stride_hz;
  r.cycles = cycles;
  r.trunk_speed_m_s = (s.back().x - s.front().x) / span;
  r.min_height_m = s.front().z;
  for (const auto& x : s) {
    r.min_height_m = std::min(r.min_height_m, x.z);
    r.mean_height_m += x.z / s.size();
    r.max_abs_roll_rad = std::max(r.max_abs_roll_rad, std::abs(x.roll));
    r.max_abs_pitch_rad = std::max(r.max_abs_pitch_rad, std::abs(x.pitch));
  }

  // Stride cycles are windows of 1 / stride_hz from the first sample; a paw lifts off in a cycle
  // if it carries less than the stance force at some tick of it.
  double slip_sum = 0;
  std::size_t slip_n = 0;
  double min_liftoff = 1.0;
  for (std::size_t p = 0; p < n_paws; ++p) {
    PawReport pr;
    std::vector<bool> lifted(cycles, false);
    std::size_t stance = 0, moving = 0;
    double slip = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const bool down = s[k].paws[p].force > lim.stance_force_n;
      stance += down;
      const auto c = static_cast<std::size_t>(std::floor((s[k].t - s.front().t) * stride_hz));
      if (!down && c < cycles) lifted[c] = true;
      if (down) {
        slip += std::hypot(s[k].paws[p].vx, s[k].paws[p].vy);
        ++moving;
      }
    }
    pr.liftoff_fraction = static_cast<double>(std::count(lifted.begin(), lifted.end(), true)) / cycles;
    pr.duty = static_cast<double>(stance) / s.size();
    pr.slip_m_s = moving ? slip / moving : 0.0;
    slip_sum += slip;
    slip_n += moving;
    min_liftoff = std::min(min_liftoff, pr.liftoff_fraction);
    r.paws.push_back(pr);
  }
  const double mean_slip = slip_n ? slip_sum / slip_n : 0.0;
  r.slip_ratio = r.trunk_speed_m_s > 0 ? mean_slip / r.trunk_speed_m_s : INFINITY;

  r.height_ok = r.min_height_m >= lim.min_height_m;
  r.tilt_ok = r.max_abs_roll_rad <= lim.max_tilt_rad && r.max_abs_pitch_rad <= lim.max_tilt_rad;
  r.liftoff_ok = min_liftoff >= lim.min_liftoff;
  r.slip_ok = r.slip_ratio <= lim.max_slip_ratio;
  if (!r.height_ok)
    r.problems.push_back(fmt("trunk height fell to %.3f m (limit %.3f m)", r.min_height_m, lim.min_height_m));
  if (!r.tilt_ok)
    r.problems.push_back(fmt("trunk tilted to roll %.2f / pitch %.2f rad", r.max_abs_roll_rad, r.max_abs_pitch_rad) +
                         fmt(" (limit %.2f rad)", lim.max_tilt_rad, 0));
  if (!r.liftoff_ok)
    r.problems.push_back(fmt("a paw lifted off in only %.0f%% of the stride cycles (limit %.0f%%)", 100 * min_liftoff,
                             100 * lim.min_liftoff));
  if (!r.slip_ok)
    r.problems.push_back(fmt("stance slip is %.2f of the trunk speed (limit %.2f)", r.slip_ratio, lim.max_slip_ratio));
  return r;
}

}  // namespace isee::analysis
