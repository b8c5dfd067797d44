// `isee tune --net FILE --param P[=LO:HI] ... [--budget 300] [--runs 5] [--seed 1] --run-dir DIR
// --out tuned.json` and `isee tune --resume DIR`: the thesis's chapter 4 tuning (stride frequency
// and length by hand, Tables 4.3 and 4.5) done by a machine. CMA-ES (pagmo2; isee/tune) searches
// the named parameters; each candidate walks the test course under randomisation (body mass,
// motor strength, friction), falls and a failed gait check cost (isee/cli/tune_objective.hpp).
// DIR keeps the settings, the start network and the search state after every generation, so a
// stopped search resumes bit-identically. The tuned network records what was tuned, from what,
// and by how much, measured on the seeds isee speed uses.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/app.hpp"
#include "common/paths.hpp"
#include "common/stop_signal.hpp"
#include "evosun/core/cmaes_search.hpp"
#include "evosun/run/inline_evaluator.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "isee/cli/replay_file.hpp"
#include "isee/cli/tune_objective.hpp"
#include "isee/launch/local_workers.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct TuneArgs {
  std::string net, run_dir, out, resume;
  std::vector<std::string> params;
  std::uint64_t budget = 300;
  unsigned runs = 5, population = 0, final_runs = 10;
  std::uint64_t seed = 1;
  double sigma = 0.25;
  double mass = 0.1, strength = 0.2, friction = 0.2;
  std::string robot;
  bool no_gait_check = false;
  // How candidates are evaluated (not stored: a search is the same wherever it runs).
  unsigned workers = 0;  // > 0: a farm of this many worker processes on this machine
  std::string bind;      // the farm server's endpoint (workers of other machines may join)
};

json args_json(const TuneArgs& a) {
  return {{"net", a.net},
          {"params", a.params},
          {"budget", a.budget},
          {"runs", a.runs},
          {"population", a.population},
          {"final_runs", a.final_runs},
          {"seed", a.seed},
          {"sigma", a.sigma},
          {"mass", a.mass},
          {"strength", a.strength},
          {"friction", a.friction},
          {"robot", a.robot},
          {"gait_check", !a.no_gait_check},
          {"out", a.out}};
}

TuneArgs args_of(const json& j) {
  TuneArgs a;
  a.net = j.at("net");
  a.params = j.at("params").get<std::vector<std::string>>();
  a.budget = j.at("budget");
  a.runs = j.at("runs");
  a.population = j.at("population");
  a.final_runs = j.at("final_runs");
  a.seed = j.at("seed");
  a.sigma = j.at("sigma");
  a.mass = j.at("mass");
  a.strength = j.at("strength");
  a.friction = j.at("friction");
  a.robot = j.at("robot");
  a.no_gait_check = !j.at("gait_check").get<bool>();
  a.out = j.at("out");
  return a;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path.string() + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Whole or not at all: a search stopped mid-write resumes from the previous generation.
void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  write_text_file(tmp.string(), text);
  fs::rename(tmp, path);
}

constexpr unsigned kFinalistGenerations = 5;
constexpr unsigned kValidationGeneration = 0xFFFFFFFFu;  // a generation number no search reaches

// The start, the search's best, and the best of each of the last `last` generations, once each.
std::vector<std::vector<double>> finalists(const evosun::CmaesSearch& search, const json& history, unsigned last) {
  std::vector<std::vector<double>> out{search.start().x, search.best().x};
  const std::size_t n = history.size();
  for (std::size_t i = n > last ? n - last : 0; i < n; ++i)
    if (history[i].contains("generation_best_x"))
      out.push_back(history[i]["generation_best_x"].get<std::vector<double>>());
  std::vector<std::vector<double>> unique;
  for (auto& x : out)
    if (std::find(unique.begin(), unique.end(), x) == unique.end()) unique.push_back(std::move(x));
  return unique;
}

CourseOptions randomised(const TuneArgs& a, unsigned runs) {
  CourseOptions c;
  c.robot = a.robot;
  c.runs = runs;
  c.sim.rand_body_mass = a.mass;
  c.sim.rand_motor_strength = a.strength;
  c.sim.rand_ground_friction = a.friction;
  return c;
}

