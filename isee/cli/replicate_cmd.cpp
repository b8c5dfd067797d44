// `isee replicate EXPERIMENT --seeds 1,2,3 --run-dir DIR [--generations G] [--threads N] [--every K]
// [--runs R] [--no-run] [--json]`: one run of the experiment per seed (DIR/seed-<s>, evaluated in
// this process, one seed after the other; a stopped or shorter run is resumed), then every run
// measured as a paper reports it (isee/cli/replicate.hpp) and the table over the seeds: median and
// range of the time and evaluations to the first gait, of the best gait's speed (nominal and
// randomised) and of its size. Run it again to continue; --no-run measures what is there.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "isee/analysis/spread.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/replicate.hpp"
#include "isee/cli/run_inline.hpp"
#include "isee/cli/seed_runs.hpp"

namespace isee::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ReplicateArgs {
  std::string experiment, run_dir;
  std::vector<std::uint64_t> seeds;
  std::optional<std::uint64_t> generations;
  unsigned threads = 2;
  bool no_run = false, json_out = false;
  ReplicateOptions measure;
};

SeedRunArgs seed_run_args(const ReplicateArgs& a) {
  return SeedRunArgs{a.experiment, "isee replicate", a.generations, a.threads, a.no_run};
}

json course_json(const CourseSummary& s) {
  return {{"mean_cm_s", s.mean_cm_s},
          {"min_cm_s", s.min_cm_s},
          {"max_cm_s", s.max_cm_s},
          {"drift_deg_per_m", s.drift_deg_per_m},
          {"runs", s.runs.size()}};
}

json gait_at_json(const GaitAt& g) {
  return {
      {"generation", g.generation}, {"evaluations", g.evaluations}, {"wall_s", g.wall_s}, {"speed_cm_s", g.speed_cm_s}};
}

json report_json(const SeedReport& r) {
  json j = {{"seed", r.seed}, {"generations", r.generations}, {"evaluations", r.evaluations}, {"wall_s", r.wall_s}};
  j["first_gait"] = r.first ? gait_at_json(*r.first) : json(nullptr);
  if (r.best) {
    const auto& b = *r.best;
    j["best"] = {{"at", gait_at_json(b.at)},
                 {"nominal", course_json(b.nominal)},
                 {"randomised", course_json(b.randomised)},
                 {"size",
                  {{"thesis_neurons", b.size.thesis_neurons()},
                   {"hidden_and_outputs", b.size.hidden_and_outputs()},
                   {"synapses", b.size.synapses}}}};
  } else {
    j["best"] = nullptr;
  }
  json sampled = json::array();
  for (const auto& g : r.sampled)
    sampled.push_back({{"generation", g.generation},
                       {"speed_cm_s", g.speed_cm_s},
                       {"drift_deg_per_m", g.drift_deg_per_m},
                       {"gait", g.gait ? json(*g.gait) : json(nullptr)}});
  j["sampled"] = sampled;
  return j;
}

json spread_json(const analysis::Spread& s) {
  return {{"n", s.n}, {"median", s.median}, {"min", s.min}, {"max", s.max}};
}

// Median and range over the seeds that reached it (n says how many did); for the first gait also
// the median over every seed, one without a gait counting as the slowest.
struct Summary {
  analysis::Spread first_wall_s, first_evaluations, best_nominal, best_randomised, best_neurons, best_synapses;
  std::optional<double> first_wall_s_all, first_evaluations_all;
};

Summary summarize(const std::vector<SeedReport>& reports) {
  std::vector<double> fw, fe, bn, br, bs, bsy;
  for (const auto& r : reports) {
    if (r.first) {
      fw.push_back(r.first->wall_s);
      fe.push_back(static_cast<double>(r.first->evaluations));
    }
    if (r.best) {
      bn.push_back(r.best->nominal.mean_cm_s);
      br.push_back(r.best->randomised.mean_cm_s);
      bs.push_back(static_cast<double>(r.best->size.thesis_neurons()));
      bsy.push_back(static_cast<double>(r.best->size.synapses));
    }
  }
  using analysis::median_counting_misses, analysis::spread;
  return {spread(fw),
          spread(fe),
          spread(bn),
          spread(br),
          spread(bs),
          spread(bsy),
          median_counting_misses(fw, reports.size()),
          median_counting_misses(fe, reports.size())};
}

