#include "yars/cli/episode_command.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "yars/cli/episode_csv.hpp"
#include "yars/core/episode.hpp"
#include "yars/core/joint_mapping.hpp"
#include "yars/core/sine_gait.hpp"
#include "yars/load/robot_loader.hpp"

namespace yars {
namespace {

struct EpisodeArgs {
  std::string robot = "aibo";
  std::uint64_t seed = 0;
  std::uint32_t steps = 1250;
  std::string motors = "sine";
  std::string env = "flat";
  std::optional<int> substeps;
  std::optional<double> noise;
  std::string csv;
};

// Closes the CSV file unless it is stdout.
struct CsvFile {
  explicit CsvFile(const std::string& path) {
    if (path.empty()) return;
    if (path == "-") {
      file = stdout;
      return;
    }
    file = std::fopen(path.c_str(), "w");
    if (file == nullptr) throw isee::InputError("--csv: cannot write '" + path + "'");
    owned = true;
  }
  ~CsvFile() {
    if (owned) std::fclose(file);
  }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  std::FILE* file = nullptr;
  bool owned = false;
};

int run_episode(const EpisodeArgs& a) {
  const auto model = load_robot(a.robot);
  EpisodeSpec spec;
  spec.seed = a.seed;
  spec.max_steps = a.steps;
  spec.environment.terrain = a.env == "barriers" ? Terrain::Barriers : Terrain::Flat;
  spec.substeps = a.substeps;
  spec.sensor_noise = a.noise;
  const bool cart_pole = model->cart_pole.has_value();
  if (cart_pole && a.motors == "sine")
    throw isee::InputError("--motors sine is the trot of a legged robot; the cart-pole takes --motors zero");
  Episode episode(model, spec);
  const RobotDescription d = describe(*model);

  CsvFile csv(a.csv);
  std::vector<double> commands(d.motors.size(), 0.0);
  if (csv.file != nullptr && cart_pole) {
    write_csv_header(csv.file, d, true);
    write_csv_row(csv.file, episode.observation(), commands, true);
  } else if (csv.file != nullptr) {
    write_csv_header(csv.file, d);
    // Row 0 shows the servo targets before the first command: the start pose.
    std::vector<double> hold(model->dofs.size());
    for (int i = 0; i < model->n_dof(); ++i)
      hold[i] = to_normalised(model->dofs[i], episode.observation().observables[kObservablePoseCount + 3 * i]);
    write_csv_row(csv.file, episode.observation(), hold);
  }
  const double x0 = episode.observation().observables[0], y0 = episode.observation().observables[1];
  while (!episode.observation().done) {
    const double t = episode.observation().t;
    if (a.motors == "sine") commands = sine_gait_commands(*model, t);
    const Observation& obs = episode.step(commands);
    if (csv.file != nullptr) write_csv_row(csv.file, obs, commands, cart_pole);
  }
  if (csv.file != nullptr && std::fflush(csv.file) != 0) throw isee::InputError("--csv: write failed");

  const Observation& end = episode.observation();
  if (cart_pole) {
    std::fprintf(stderr, "%s: %llu steps (%.3f s), cart at x %.4f m, status %s\n", model->name.c_str(),
                 static_cast<unsigned long long>(end.step), end.t, end.observables[0],
                 std::string(to_string(end.status)).c_str());
    return isee::kExitOk;
  }
  const double dx = end.observables[0] - x0, dy = end.observables[1] - y0;
  std::fprintf(stderr,
               "%s: %llu steps (%.3f s), dx %.4f m, dy %.4f m, distance %.4f m, mean speed %.2f cm/s, status %s\n",
               model->name.c_str(), static_cast<unsigned long long>(end.step), end.t, dx, dy, std::hypot(dx, dy),
               end.t > 0 ? 100.0 * dx / end.t : 0.0, std::string(to_string(end.status)).c_str());
  return isee::kExitOk;
}

}  // namespace

void add_episode_command(isee::Program& program) {
  auto a = std::make_shared<EpisodeArgs>();
  auto* cmd = program.add_command("episode", "Run one scripted episode in-process and write its trajectory as CSV",
                                  [a] { return run_episode(*a); });
  cmd->add_option("--robot", a->robot,
                  "Robot name (aibo, aibo-nopaws, arm, single-pole, double-pole) or path to a .urdf/.yaml file")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Episode seed (sensor noise, randomisation)")->capture_default_str();
  cmd->add_option("--steps", a->steps, "Control ticks to run (8 ms on the Aibo; stops earlier if the robot falls)")
      ->check(CLI::Range(1u, 100000000u))
      ->capture_default_str();
  cmd->add_option("--motors", a->motors, "Motor script: zero (all commands 0) or sine (the trot of docs/robot.md)")
      ->check(CLI::IsMember({"zero", "sine"}))
      ->capture_default_str();
  cmd->add_option("--env", a->env, "Environment: flat or barriers")
      ->check(CLI::IsMember({"flat", "barriers"}))
      ->capture_default_str();
  cmd->add_option("--substeps", a->substeps, "Physics steps per control tick (default: robot file)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--noise", a->noise, "Sensor noise sigma, normalised units (default: robot file)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--csv", a->csv, "Write the trajectory CSV to FILE ('-' = stdout)");
}

}  // namespace yars
