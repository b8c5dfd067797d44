#pragma once
// The thesis's mapping between joint angles and the network's [-1, 1] (section 2.5.2): the negative
// part of a joint's range maps linearly onto [-1, 0] and the positive part onto [0, 1], so 0 rad is
// always 0. A range that does not contain 0 on its inside maps linearly onto [-1, 1] instead.
#include <algorithm>

#include "yars/core/robot_model.hpp"

namespace yars {

inline bool splits_at_zero(const Dof& d) { return d.lower < 0.0 && d.upper > 0.0; }

// Normalised value in [-1, 1] (clamped) -> angle in [lower, upper] (rad).
inline double to_angle(const Dof& d, double normalised) {
  const double v = std::clamp(normalised, -1.0, 1.0);
  if (splits_at_zero(d)) return v < 0.0 ? -v * d.lower : v * d.upper;
  return d.lower + (v + 1.0) * 0.5 * (d.upper - d.lower);
}

// Angle (rad) -> normalised value, not clamped (angles beyond the range give |value| > 1).
inline double to_normalised(const Dof& d, double angle) {
  if (splits_at_zero(d)) return angle < 0.0 ? -angle / d.lower : angle / d.upper;
  return 2.0 * (angle - d.lower) / (d.upper - d.lower) - 1.0;
}

}  // namespace yars
