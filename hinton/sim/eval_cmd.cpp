// `hinton eval --net FILE [--sim ENDPOINT] --steps N --seed S [--fitness TERMS] [--trace CSV] [--json]`
// evaluates one network in closed loop and prints the result.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/eval/gait_settings.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/eval_cmd.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "hinton/sim/remote_sim_port.hpp"
#include "yars/load/robot_loader.hpp"

namespace hinton {
namespace {

struct EvalArgs {
  std::string net, sim, robot, fitness, trace, env = "flat";
  std::uint32_t steps = 1250, warmup = 0, trials = 1;
  std::optional<std::uint32_t> updates;
  std::uint64_t seed = 0;
  std::optional<double> noise;
  std::optional<std::string> contact;
  std::optional<std::uint32_t> substeps;
  double mass = 0, strength = 0, friction = 0;
  bool json = false;
};

// "kind:channel[:weight[:deadband]]" separated by commas, e.g.
// "signed_square_sum:x:1,direction_changes:*.cmd:-0.5:0.02".
std::vector<FitnessTerm> parse_terms(const std::string& text) {
  std::vector<FitnessTerm> out;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ',')) {
    std::vector<std::string> parts;
    std::stringstream one(item);
    std::string p;
    while (std::getline(one, p, ':')) parts.push_back(p);
    if (parts.size() < 2 || parts.size() > 4)
      throw isee::InputError("--fitness term '" + item + "' is not kind:channel[:weight[:deadband]]");
    const auto kind = term_kind_from_name(parts[0]);
    if (!kind)
      throw isee::InputError("--fitness term '" + item + "': unknown kind '" + parts[0] +
                             "' (sum, sum_of_squares, signed_square_sum, final, mean, direction_changes)");
    FitnessTerm t{*kind, parts[1], 1.0, "", 0.0};
    try {
      if (parts.size() > 2) t.weight = std::stod(parts[2]);
      if (parts.size() > 3) t.deadband = std::stod(parts[3]);
    } catch (const std::exception&) {
      throw isee::InputError("--fitness term '" + item + "': weight and deadband must be numbers");
    }
    out.push_back(t);
  }
  return out;
}

// Writes `hinton eval --trace` rows: step,t,x,y,z,roll,pitch,yaw, sensors, motor commands,
// observables, neuron outputs (n<id>).
class TraceWriter {
 public:
  TraceWriter(const std::string& path, const SimLayout& layout) : out_(path), layout_(layout) {
    if (!out_) throw isee::InputError("cannot write trace file '" + path + "'");
    for (const char* name : {"x", "y", "z", "roll", "pitch", "yaw"}) {
      std::size_t k = layout.observables.size();
      for (std::size_t i = 0; i < layout.observables.size(); ++i)
        if (layout.observables[i] == name) k = i;
      pose_.push_back(k);
    }
  }
  void write(const TraceTick& t) {
    if (!header_) {
      out_ << "step,t,x,y,z,roll,pitch,yaw";
      for (const auto& s : layout_.sensors) out_ << "," << s;
      for (const auto& m : layout_.motors) out_ << "," << m;
      for (const auto& o : layout_.observables) out_ << "," << o;
      for (auto id : t.neuron_ids) out_ << ",n" << id;
      out_ << "\n";
      header_ = true;
    }
    const auto& o = t.observation;
    out_ << o.step << "," << isee::json_number(o.t);
    for (auto k : pose_) out_ << "," << (k < o.observables.size() ? isee::json_number(o.observables[k]) : "nan");
    for (double v : o.sensors) out_ << "," << isee::json_number(v);
    for (double v : t.motors) out_ << "," << isee::json_number(v);
    for (double v : o.observables) out_ << "," << isee::json_number(v);
    for (double v : t.neuron_outputs) out_ << "," << isee::json_number(v);
    out_ << "\n";
  }

 private:
  std::ofstream out_;
  const SimLayout& layout_;
  std::vector<std::size_t> pose_;
  bool header_ = false;
};

}  // namespace

