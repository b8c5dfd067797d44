// `isee run CONFIG --run-dir DIR [--seed S] [--generations G] [--workers N] [--inline]` and
// `isee resume DIR [--generations G] [--inline] [--workers N]`.
// By default the farm runs as separate processes on this machine: evosun and per worker a hinton
// worker with yars inside it (--simulator-processes: a yars process per worker, as on a cluster),
// supervised until the run ends. --inline evaluates in this
// process instead (same results, handy for debugging). --keys DIR secures the farm with CURVE:
// key pairs evosun, yars, hinton and operator are made in DIR unless there, and every daemon gets
// its flags (docs/protocols/farm.md, "Security").
#include <spdlog/spdlog.h>
#include <stdlib.h>

#include <atomic>
#include <csignal>  // SIGINT for the supervised evosun
#include <filesystem>
#include <sstream>
#include <thread>

#include "common/curve_keys.hpp"
#include "common/paths.hpp"
#include "common/stop_signal.hpp"
#include "evosun/run/inline_evaluator.hpp"
#include "evosun/run/session.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/run_inline.hpp"
#include "isee/launch/local_workers.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

// Where a local farm's evosun listens for workers: loopback, a free port. --bind opens it to
// workers on other machines, which then join the launcher's own.
constexpr const char* kLocalBind = "tcp://127.0.0.1:*";

// How the farm's processes start on this machine.
struct FarmArgs {
  unsigned capacity = hinton::wire::kDefaultCapacity;
  bool simulator_processes = false;  // a yars process per worker instead of yars inside it
  std::size_t in_flight = 0;         // with simulator processes; 0 = launch::local_in_flight
  std::string keys;                  // CURVE key directory, empty = plaintext
  std::string bind = kLocalBind;
};

struct RunArgs {
  evosun::NewRunArgs run;
  bool inline_eval = false;
  FarmArgs farm;
};

// The key pairs of a local secure farm in `dir`: made when missing, used when present.
void ensure_farm_keys(const std::filesystem::path& dir) {
  for (const char* name : {"evosun", "yars", "hinton", "operator"}) {
    const bool secret = std::filesystem::exists(dir / (std::string(name) + ".key"));
    const bool pub = std::filesystem::exists(dir / (std::string(name) + ".pub"));
    if (secret != pub)
      throw InputError("key directory '" + dir.string() + "' has " + name +
                       (secret ? ".key without .pub" : ".pub without .key") +
                       "; remove it or make the pair with isee keygen --force");
    if (secret) {
      (void)curve::load_secret_key(dir / (std::string(name) + ".key"));  // a bad file is reported now, by name
      continue;
    }
    curve::write_key_pair(dir, name, curve::generate_key_pair(), false);
    spdlog::info("made the CURVE key pair {}/{}.key, .pub", dir.string(), name);
  }
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all, std::filesystem::perm_options::replace);
}

