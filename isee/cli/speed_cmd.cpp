// `isee speed --net FILE [--runs 10] [--seed S] [--env flat|barriers] [--json]` and
// `isee sweep --net FILE --param P --values a,b,c [--runs 5]`: the thesis's test course in
// simulation (flying start, then the time for 1 m along x), run with seeds S, S+1, ... (sensor
// noise and any requested randomisation differ per run); a sweep measures it for each value of one
// parameter or a group of parameters set together (thesis Tables 4.3 and 4.5).
#include <cstdio>
#include <sstream>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "hinton/io/net_json.hpp"
#include "isee/analysis/net_params.hpp"
#include "isee/analysis/svg_plot.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"

namespace isee::cli {

void write_svg(const analysis::Chart& chart, const std::string& out);  // plot_cmd.cpp

namespace {

std::string summary_json(const CourseSummary& s) {
  std::string runs;
  for (std::size_t k = 0; k < s.runs.size(); ++k) {
    const auto& r = s.runs[k];
    runs += std::string(k ? ", " : "") + "{\"seed\": " + std::to_string(r.seed) +
            ", \"speed_cm_s\": " + json_number(r.course.speed_cm_s) + ", \"time_s\": " + json_number(r.course.time_s) +
            ", \"reached\": " + (r.course.reached ? "true" : "false") +
            ", \"drift_deg_per_m\": " + json_number(r.course.drift_deg_per_m) +
            ", \"lateral_m\": " + json_number(r.course.lateral_m) + ", \"status\": " + json_string(r.status) + "}";
  }
  return "\"runs\": [" + runs + "], \"mean_cm_s\": " + json_number(s.mean_cm_s) +
         ", \"min_cm_s\": " + json_number(s.min_cm_s) + ", \"max_cm_s\": " + json_number(s.max_cm_s) +
         ", \"drift_deg_per_m\": " + json_number(s.drift_deg_per_m) + ", \"reached\": " + std::to_string(s.reached);
}

}  // namespace

void add_speed_command(Program& program) {
  auto o = std::make_shared<CourseOptions>();
  auto net = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* cmd = program.add_command(
      "speed", "Measure walking speed on the thesis test course (flying start, 1 m)", [o, net, json] {
        const auto s = run_course({hinton::load_net_file(resolve_data_file(*net))}, *o).at(0);
        if (*json) {
          std::printf("{\"net\": %s, \"robot\": %s, \"distance_m\": %s, \"flying_start_s\": %s, %s}\n",
                      json_string(*net).c_str(), json_string(o->robot).c_str(), json_number(o->distance_m).c_str(),
                      json_number(o->flying_start_s).c_str(), summary_json(s).c_str());
          return kExitOk;
        }
        for (std::size_t k = 0; k < s.runs.size(); ++k) {
          const auto& r = s.runs[k];
          std::printf("run %2zu seed %llu: %7.2f cm/s  %s %6.3f s  drift %.2f deg/m  lateral %+.3f m  %s\n", k,
                      static_cast<unsigned long long>(r.seed), r.course.speed_cm_s,
                      r.course.reached ? "course in" : "walked   ", r.course.time_s, r.course.drift_deg_per_m,
                      r.course.lateral_m, r.status.c_str());
        }
        std::printf("mean %.2f cm/s (min %.2f, max %.2f), drift %.2f deg/m, %u of %zu runs covered %.2f m\n",
                    s.mean_cm_s, s.min_cm_s, s.max_cm_s, s.drift_deg_per_m, s.reached, s.runs.size(), o->distance_m);
        return kExitOk;
      });
  cmd->add_option("--net", *net, "Controller network (JSON)")->required();
  add_course_options(cmd, *o);
  cmd->add_flag("--json", *json, "Print JSON");

  auto so = std::make_shared<CourseOptions>();
  so->runs = 5;
  auto snet = std::make_shared<std::string>();
  auto param = std::make_shared<std::string>();
  auto values = std::make_shared<std::vector<double>>();
  auto sjson = std::make_shared<bool>(false);
  auto svg = std::make_shared<std::string>();
  auto* sw = program.add_command(
      "sweep", "Speed on the test course for each value of a parameter", [so, snet, param, values, sjson, svg] {
        const auto base = hinton::load_net_file(resolve_data_file(*snet));
        std::vector<analysis::ParamRef> refs;
        try {
          refs = analysis::parse_params(*param, base);
        } catch (const std::invalid_argument& e) {
          throw InputError(std::string("--param ") + e.what());
        }
        std::vector<hinton::NetSpec> nets;
        for (double v : *values) nets.push_back(analysis::with_value(base, refs, v));
        const auto sums = run_course(nets, *so);
        if (!svg->empty()) {
          analysis::Series mean{"mean", *values, {}}, lo{"min", *values, {}}, hi{"max", *values, {}};
          for (const auto& s : sums) {
            mean.y.push_back(s.mean_cm_s);
            lo.y.push_back(s.min_cm_s);
            hi.y.push_back(s.max_cm_s);
          }
          write_svg(analysis::Chart{"speed against " + *param, *param, "speed (cm/s)", {mean, lo, hi}, true}, *svg);
        }
        if (*sjson) {
          std::string out =
              "{\"net\": " + json_string(*snet) + ", \"param\": " + json_string(*param) + ", \"values\": [";
          for (std::size_t i = 0; i < sums.size(); ++i)
            out += std::string(i ? ", " : "") + "{\"value\": " + json_number((*values)[i]) + ", " +
                   summary_json(sums[i]) + "}";
          std::printf("%s]}\n", out.c_str());
          return kExitOk;
        }
        std::printf("%-12s %10s %10s %10s %8s\n", "value", "mean cm/s", "min", "max", "reached");
        for (std::size_t i = 0; i < sums.size(); ++i)
          std::printf("%-12.6g %10.2f %10.2f %10.2f %5u/%zu\n", (*values)[i], sums[i].mean_cm_s, sums[i].min_cm_s,
                      sums[i].max_cm_s, sums[i].reached, sums[i].runs.size());
        return kExitOk;
      });
  sw->add_option("--net", *snet, "Controller network (JSON)")->required();
  sw->add_option("--param", *param, "b:ID (a bias), w:SRC:TGT (a weight), several joined by '+' set together")
      ->required();
  sw->add_option("--values", *values, "Values to try, comma separated")->required()->delimiter(',');
  add_course_options(sw, *so);
  sw->add_flag("--json", *sjson, "Print JSON");
  sw->add_option("--svg", *svg, "Also plot speed per value into this SVG file");
}

}  // namespace isee::cli