std::string spread_text(const analysis::Spread& s, const char* format, std::size_t seeds, const char* unit) {
  if (s.n == 0) return "none of the seeds";
  char buf[160];
  std::string f = std::string(format) + " (" + format + " to " + format + ")";
  std::snprintf(buf, sizeof buf, f.c_str(), s.median, s.min, s.max);
  std::string out = std::string(buf) + unit;
  if (s.n < seeds) out += ", " + std::to_string(s.n) + " of " + std::to_string(seeds) + " seeds";
  return out;
}

void print_table(const ReplicateArgs& a, const std::vector<SeedReport>& reports) {
  std::printf(
      "%s, %zu seed(s); a gait: >= %.0f cm/s randomised (mass +-%.0f%%, strength +-%.0f%%, %u runs), "
      "drift <= %.0f deg/m, passes isee gait; best of every %u-th generation\n",
      a.experiment.c_str(), reports.size(), a.measure.min_speed_cm_s, 100 * a.measure.mass, 100 * a.measure.strength,
      a.measure.runs, a.measure.max_drift_deg_per_m, a.measure.every);
  std::printf("%6s %6s %9s %8s | %-28s | %-6s %-22s %-22s %s\n", "seed", "gens", "evals", "wall s",
              "first gait: gen, evals, wall", "best", "nominal cm/s", "randomised cm/s", "size (thesis count / syn)");
  for (const auto& r : reports) {
    char first[64] = "none";
    if (r.first)
      std::snprintf(first, sizeof first, "%llu, %llu, %.0f s", static_cast<unsigned long long>(r.first->generation),
                    static_cast<unsigned long long>(r.first->evaluations), r.first->wall_s);
    char best[160] = "-      none";
    if (!r.best && !r.sampled.empty()) {  // a failure is measured too: how close it came
      const auto fastest = std::max_element(r.sampled.begin(), r.sampled.end(),
                                            [](const auto& x, const auto& y) { return x.speed_cm_s < y.speed_cm_s; });
      std::snprintf(best, sizeof best, "-      none; fastest sampled: generation %llu, %.1f cm/s randomised%s",
                    static_cast<unsigned long long>(fastest->generation), fastest->speed_cm_s,
                    fastest->gait ? (*fastest->gait ? "" : ", fails isee gait") : "");
    }
    if (r.best) {
      const auto& b = *r.best;
      std::snprintf(best, sizeof best, "%-6llu %5.1f (%4.1f-%4.1f)      %5.1f (%4.1f-%4.1f)      %zu / %zu",
                    static_cast<unsigned long long>(b.at.generation), b.nominal.mean_cm_s, b.nominal.min_cm_s,
                    b.nominal.max_cm_s, b.randomised.mean_cm_s, b.randomised.min_cm_s, b.randomised.max_cm_s,
                    b.size.thesis_neurons(), b.size.synapses);
    }
    std::printf("%6llu %6llu %9llu %8.0f | %-28s | %s\n", static_cast<unsigned long long>(r.seed),
                static_cast<unsigned long long>(r.generations), static_cast<unsigned long long>(r.evaluations),
                r.wall_s, first, best);
  }
  const auto s = summarize(reports);
  const auto n = reports.size();
  std::printf("median (range) over %zu seeds:\n", n);
  std::printf("  time to the first gait       %s\n", spread_text(s.first_wall_s, "%.0f", n, " s").c_str());
  std::printf("  evaluations to it            %s\n", spread_text(s.first_evaluations, "%.0f", n, "").c_str());
  if (s.first_wall_s.n > 0 && s.first_wall_s.n < n) {
    if (s.first_wall_s_all)
      std::printf("  over all %zu seeds, one without a gait as the slowest: %.0f s, %.0f evaluations\n", n,
                  *s.first_wall_s_all, *s.first_evaluations_all);
    else
      std::printf("  over all %zu seeds, one without a gait as the slowest: no gait by the median seed\n", n);
  }
  std::printf("  best gait, nominal           %s\n", spread_text(s.best_nominal, "%.1f", n, " cm/s").c_str());
  std::printf("  best gait, randomised        %s\n", spread_text(s.best_randomised, "%.1f", n, " cm/s").c_str());
  if (s.best_neurons.n == 0)
    std::printf("  its size (thesis count)      none of the seeds\n");
  else
    std::printf("  its size (thesis count)      %s neurons, %s synapses%s\n",
                spread_text(s.best_neurons, "%.0f", s.best_neurons.n, "").c_str(),  // the count once, at the end
                spread_text(s.best_synapses, "%.0f", s.best_synapses.n, "").c_str(),
                s.best_neurons.n < n
                    ? (", " + std::to_string(s.best_neurons.n) + " of " + std::to_string(n) + " seeds").c_str()
                    : "");
}

}  // namespace