void add_eval_command(isee::Program& program) {
  auto a = std::make_shared<EvalArgs>();
  auto* cmd = program.add_command("eval", "Evaluate one network in closed loop with a simulator", [a] {
    EvalTask task;
    task.task_id = 1;
    task.network = load_net_file(isee::resolve_data_file(a->net));
    GaitSettings gait;
    try {
      gait = read_gait_settings(task.network);
    } catch (const std::invalid_argument& e) {
      throw isee::InputError(a->net + ": " + e.what());
    }
    auto& spec = task.spec;
    spec.steps = a->steps;
    spec.warmup_steps = a->warmup;
    spec.trial_seeds.clear();
    for (std::uint32_t k = 0; k < a->trials; ++k) spec.trial_seeds.push_back(a->seed + k);
    if (!a->fitness.empty()) spec.terms = parse_terms(a->fitness);
    spec.net_updates_per_tick = a->updates.value_or(gait.net_updates_per_tick.value_or(1));
    spec.sim.terrain = a->env == "barriers" ? SimSettings::Terrain::Barriers : SimSettings::Terrain::Flat;
    spec.sim.sensor_noise = a->noise;
    if (a->contact) spec.sim.contact_sensors = *a->contact == "on";
    spec.sim.substeps = a->substeps;
    spec.sim.rand_body_mass = a->mass;
    spec.sim.rand_motor_strength = a->strength;
    spec.sim.rand_ground_friction = a->friction;
    apply_gait_settings(gait, spec.sim);  // what the file was evolved with, unless a flag said otherwise
    if (auto errors = validation_errors(spec); !errors.empty()) throw isee::InputError(errors.front());

    std::unique_ptr<SimPort> port;
    if (a->sim.empty())
      port = std::make_unique<LocalSimPort>(yars::load_robot(gait_robot(gait, a->robot)), 1);
    else
      port = std::make_unique<RemoteSimPort>(a->sim, std::chrono::seconds(10), "hinton eval");
    std::unique_ptr<TraceWriter> trace;
    EvaluateOptions opt;
    opt.clock = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
    if (!a->trace.empty()) {
      trace = std::make_unique<TraceWriter>(a->trace, port->layout());
      opt.trace = [&](const TraceTick& t) { trace->write(t); };
    }
    std::vector<EvalTask> tasks{task};
    const auto r = evaluate(tasks, *port, opt).at(0);
    if (r.status == EvalStatus::Error) throw isee::InputError(r.error);
    if (a->json) {
      std::string out = "{\"fitness\": " + isee::json_number(r.fitness) +
                        ", \"status\": " + isee::json_string(std::string(eval_status_name(r.status))) +
                        ", \"ticks\": " + std::to_string(r.ticks) +
                        ", \"wall_time_s\": " + isee::json_number(r.wall_time_s) +
                        ", \"robot\": " + isee::json_string(port->layout().robot) + ", \"terms\": {";
      for (std::size_t i = 0; i < r.terms.size(); ++i)
        out += (i ? ", " : "") + isee::json_string(r.terms[i].name) + ": " + isee::json_number(r.terms[i].value);
      out += "}, \"trials\": [";
      for (std::size_t i = 0; i < r.trial_fitness.size(); ++i)
        out += (i ? ", " : "") + isee::json_number(r.trial_fitness[i]);
      out += "]}\n";
      std::fputs(out.c_str(), stdout);
    } else {
      std::printf("fitness %.10g  status %s  ticks %llu  wall %.3f s\n", r.fitness,
                  std::string(eval_status_name(r.status)).c_str(), static_cast<unsigned long long>(r.ticks),
                  r.wall_time_s);
      for (const auto& t : r.terms) std::printf("  %-32s %.10g\n", t.name.c_str(), t.value);
    }
    return isee::kExitOk;
  });
  cmd->add_option("--net", a->net, "Network file (JSON)")->required();
  cmd->add_option("--sim", a->sim, "Simulator endpoint speaking isee.sim (default: yars in process)");
  cmd->add_option("--robot", a->robot, "Robot of the in-process simulator (default: the file's metadata, else aibo)");
  cmd->add_option("--steps", a->steps, "Ticks per trial")->check(CLI::Range(1u, 100000000u))->capture_default_str();
  cmd->add_option("--warmup", a->warmup, "Ticks not counted by the fitness")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the first trial (trial k uses seed + k)")->capture_default_str();
  cmd->add_option("--trials", a->trials, "Trials, combined by their mean")
      ->check(CLI::Range(1u, 10000u))
      ->capture_default_str();
  cmd->add_option("--fitness", a->fitness, "Terms kind:channel[:weight[:deadband]],... (default signed_square_sum:x)");
  cmd->add_option("--updates-per-tick", a->updates, "Network updates per tick (default: the file's, else 1)")
      ->check(CLI::Range(1u, 100u));
  cmd->add_option("--env", a->env, "Environment")->check(CLI::IsMember({"flat", "barriers"}))->capture_default_str();
  cmd->add_option("--noise", a->noise, "Sensor noise sigma (default: the file's metadata, else the robot's)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--contact", a->contact, "Foot contact sensors on or off (default: the file's, else the robot's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--substeps", a->substeps, "Physics steps per tick (default: the file's, else the robot's)")
      ->check(CLI::Range(1u, 1000u));
  cmd->add_option("--mass", a->mass, "Randomise body masses by +-this fraction")->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--strength", a->strength, "Randomise motor strength by +-this fraction")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--friction", a->friction, "Randomise ground friction by +-this fraction")
      ->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--trace", a->trace, "Write one CSV row per tick to this file");
  cmd->add_flag("--json", a->json, "Print the result as JSON");
}

}  // namespace hinton