// What evaluates a tuning's candidates: yars in this process, or a farm - its server here, its
// workers local processes (--workers) or anyone who connects (--bind).
class CandidateEvaluator {
 public:
  CandidateEvaluator(const TuneArgs& a, const TuneSetup& setup, const std::string& run_id) {
    const auto robot = hinton::gait_robot(gait_settings_of(setup.net), setup.course.robot);
    const auto model = yars::load_robot(robot);
    const auto spec = course_spec(setup, model->control_period_s);
    if (a.workers == 0 && a.bind.empty()) {
      lanes_ = std::make_unique<hinton::LocalLanes>(model, 2);
      evaluator_ = std::make_unique<evosun::InlineEvaluator>(lanes_->ports(), spec);
      return;
    }
    evosun::FarmOptions o;
    if (!a.bind.empty()) o.bind = a.bind;
    o.run_id = run_id;
    o.robot = robot;
    o.min_workers = std::max(1u, a.workers);
    auto farm = std::make_unique<evosun::FarmEvaluator>(o, spec);
    spdlog::info("candidates are evaluated on the farm at {}{}", farm->endpoint(),
                 a.workers > 0 ? " by " + std::to_string(a.workers) + " local worker(s)" : "");
    if (a.workers > 0) {
      char tmpl[] = "/tmp/isee-tune-XXXXXX";
      if (::mkdtemp(tmpl) == nullptr) throw std::runtime_error("cannot create a socket directory in /tmp");
      sockets_ = tmpl;
      supervisor_ = std::make_unique<launch::Supervisor>();
      launch::start_local_workers(*supervisor_, {farm->endpoint(), robot, a.workers, hinton::wire::kDefaultCapacity,
                                                 run_id, "warn", "", sockets_});
    }
    evaluator_ = std::move(farm);
  }
  ~CandidateEvaluator() {
    supervisor_.reset();  // stops the workers before their sockets go
    std::error_code ec;
    if (!sockets_.empty()) fs::remove_all(sockets_, ec);
  }
  evosun::RunEvaluator& get() {
    if (supervisor_) (void)supervisor_->poll();  // a dead worker comes back between generations
    return *evaluator_;
  }

 private:
  std::unique_ptr<hinton::LocalLanes> lanes_;
  std::unique_ptr<evosun::RunEvaluator> evaluator_;
  std::unique_ptr<launch::Supervisor> supervisor_;
  fs::path sockets_;
};

struct Measured {
  double randomised = 0, nominal = 0;
  unsigned fell = 0;
};

// On the seeds isee speed uses (1, 2, ...), so `isee speed --runs N --mass ...` repeats it.
Measured measure(const hinton::NetSpec& net, const TuneArgs& a) {
  auto r = randomised(a, a.final_runs);
  const auto random = run_course({net}, r).at(0);
  CourseOptions nominal;
  nominal.robot = a.robot;
  nominal.runs = a.final_runs;
  return {random.mean_cm_s, run_course({net}, nominal).at(0).mean_cm_s, random.fell};
}