void add_replicate_command(Program& program) {
  auto a = std::make_shared<ReplicateArgs>();
  auto* cmd = program.add_command(
      "replicate", "Run an experiment over several seeds and report it as a paper would (median and range)", [a] {
        if (a->seeds.empty()) throw InputError("--seeds needs at least one seed");
        a->measure.generations = a->generations;  // with --no-run: runs made longer are measured at this budget
        std::vector<SeedReport> reports;
        for (const auto seed : a->seeds) {
          const fs::path dir = seed_dir(a->run_dir, seed);
          run_seed(seed_run_args(*a), seed, dir);
          if (inline_run_interrupted()) {
            spdlog::info("stopped; continue with the same command");
            return kExitFailure;
          }
          auto store = evosun::RunStore::open(dir);
          spdlog::info("measuring seed {} ({})", seed, dir.string());
          reports.push_back(measure_seed_run(store, a->measure));
        }
        if (a->json_out) {
          json out = {{"experiment", a->experiment}, {"seeds", json::array()}};
          for (const auto& r : reports) out["seeds"].push_back(report_json(r));
          const auto s = summarize(reports);
          const auto all = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
          out["summary"] = {{"first_gait_wall_s", spread_json(s.first_wall_s)},
                            {"first_gait_evaluations", spread_json(s.first_evaluations)},
                            {"first_gait_wall_s_all_seeds", all(s.first_wall_s_all)},
                            {"first_gait_evaluations_all_seeds", all(s.first_evaluations_all)},
                            {"best_nominal_cm_s", spread_json(s.best_nominal)},
                            {"best_randomised_cm_s", spread_json(s.best_randomised)},
                            {"best_thesis_neurons", spread_json(s.best_neurons)},
                            {"best_synapses", spread_json(s.best_synapses)}};
          out["criteria"] = {{"min_speed_cm_s", a->measure.min_speed_cm_s},
                             {"max_drift_deg_per_m", a->measure.max_drift_deg_per_m},
                             {"mass", a->measure.mass},
                             {"strength", a->measure.strength},
                             {"runs", a->measure.runs},
                             {"every", a->measure.every}};
          std::printf("%s\n", out.dump(2).c_str());
        } else {
          print_table(*a, reports);
        }
        return kExitOk;
      });
  cmd->add_option("experiment", a->experiment, "Experiment file (YAML)")->required();
  cmd->add_option("--seeds", a->seeds, "Seeds, e.g. 1,2,3")->delimiter(',')->required();
  cmd->add_option("--run-dir", a->run_dir, "Directory of the runs (one seed-<s> directory each)")->required();
  cmd->add_option("--generations", a->generations, "Generations per seed (default: the experiment's budget)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{10'000'000}));
  cmd->add_option("--threads", a->threads, "Simulator threads of a new run")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  cmd->add_option("--every", a->measure.every, "Measure the best of every k-th generation (and the last)")
      ->check(CLI::Range(1u, 1'000'000u))
      ->capture_default_str();
  cmd->add_option("--runs", a->measure.runs, "Randomised course runs per measured generation")
      ->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  cmd->add_option("--min-speed", a->measure.min_speed_cm_s, "A gait walks at least this fast (cm/s, randomised)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--no-run", a->no_run, "Measure the runs in DIR as they are, without running");
  cmd->add_flag("--json", a->json_out, "Print JSON");
}

}  // namespace isee::cli
