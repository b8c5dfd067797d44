// bench_yars_physics [--robot NAME] [--ticks N] [--rounds R] [--substeps K]
// Side by side in one run: control ticks per second of yars in-process (Episode::step with the sine
// gait) and of a minimal raw-ODE loop of the same model (raw_ode_loop.cpp); prints the ratio
// (goal >= 0.95) and the real-time factor per core (goal >= 150). Rounds alternate between the two
// so that machine load affects both alike; the best round of each counts. Times are the thread's CPU
// time (CLOCK_THREAD_CPUTIME_ID), i.e. per core, so a shared machine does not distort them much.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "raw_ode_loop.hpp"
#include "yars/core/episode.hpp"
#include "yars/core/sine_gait.hpp"
#include "yars/load/robot_loader.hpp"

namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  std::string robot = "aibo";
  std::uint32_t ticks = 2500;
  int rounds = 5, substeps = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--robot"))
      robot = argv[i + 1];
    else if (!std::strcmp(argv[i], "--ticks"))
      ticks = static_cast<std::uint32_t>(std::atol(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--rounds"))
      rounds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--substeps"))
      substeps = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: bench_yars_physics [--robot NAME] [--ticks N] [--rounds R] [--substeps K]\n");
      return 2;
    }
  }
  try {
    const auto model = yars::load_robot(robot);
    if (substeps <= 0) substeps = model->substeps;
    double best_yars = 1e300, best_raw = 1e300, x_yars = 0, x_raw = 0;
    for (int r = 0; r < rounds; ++r) {
      double t0 = cpu_seconds();
      yars::EpisodeSpec spec;
      spec.substeps = substeps;
      spec.max_steps = ticks;
      yars::Episode e(model, spec);
      while (!e.observation().done) e.step(yars::sine_gait_commands(*model, e.observation().t));
      best_yars = std::min(best_yars, cpu_seconds() - t0);
      x_yars = e.observation().observables[0];

      t0 = cpu_seconds();
      x_raw = yars::bench::run_raw_ode(*model, ticks, substeps);
      best_raw = std::min(best_raw, cpu_seconds() - t0);
    }
    const double yars_rate = ticks / best_yars, raw_rate = ticks / best_raw;
    std::printf(
        "robot %s, %d substeps of %.2f ms (dWorldStep), %u ticks x %d rounds, best round each, thread CPU time\n",
        model->name.c_str(), substeps, 1000.0 * model->control_period_s / substeps, ticks, rounds);
    std::printf("yars Episode::step : %9.0f ticks/s  real-time factor %6.1f  (final x %.4f m)\n", yars_rate,
                yars_rate * model->control_period_s, x_yars);
    std::printf("raw ODE loop       : %9.0f ticks/s  real-time factor %6.1f  (final x %.4f m)\n", raw_rate,
                raw_rate * model->control_period_s, x_raw);
    std::printf("ratio yars/raw     : %9.3f  (goal >= 0.95)\n", yars_rate / raw_rate);
    std::printf("real-time per core : %9.1f  (goal >= 150)\n", yars_rate * model->control_period_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