// Starts evosun with `evosun_args`, then the local workers (launch::start_local_workers);
// supervises them until evosun exits. Returns evosun's exit code.
int run_farm(std::vector<std::string> evosun_args, const std::string& robot, unsigned workers, const FarmArgs& farm,
             const std::string& run_id, const std::string& log_level) {
  const std::string& keys = farm.keys;
  const std::string& bind = farm.bind;
  if (!keys.empty()) ensure_farm_keys(keys);
  if (keys.empty() && bind.rfind("tcp://127.", 0) != 0 && bind.rfind("tcp://localhost:", 0) != 0 &&
      bind.rfind("ipc://", 0) != 0)
    spdlog::warn("evosun listens on {} without CURVE: anyone who reaches it can join the farm (see --keys)", bind);
  char tmpl[] = "/tmp/isee-XXXXXX";
  if (::mkdtemp(tmpl) == nullptr) throw std::runtime_error("cannot create a socket directory in /tmp");
  const std::filesystem::path sockets(tmpl);
  (void)stop_signals();
  int code = kExitFailure;
  {
    launch::Supervisor sup;
    evosun_args.insert(evosun_args.begin(), sibling_executable("evosun").string());
    // A control endpoint we know, so the user can watch the run (isee status, isee dashboard).
    const std::string control = "ipc://" + (sockets / "control").string();
    for (const auto& a : {"--bind", bind.c_str(), "--control", control.c_str(), "--log-level"})
      evosun_args.emplace_back(a);
    evosun_args.push_back(log_level);
    evosun_args.insert(evosun_args.end(), {"--min-workers", std::to_string(workers)});  // they start together
    for (auto& f : launch::key_flags(keys, "evosun")) evosun_args.push_back(std::move(f));
    const auto server = sup.start({"evosun", evosun_args, true, false}, std::chrono::seconds(60)).endpoint;
    launch::start_local_workers(sup, {server, robot, workers, farm.capacity, run_id, log_level, keys, sockets,
                                      farm.simulator_processes, farm.in_flight});
    const std::string operator_keys =
        keys.empty() ? "" : " --server-key " + keys + "/evosun.pub --curve-secret " + keys + "/operator.key";
    spdlog::info("farm up: evosun at {}, {} worker(s){}{}", server, workers,
                 farm.simulator_processes ? " with their simulators" : " (yars inside each)",
                 keys.empty() ? "" : ", CURVE with the keys in " + keys);
    spdlog::info("watch it live: isee dashboard --server {}{} (then open http://127.0.0.1:8080)", control,
                 operator_keys);
    bool stopping = false;
    for (;;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (stop_requested() && !stopping) {
        stopping = true;
        spdlog::info("stopping: evosun finishes at the last checkpoint");
        sup.signal("evosun", SIGINT);
      }
      bool evosun_done = false;
      for (auto& [name, status] : sup.poll())
        if (name == "evosun") {
          code = launch::exit_code(status);
          evosun_done = true;
        }
      if (evosun_done) break;
    }
    sup.stop_all();
  }
  std::error_code ec;
  std::filesystem::remove_all(sockets, ec);
  return code;
}

// The last log line of a run: how to look at what it evolved.
int hint_after(int code, const std::string& run_dir) {
  if (code == kExitOk)
    spdlog::info(
        "see what it evolved: isee report {0} --out {0}/report.html, then open {0}/report.html in a browser "
        "(or isee best {0} --out best.json && isee replay --net best.json)",
        run_dir);
  return code;
}

}  // namespace

int run_inline(evosun::Session& session, std::optional<unsigned> threads_override) {
  const unsigned threads = std::max(1u, threads_override.value_or(session.store.record().workers));
  const hinton::LocalLanes lanes(yars::load_robot(session.experiment.robot), threads);
  evosun::InlineEvaluator evaluator(lanes.ports(), session.experiment.evaluation);
  return evosun::drive_session(session, evaluator, stop_signals(), std::to_string(threads) + " thread(s) in process");
}

bool inline_run_interrupted() { return stop_requested(); }

