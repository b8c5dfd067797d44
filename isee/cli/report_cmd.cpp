// `isee report RUNDIR [--out report.html] [--generation G] [--seconds 10]`: one self-contained page
// for a run, finished or running (it reads run.db like isee stats): the experiment, the fitness
// curves of every population with a 10-90 % band, sizes, throughput and workers over wall time,
// the ledger's events, and the best controller (of the last generation, or G): its network, its
// isee speed and isee gait results and its 3-D replay. The same run gives byte-identical output.
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

#include "evosun/store/run_store.hpp"
#include "isee/analysis/net_size.hpp"
#include "isee/cli/best_controller.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/gait_run.hpp"
#include "isee/cli/replay_file.hpp"
#include "isee/cli/speed_map.hpp"
#include "isee/view/page.hpp"
#include "isee/view/run_history.hpp"

namespace isee::cli {
namespace {

using json = nlohmann::json;

json speed_json(const CourseSummary& s) {
  json runs = json::array();
  for (const auto& r : s.runs)
    runs.push_back({{"seed", r.seed},
                    {"speed_cm_s", r.course.speed_cm_s},
                    {"reached", r.course.reached},
                    {"drift_deg_per_m", r.course.drift_deg_per_m},
                    {"status", r.status}});
  return {{"runs", runs},
          {"mean_cm_s", s.mean_cm_s},
          {"min_cm_s", s.min_cm_s},
          {"max_cm_s", s.max_cm_s},
          {"drift_deg_per_m", s.drift_deg_per_m},
          {"reached", s.reached}};
}

json gait_json(const GaitVerdict& v) {
  json runs = json::array();
  for (const auto& r : v.runs)
    runs.push_back({{"seed", r.seed},
                    {"status", r.status},
                    {"stride_hz", r.report.stride_hz},
                    {"trunk_speed_cm_s", 100 * r.report.trunk_speed_m_s},
                    {"min_height_m", r.report.min_height_m},
                    {"slip_ratio", r.report.slip_ratio},
                    {"problems", r.report.problems}});
  const auto finite = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  return {{"pass", v.pass},
          {"runs", runs},
          {"step",
           {{"substeps", v.substeps},
            {"speed_cm_s", v.speed_cm_s},
            {"halved_speed_cm_s", v.halved_speed_cm_s},
            {"change", finite(v.change)},
            {"ok", v.step_ok}}}};
}

json size_json(const hinton::NetSpec& net) {
  const auto s = analysis::net_size(net);
  return {{"inputs", s.inputs},
          {"used_inputs", s.used_inputs},
          {"hidden", s.hidden},
          {"outputs", s.outputs},
          {"synapses", s.synapses},
          {"thesis_neurons", s.thesis_neurons()},
          {"hidden_and_outputs", s.hidden_and_outputs()}};
}

struct ReportArgs {
  std::string dir, out = "report.html";
  std::optional<std::uint64_t> generation;
  double seconds = 10;
  unsigned robust_runs = 0;  // 0: no robustness map
};

}  // namespace

void add_report_command(Program& program) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = program.add_command("report", "Write a self-contained HTML report of a run (finished or running)", [a] {
    auto store = evosun::RunStore::open(a->dir);
    const auto history = view::read_history(store);
    json report = view::history_json(history);
    report["format"] = "isee.report";
    report["version"] = 1;
    json replay = nullptr;
    if (history.generations.empty()) {
      report["best"] = nullptr;
    } else {
      const auto best = best_controller(store, a->generation);
      json b = {{"generation", best.generation},
                {"members", best.members},
                {"fitness", best.fitness},
                {"trials", best.trials},
                {"size", size_json(best.controller)}};
      CourseOptions course;
      try {
        b["speed"] = speed_json(run_course({best.controller}, course).at(0));
      } catch (const InputError& e) {  // a robot without a trunk to walk (the cart-pole)
        b["speed"] = {{"error", e.what()}};
      }
      CourseOptions gait_course;
      gait_course.runs = 3;
      try {
        b["gait"] = gait_json(check_controller_gait(best.controller, gait_course, 8.0));
      } catch (const InputError& e) {  // e.g. a robot without the Aibo's legs
        b["gait"] = {{"error", e.what()}};
      }
      if (a->robust_runs > 0 && !b["speed"].contains("error")) {
        // isee robust's map: motor strength (batteries) against ground friction.
        CourseOptions base;
        base.runs = a->robust_runs;
        const auto map =
            measure_speed_map(best.controller, base, analysis::default_grid(analysis::RobustAxis::MotorStrength),
                              analysis::default_grid(analysis::RobustAxis::GroundFriction));
        b["robust"] = {
            {"runs", a->robust_runs},
            {"svg", analysis::render_heat_map_svg(speed_heat_map(map, best.controller.name, a->robust_runs))}};
      }
      ReplaySettings settings;
      settings.seconds = a->seconds;
      replay = make_replay(best.controller,
                           "best of generation " + std::to_string(best.generation) + " of " + history.record.run_id,
                           settings);
      report["best"] = b;
    }
    const std::string page =
        view::page({"isee report: " + history.record.run_id,
                    "isee report",
                    "isee-page isee-report",
                    "<main id=\"report\"></main>",
                    {"viewer.css", "report.css"},
                    {"replay.js", "report.js"},
                    view::json_element("isee-report-data", report) + view::json_element("isee-replay-data", replay)});
    write_text_file(a->out, page);
    spdlog::info("report of {} ({} generations, {:.1f} MB) -> {}", history.record.run_id, history.generations.size(),
                 page.size() / 1e6, a->out);
    std::printf("%s\n", a->out.c_str());
    return kExitOk;
  });
  cmd->add_option("dir", a->dir, "Run directory")->required();
  cmd->add_option("--out", a->out, "HTML file to write")->capture_default_str();
  cmd->add_option("--generation", a->generation, "Generation whose best is shown (default: the last)");
  cmd->add_option("--robust", a->robust_runs,
                  "Add isee robust's map of the best (motor strength x friction) with this many runs per cell")
      ->check(CLI::Range(1u, 100u));
  cmd->add_option("--seconds", a->seconds, "Seconds of the best's replay")
      ->check(CLI::Range(0.1, 600.0))
      ->capture_default_str();
}

}  // namespace isee::cli
