#pragma once
// A fixed open-loop gait for scripted episodes (`yars episode --motors sine`), tests and the
// benchmark. For the Aibo channel layout (rf/rh/lh/lf legs, motors 1..3) it is a trot: diagonal
// legs in phase, each leg's motor 1 swinging sinusoidally and its knee lifting the paw while the
// leg swings forward; see docs/robot.md. Any other robot gets one sinusoid per motor.
#include <vector>

#include "yars/core/robot_model.hpp"

namespace yars {

struct SineGait {
  double frequency_hz = 4.0;  // stride frequency
  double swing_rad = 0.10;    // motor 1 amplitude (fore/aft swing)
  double lift_rad = 0.40;     // extra knee bend at mid-swing
  double knee_rad = 0.20;     // knee bend during stance
  double abduct_rad = 0.0;    // motor 2, constant
};

inline constexpr double kGenericSineHz = 0.5;         // other robots: frequency
inline constexpr double kGenericSineAmplitude = 0.5;  // other robots: normalised amplitude

// True if the model has the 12 Aibo motors rf1..lf3 (in any order).
bool has_aibo_layout(const RobotModel& model);

// Motor commands in [-1, 1] (describe() order) at time t (s).
std::vector<double> sine_gait_commands(const RobotModel& model, double t, const SineGait& gait = {});

}  // namespace yars