void add_run_commands(Program& program) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = program.add_command("run", "Start a new evolution run of an experiment", [a, &program] {
    std::ostringstream line;
    line << "isee run " << a->run.config << " --run-dir " << a->run.run_dir;
    if (a->run.seed) line << " --seed " << *a->run.seed;
    if (a->run.generations) line << " --generations " << *a->run.generations;
    if (a->run.workers) line << " --workers " << *a->run.workers;
    if (a->inline_eval) line << " --inline";
    a->run.command_line = line.str();
    if (a->inline_eval) {
      auto session = evosun::start_session(a->run);
      return hint_after(run_inline(session), a->run.run_dir);
    }
    // Validate here too, so a bad file is reported once, before any process starts.
    const auto experiment = evosun::load_experiment(resolve_data_file(a->run.config));
    const unsigned workers = a->run.workers.value_or(experiment.workers);
    std::vector<std::string> args{"--config",  resolve_data_file(a->run.config).string(),
                                  "--run-dir", a->run.run_dir,
                                  "--workers", std::to_string(workers)};
    if (a->run.seed) args.insert(args.end(), {"--seed", std::to_string(*a->run.seed)});
    if (a->run.generations) args.insert(args.end(), {"--generations", std::to_string(*a->run.generations)});
    const std::string run_id = std::filesystem::path(a->run.run_dir).filename().string();
    return hint_after(run_farm(args, experiment.robot, workers, a->farm, run_id, program.log_level()), a->run.run_dir);
  });
  cmd->add_option("config", a->run.config, "Experiment file (YAML), e.g. experiments/demo.yaml")->required();
  cmd->add_option("--run-dir", a->run.run_dir, "Directory for the run (holds run.db)")->required();
  cmd->add_option("--seed", a->run.seed, "Run seed (default: the experiment's)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--generations", a->run.generations, "Generation budget (default: the experiment's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--workers", a->run.workers, "Workers (default: the experiment's)")->check(CLI::Range(1u, 1024u));
  cmd->add_flag("--inline", a->inline_eval, "Evaluate in this process (threads) instead of a farm of processes");
  cmd->add_option("--capacity", a->farm.capacity, "Tasks per worker at once")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str()
      ->excludes("--inline");
  cmd->add_flag("--simulator-processes", a->farm.simulator_processes,
                "Each worker's simulator as a process of its own (yars serve), as on a cluster, instead of yars "
                "inside the worker")
      ->excludes("--inline");
  cmd->add_option("--in-flight", a->farm.in_flight,
                  "With --simulator-processes: batches each worker keeps in flight on its simulator (default: 1, "
                  "lockstep, when the workers fill this machine's cores, else 4)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{64}))
      ->needs("--simulator-processes");
  cmd->add_option("--keys", a->farm.keys,
                  "Secure the farm with CURVE: key directory (key pairs made there when missing)")
      ->excludes("--inline");
  cmd->add_option("--bind", a->farm.bind,
                  "Endpoint evosun listens on for workers, e.g. tcp://0.0.0.0:5555 so that workers on other "
                  "machines join the local ones")
      ->capture_default_str()
      ->excludes("--inline");

  auto dir = std::make_shared<std::string>();
  auto gens = std::make_shared<std::optional<std::uint64_t>>();
  auto inline_resume = std::make_shared<bool>(false);
  auto resume_farm = std::make_shared<FarmArgs>();
  auto resume_workers = std::make_shared<std::optional<unsigned>>();
  auto* res = program.add_command(
      "resume", "Continue a stopped or killed run with its recorded settings",
      [dir, gens, inline_resume, resume_farm, resume_workers, &program] {
        // A run is a function of its config and seed, not of how it is evaluated: it may resume
        // in process after a farm start and the other way round, with any number of workers.
        if (*inline_resume) {
          auto session = evosun::resume_session(*dir, *gens);
          return hint_after(run_inline(session, *resume_workers), *dir);
        }
        // Validate and look, without writing: evosun --resume records the resume (and a new budget).
        const auto preview = evosun::preview_resume(*dir, *gens);
        if (preview.finished) {
          spdlog::info("the run in '{}' is finished (generation {})", *dir, preview.generation);
          return kExitOk;
        }
        const unsigned workers = resume_workers->value_or(preview.workers);
        const std::string robot = preview.robot;
        std::vector<std::string> args{"--resume", *dir};
        if (*gens) args.insert(args.end(), {"--generations", std::to_string(**gens)});
        const std::string run_id = std::filesystem::path(*dir).filename().string();
        return hint_after(run_farm(args, robot, workers, *resume_farm, run_id, program.log_level()), *dir);
      });
  res->add_option("dir", *dir, "Run directory")->required();
  res->add_option("--generations", *gens, "New generation budget (recorded in the run)")->check(CLI::PositiveNumber);
  res->add_flag("--inline", *inline_resume, "Evaluate in this process instead of a farm of processes");
  res->add_option("--workers", *resume_workers, "Workers (threads with --inline); default: as the run started")
      ->check(CLI::Range(1u, 1024u));
  res->add_option("--capacity", resume_farm->capacity, "Tasks per worker at once (as for isee run)")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str()
      ->excludes("--inline");
  res->add_flag("--simulator-processes", resume_farm->simulator_processes,
                "Each worker's simulator as a process of its own (as for isee run)")
      ->excludes("--inline");
  res->add_option("--in-flight", resume_farm->in_flight,
                  "With --simulator-processes: batches each worker keeps in flight (as for isee run)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{64}))
      ->needs("--simulator-processes");
  res->add_option("--keys", resume_farm->keys, "Secure the farm with CURVE: key directory (as for isee run)")
      ->excludes("--inline");
  res->add_option("--bind", resume_farm->bind, "Endpoint evosun listens on for workers (as for isee run)")
      ->capture_default_str()
      ->excludes("--inline");
}

}  // namespace isee::cli