int run_tune(const TuneArgs& a, const fs::path& dir, bool resuming) {
  const auto start_net = hinton::load_net_file(dir / "start.json");
  TuneSetup setup;
  setup.net = start_net;
  for (const auto& p : a.params) {
    try {
      setup.params.push_back(parse_tuned_param(p, start_net));
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--param ") + e.what());
    }
  }
  setup.course = randomised(a, a.runs);
  setup.gait_check = a.no_gait_check ? GaitCheck::None : GaitCheck::Runs;
  setup.seed = a.seed;
  CandidateEvaluator evaluator(a, setup, dir.filename().string());
  auto objective = [&setup, &evaluator](const std::vector<std::vector<double>>& xs, unsigned generation) {
    std::vector<double> scores;
    for (const auto& s : score_candidates(setup, evaluator.get(), xs, generation)) scores.push_back(s.score);
    return scores;
  };
  const fs::path state_file = dir / "state.json";
  json history = json::array();
  std::optional<evosun::CmaesSearch> search;
  if (resuming && fs::exists(state_file)) {
    const auto state = json::parse(read_text(state_file));
    history = state.at("history");
    search.emplace(state.at("search").get<std::string>(), objective);
    spdlog::info("resuming {} at generation {} ({} evaluations)", dir.string(), search->generations(),
                 search->evaluations());
  } else {
    evosun::SearchSpec spec;
    for (const auto& p : setup.params) {
      spec.lower.push_back(p.lower);
      spec.upper.push_back(p.upper);
      spec.start.push_back(p.start);
    }
    spec.population = a.population;
    spec.sigma0 = a.sigma;
    spec.seed = a.seed;
    try {
      search.emplace(spec, objective);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    spdlog::info("start: score {:.2f} (the network as it is, generation 0)", search->start().score);
    write_atomically(state_file, json{{"search", search->state()}, {"history", history}}.dump());
  }
  spdlog::info("continue a stopped search with: isee tune --resume {}", dir.string());
  const unsigned lambda = search->spec().population;
  while (search->evaluations() + lambda <= a.budget) {
    if (stop_requested()) {
      spdlog::info("stopped at generation {}; continue with: isee tune --resume {}", search->generations(),
                   dir.string());
      return kExitFailure;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto scored = search->step();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double gen_best = -1e300, gen_mean = 0;
    std::vector<double> gen_best_x;
    for (const auto& c : scored) {
      if (c.score > gen_best) gen_best_x = c.x;
      gen_best = std::max(gen_best, c.score);
      gen_mean += c.score / scored.size();
    }
    history.push_back({{"generation", search->generations()},
                       {"evaluations", search->evaluations()},
                       {"best", search->best().score},
                       {"generation_best", gen_best},
                       {"generation_best_x", gen_best_x},
                       {"generation_mean", gen_mean},
                       {"wall_s", wall}});
    write_atomically(state_file, json{{"search", search->state()}, {"history", history}}.dump());
    spdlog::info("gen {} | {} evals | best {:.2f} (gen {}) | this generation best {:.2f} mean {:.2f} | {:.1f} s",
                 search->generations(), search->evaluations(), search->best().score, search->best().generation,
                 gen_best, gen_mean, wall);
  }
  // A candidate's score came from a few runs of its generation's draws, so the best score of the
  // whole search is partly luck (the winner's curse). The finalists - the start, the best of the
  // search and the best of each of the last generations - are scored again on runs none of them
  // was chosen on; the best of that validation is the result. The figures printed come from a
  // third set of runs, isee speed's seeds.
  const auto candidates = finalists(*search, history, kFinalistGenerations);
  spdlog::info("budget reached: {} evaluations; validating {} finalists on {} runs", search->evaluations(),
               candidates.size(), a.final_runs);
  auto validation = setup;
  validation.course.runs = a.final_runs;
  if (!a.no_gait_check) validation.gait_check = GaitCheck::Full;
  const auto validated = score_candidates(validation, evaluator.get(), candidates, kValidationGeneration);
  std::size_t chosen = 0;
  for (std::size_t i = 1; i < validated.size(); ++i)
    if (validated[i].score > validated[chosen].score) chosen = i;
  json finalist_json = json::array();
  for (std::size_t i = 0; i < candidates.size(); ++i)
    finalist_json.push_back({{"x", candidates[i]},
                             {"validation_score", validated[i].score},
                             {"validation_cm_s", validated[i].mean_cm_s},
                             {"validation_falls", validated[i].fell},
                             {"gait_ok", validated[i].gait_ok}});
  spdlog::info("chosen finalist {} of {} (validation score {:.2f}); measuring the start and it on {} runs", chosen + 1,
               candidates.size(), validated[chosen].score, a.final_runs);
  const evosun::Candidate best{candidates[chosen], validated[chosen].score, 0};
  auto tuned = with_values(start_net, setup.params, best.x);
  tuned.name = start_net.name + "-tuned";
  Measured before, after;  // in process; a farm keeps serving its workers meanwhile
  evaluator.get().while_idle([&] {
    before = measure(start_net, a);
    after = measure(tuned, a);
  });
  json params = json::array();
  std::string summary;
  for (std::size_t i = 0; i < setup.params.size(); ++i) {
    const auto& p = setup.params[i];
    params.push_back({{"param", p.name}, {"from", p.start}, {"to", best.x[i]}, {"lower", p.lower}, {"upper", p.upper}});
    char b[160];
    std::snprintf(b, sizeof b, "%s%s %.4g -> %.4g", summary.empty() ? "" : "; ", p.name.c_str(), p.start, best.x[i]);
    summary += b;
  }
  auto& m = tuned.metadata;
  m["tune.from"] = a.net;
  m["tune.params"] = summary;
  m["tune.evaluations"] = std::to_string(search->evaluations());
  m["tune.seed"] = std::to_string(a.seed);
  char speeds[200];
  std::snprintf(speeds, sizeof speeds, "%.2f -> %.2f cm/s (randomised, %u runs); %.2f -> %.2f cm/s (nominal)",
                before.randomised, after.randomised, a.final_runs, before.nominal, after.nominal);
  m["tune.speed"] = speeds;
  m["tune.command"] = "isee tune --resume " + dir.string();
  hinton::save_net_file(tuned, a.out);
  const json result = {{"net", a.net},
                       {"out", a.out},
                       {"evaluations", search->evaluations()},
                       {"generations", search->generations()},
                       {"params", params},
                       {"search_best_score", search->best().score},
                       {"search_best_generation", search->best().generation},
                       {"start_score", search->start().score},
                       {"finalists", finalist_json},
                       {"chosen_finalist", chosen},
                       {"randomised_cm_s", {{"from", before.randomised}, {"to", after.randomised}}},
                       {"nominal_cm_s", {{"from", before.nominal}, {"to", after.nominal}}},
                       {"falls", {{"from", before.fell}, {"to", after.fell}}},
                       {"final_runs", a.final_runs}};
  write_atomically(dir / "result.json", result.dump(2));
  std::printf(
      "tuned %s -> %s after %llu evaluations (%u generations)\n%s\nrandomised %.2f -> %.2f cm/s "
      "(%+.1f %%, falls %u -> %u of %u), nominal %.2f -> %.2f cm/s\n",
      a.net.c_str(), a.out.c_str(), static_cast<unsigned long long>(search->evaluations()), search->generations(),
      summary.c_str(), before.randomised, after.randomised,
      before.randomised != 0 ? 100 * (after.randomised / before.randomised - 1) : 0.0, before.fell, after.fell,
      a.final_runs, before.nominal, after.nominal);
  return kExitOk;
}

}  // namespace

void add_tune_command(Program& program) {
  auto a = std::make_shared<TuneArgs>();
  auto budget_given = std::make_shared<CLI::Option*>(nullptr);
  auto* cmd = program.add_command(
      "tune", "Tune named parameters of a controller by CMA-ES for speed under randomisation (resumable)",
      [a, budget_given] {
        if (!a->resume.empty()) {
          const fs::path dir = a->resume;
          if (!fs::exists(dir / "tune.json")) throw InputError("'" + a->resume + "' holds no tuning (no tune.json)");
          TuneArgs stored;
          try {
            stored = args_of(json::parse(read_text(dir / "tune.json")));
          } catch (const json::exception& e) {
            throw InputError("'" + (dir / "tune.json").string() + "' is damaged: " + e.what());
          }
          // A resume may extend the budget (recorded, so a later resume keeps it) or write elsewhere.
          if ((*budget_given)->count() > 0 || !a->out.empty()) {
            if ((*budget_given)->count() > 0) stored.budget = a->budget;
            if (!a->out.empty()) stored.out = a->out;
            write_atomically(dir / "tune.json", args_json(stored).dump(2));
          }
          stored.workers = a->workers;
          stored.bind = a->bind;
          return run_tune(stored, dir, true);
        }
        if (a->net.empty() || a->params.empty() || a->run_dir.empty() || a->out.empty())
          throw InputError("a new tuning needs --net, --param, --run-dir and --out (or --resume DIR)");
        const fs::path dir = a->run_dir;
        if (fs::exists(dir / "tune.json"))
          throw InputError("'" + a->run_dir + "' holds a tuning already: continue it with isee tune --resume " +
                           a->run_dir);
        const auto net = hinton::load_net_file(resolve_data_file(a->net));
        for (const auto& p : a->params) try {
            parse_tuned_param(p, net);  // refuse a bad parameter before anything is written
          } catch (const std::invalid_argument& e) {
            throw InputError(std::string("--param ") + e.what());
          }
        fs::create_directories(dir);
        hinton::save_net_file(net, dir / "start.json");
        write_atomically(dir / "tune.json", args_json(*a).dump(2));
        return run_tune(*a, dir, false);
      });
  std::vector<CLI::Option*> settings;  // what a resume takes from DIR, never from the command line
  settings.push_back(cmd->add_option("--net", a->net, "Controller network to tune (JSON)"));
  settings.push_back(cmd->add_option(
      "--param", a->params,
      "A parameter as isee sweep names it, optionally with bounds: w:47:28+w:45:39=0.5:1.2 (repeatable)"));
  *budget_given = cmd->add_option("--budget", a->budget, "Candidates to evaluate in all")
                      ->check(CLI::Range(std::uint64_t{2}, std::uint64_t{1'000'000}))
                      ->capture_default_str();
  settings.push_back(cmd->add_option("--runs", a->runs, "Randomised course runs per candidate")
                         ->check(CLI::Range(1u, 100u))
                         ->capture_default_str());
  settings.push_back(cmd->add_option("--final-runs", a->final_runs, "Runs of the final measurement of start and result")
                         ->check(CLI::Range(1u, 1000u))
                         ->capture_default_str());
  settings.push_back(
      cmd->add_option("--seed", a->seed, "Seed of the search and of the candidates' runs")->capture_default_str());
  settings.push_back(
      cmd->add_option("--population", a->population, "Candidates per generation (default: max(5, 4 + 3 ln n))")
          ->check(CLI::Range(5u, 10'000u)));
  settings.push_back(cmd->add_option("--sigma", a->sigma, "First step size, a fraction of each parameter's range")
                         ->check(CLI::Range(0.001, 1.0))
                         ->capture_default_str());
  settings.push_back(cmd->add_option("--mass", a->mass, "Randomise body masses by +-this fraction")
                         ->check(settings_check([](isee::EpisodeSettings& s, double v) { s.rand_body_mass = v; }))
                         ->capture_default_str());
  settings.push_back(cmd->add_option("--strength", a->strength, "Randomise motor strength by +-this fraction")
                         ->check(settings_check([](isee::EpisodeSettings& s, double v) { s.rand_motor_strength = v; }))
                         ->capture_default_str());
  settings.push_back(cmd->add_option("--friction", a->friction, "Randomise ground friction by +-this fraction")
                         ->check(settings_check([](isee::EpisodeSettings& s, double v) { s.rand_ground_friction = v; }))
                         ->capture_default_str());
  settings.push_back(cmd->add_option("--robot", a->robot, "Robot (default: the file's metadata, else aibo)"));
  settings.push_back(
      cmd->add_flag("--no-gait-check", a->no_gait_check, "Do not charge candidates that fail isee gait's checks"));
  settings.push_back(cmd->add_option("--run-dir", a->run_dir, "Directory of the search (settings, state, result)"));
  cmd->add_option("--out", a->out, "Write the tuned network here");
  cmd->add_option("--workers", a->workers,
                  "Evaluate candidates on a farm of this many worker processes on this machine (default: in "
                  "process); the search is the same")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--bind", a->bind,
                  "The farm's endpoint, e.g. tcp://0.0.0.0:5600: workers of other machines join "
                  "(hinton worker --server ...)");
  auto* resume = cmd->add_option("--resume", a->resume,
                                 "Continue the search in this directory (--budget extends it, --out writes elsewhere)");
  for (auto* o : settings) resume->excludes(o);
}

}  // namespace isee::cli
