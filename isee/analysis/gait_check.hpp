#pragma once
// Is it a gait? Checks that tell walking from exploiting the simulator (vibration-like shuffling,
// sliding, crawling on the shins, tumbling forward): trunk height and tilt stay in a walking
// range, every paw lifts off in most stride cycles, and a paw in stance stays where it is (slip
// well below trunk speed). Pure functions over a recorded trajectory, so they are testable on
// synthetic data; `isee gait` records it and adds the physics-step check (speed with the step
// halved).
#include <array>
#include <string>
#include <vector>

namespace isee::analysis {

struct PawSample {
  double force = 0;            // N, normal force
  double x = 0, y = 0, z = 0;  // m, lowest point of the paw
  double vx = 0, vy = 0;       // m/s, horizontal velocity of the leg's material there (slip)
};

struct GaitSample {
  double t = 0, x = 0, y = 0, z = 0, roll = 0, pitch = 0;  // s, m, rad (trunk)
  std::vector<PawSample> paws;
};

struct GaitLimits {
  double min_height_m = 0.10;    // trunk centre of mass never lower (standing: 0.17, fallen: 0.07)
  double max_tilt_rad = 0.35;    // |roll| and |pitch| never above (20 degrees)
  double stance_force_n = 0.5;   // a paw carrying more is in stance (the paw switch's threshold)
  double min_liftoff = 0.75;     // fraction of stride cycles in which every paw leaves the ground
  double max_slip_ratio = 0.25;  // mean paw speed in stance / trunk speed
};

struct PawReport {
  double liftoff_fraction = 0;  // stride cycles with at least one tick off the ground
  double duty = 0;              // fraction of ticks in stance
  double slip_m_s = 0;          // mean horizontal speed while in stance
};

struct GaitReport {
  double stride_hz = 0;        // from the caller (dominant frequency of the swing motors)
  unsigned cycles = 0;         // whole stride cycles analysed
  double trunk_speed_m_s = 0;  // x progress / time
  double min_height_m = 0, mean_height_m = 0, max_abs_roll_rad = 0, max_abs_pitch_rad = 0;
  std::vector<PawReport> paws;
  double slip_ratio = 0;  // mean stance slip over all paws / trunk speed
  bool height_ok = false, tilt_ok = false, liftoff_ok = false, slip_ok = false;
  std::vector<std::string> problems;  // one line per failed check
  bool ok() const { return problems.empty(); }
};

// `samples`: consecutive ticks of steady walking; `stride_hz` > 0. Throws std::invalid_argument
// if fewer than two whole stride cycles are covered or the paws' counts differ.
GaitReport check_gait(const std::vector<GaitSample>& samples, double stride_hz, const GaitLimits& limits = {});

}  // namespace isee::analysis
