// `isee robust --net FILE [--runs 5] [--axes mass,strength,...] [--axis NAME=v1,v2,...]
// [--map ROWS,COLUMNS | none] [--json] [--svg FILE]`: where does a gait break? The thesis's own
// argument (2.4.1): low batteries must not stop the gait. The gait walks the test course with one
// condition changed at a time (body mass, motor strength, ground friction, sensor noise, barrier
// height, the servos' speed limit; isee/analysis/robustness.hpp), then over a map of two of them. Every condition runs
// the same seeds (common random numbers), so a difference between two cells is the condition's.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/app.hpp"
#include "common/paths.hpp"
#include "hinton/io/net_json.hpp"
#include "isee/analysis/robustness.hpp"
#include "isee/analysis/svg_heat_map.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "isee/cli/replay_file.hpp"
#include "isee/cli/speed_map.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

using analysis::AxisGrid;
using analysis::RobustAxis;
using json = nlohmann::json;

// Every axis, in the order of its default grid (isee/analysis/robustness.cpp).
std::vector<std::string> all_axes() {
  std::vector<std::string> names;
  for (const auto& g : analysis::default_grids()) names.emplace_back(analysis::axis_name(g.axis));
  return names;
}

struct RobustArgs {
  std::string net;
  CourseOptions course;
  std::vector<std::string> axes = all_axes();
  std::vector<std::string> grids;  // NAME=v1,v2,... replacing an axis's default values
  std::string map = "strength,friction";
  bool json_out = false;
  std::string svg;
};

RobustAxis axis_or_throw(const std::string& name, const char* flag) {
  if (const auto a = analysis::axis_named(name)) return *a;
  throw InputError(std::string(flag) + ": unknown axis '" + name + "' (axes: " + analysis::axis_names() + ")");
}

// The conditions to measure, each once: cells of the tables and of the map that are the same
// episode settings share one measurement.
class Conditions {
 public:
  explicit Conditions(const CourseOptions& base) : base_(base) {}
  std::size_t add(std::initializer_list<std::pair<RobustAxis, double>> set) {
    CourseOptions o = base_;
    for (const auto& [axis, value] : set) analysis::apply_axis(axis, value, o.sim);
    for (std::size_t i = 0; i < options_.size(); ++i)
      if (options_[i].sim == o.sim) return i;
    options_.push_back(o);
    return options_.size() - 1;
  }
  std::vector<CourseSummary> measure(const hinton::NetSpec& net) const {
    std::vector<CourseCase> cases;
    for (const auto& o : options_) cases.push_back({&net, &o});
    return run_course_cases(cases);
  }

 private:
  CourseOptions base_;
  std::vector<CourseOptions> options_;
};

struct AxisTable {
  AxisGrid grid;
  std::vector<std::size_t> cells;  // condition per value
};

struct Map {
  AxisGrid rows, columns;
  std::vector<std::vector<std::size_t>> cells;  // [row][column] -> condition
};

json cell_json(double value, const CourseSummary& s) {
  return {
      {"value", value}, {"mean_cm_s", s.mean_cm_s}, {"min_cm_s", s.min_cm_s}, {"max_cm_s", s.max_cm_s},
      {"fell", s.fell}, {"reached", s.reached},     {"runs", s.runs.size()},  {"drift_deg_per_m", s.drift_deg_per_m}};
}

// The value of an axis under the course's own conditions: the scales' 1, no barriers on flat
// ground, and the sensor noise the flags, else the network file, else the robot give.
std::optional<double> nominal_of(RobustAxis axis, const CourseOptions& course, const hinton::NetSpec& net) {
  if (axis == RobustAxis::SensorNoise) {
    const auto gait = gait_settings_of(net);
    if (course.sim.sensor_noise) return *course.sim.sensor_noise;
    if (gait.sensor_noise) return *gait.sensor_noise;
    return yars::load_robot(hinton::gait_robot(gait, course.robot))->sensor_noise;
  }
  if (axis == RobustAxis::BarrierHeight && course.sim.terrain != hinton::SimSettings::Terrain::Flat)
    return std::nullopt;
  return analysis::nominal_value(axis);
}

std::string value_text(double v, std::optional<double> nominal) {
  char b[32];
  std::snprintf(b, sizeof b, "%g%s", v, nominal && v == *nominal ? " (nominal)" : "");
  return b;
}

}  // namespace

void add_robust_command(Program& program) {
  auto a = std::make_shared<RobustArgs>();
  a->course.runs = 5;
  auto* cmd = program.add_command(
      "robust",
      "Where does a gait break? Speed and falls over body mass, motor strength, friction, noise, barriers, servo speed",
      [a] {
        auto grids = analysis::default_grids();
        for (const auto& text : a->grids) {
          AxisGrid g;
          try {
            g = analysis::parse_axis_grid(text);
          } catch (const std::invalid_argument& e) {
            throw InputError(std::string("--axis ") + e.what());
          }
          for (auto& d : grids)
            if (d.axis == g.axis) d = g;
        }
        auto grid_of = [&](RobustAxis axis) {
          for (const auto& g : grids)
            if (g.axis == axis) return g;
          throw std::logic_error("no grid for an axis");
        };
        Conditions conditions(a->course);
        std::vector<AxisTable> tables;
        for (const auto& name : a->axes) {
          AxisTable t{grid_of(axis_or_throw(name, "--axes")), {}};
          for (double v : t.grid.values) t.cells.push_back(conditions.add({{t.grid.axis, v}}));
          tables.push_back(std::move(t));
        }
        std::optional<Map> map;
        if (a->map != "none") {
          const auto comma = a->map.find(',');
          if (comma == std::string::npos) throw InputError("--map: '" + a->map + "' is not ROWS,COLUMNS or none");
          const auto r = axis_or_throw(a->map.substr(0, comma), "--map"),
                     c = axis_or_throw(a->map.substr(comma + 1), "--map");
          if (r == c) throw InputError("--map: rows and columns must be two different axes");
          map = Map{grid_of(r), grid_of(c), {}};
          for (double rv : map->rows.values) {
            map->cells.emplace_back();
            for (double cv : map->columns.values) map->cells.back().push_back(conditions.add({{r, rv}, {c, cv}}));
          }
        }
        if (!a->svg.empty() && !map) throw InputError("--svg draws the map: give --map ROWS,COLUMNS");
        const auto net = hinton::load_net_file(resolve_data_file(a->net));
        const auto results = conditions.measure(net);

        if (!a->svg.empty()) {
          SpeedMap cells{map->rows, map->columns, {}};
          for (const auto& row : map->cells) {
            cells.cells.emplace_back();
            for (auto i : row) cells.cells.back().push_back(results[i]);
          }
          write_text_file(a->svg, analysis::render_heat_map_svg(speed_heat_map(cells, net.name, a->course.runs)));
        }
        if (a->json_out) {
          json out = {{"net", a->net},
                      {"runs", a->course.runs},
                      {"seed", a->course.seed},
                      {"distance_m", a->course.distance_m},
                      {"flying_start_s", a->course.flying_start_s},
                      {"axes", json::array()}};
          for (const auto& t : tables) {
            json cells = json::array();
            for (std::size_t k = 0; k < t.cells.size(); ++k)
              cells.push_back(cell_json(t.grid.values[k], results[t.cells[k]]));
            out["axes"].push_back({{"axis", analysis::axis_name(t.grid.axis)},
                                   {"meaning", analysis::axis_meaning(t.grid.axis)},
                                   {"cells", cells}});
          }
          if (map) {
            json rows = json::array();
            for (std::size_t r = 0; r < map->cells.size(); ++r) {
              json row = json::array();
              for (std::size_t c = 0; c < map->cells[r].size(); ++c) {
                auto cell = cell_json(map->columns.values[c], results[map->cells[r][c]]);
                cell["row_value"] = map->rows.values[r];
                row.push_back(cell);
              }
              rows.push_back(row);
            }
            out["map"] = {
                {"rows", {{"axis", analysis::axis_name(map->rows.axis)}, {"values", map->rows.values}}},
                {"columns", {{"axis", analysis::axis_name(map->columns.axis)}, {"values", map->columns.values}}},
                {"cells", rows}};
          }
          std::printf("%s\n", out.dump(2).c_str());
          return kExitOk;
        }
        std::printf(
            "isee robust %s: %u runs per condition (seeds %llu-%llu, the same in every condition), %.2g m after "
            "a %.3g s flying start\n",
            a->net.c_str(), a->course.runs, static_cast<unsigned long long>(a->course.seed),
            static_cast<unsigned long long>(a->course.seed + a->course.runs - 1), a->course.distance_m,
            a->course.flying_start_s);
        for (const auto& t : tables) {
          std::printf("\n%-22s %10s %8s %8s %6s %9s\n", std::string(analysis::axis_meaning(t.grid.axis)).c_str(),
                      "mean cm/s", "min", "max", "falls", "deg/m");
          const auto nominal = nominal_of(t.grid.axis, a->course, net);
          for (std::size_t k = 0; k < t.cells.size(); ++k) {
            const auto& s = results[t.cells[k]];
            std::printf("  %-20s %10.2f %8.2f %8.2f %3u/%-2zu %9.2f\n", value_text(t.grid.values[k], nominal).c_str(),
                        s.mean_cm_s, s.min_cm_s, s.max_cm_s, s.fell, s.runs.size(), s.drift_deg_per_m);
          }
        }
        if (map) {
          std::printf("\nmean cm/s (falls): %s down, %s across\n%-10s",
                      std::string(analysis::axis_meaning(map->rows.axis)).c_str(),
                      std::string(analysis::axis_meaning(map->columns.axis)).c_str(), "");
          for (double v : map->columns.values) std::printf(" %11g", v);
          std::printf("\n");
          for (std::size_t r = 0; r < map->cells.size(); ++r) {
            std::printf("%-10g", map->rows.values[r]);
            for (auto i : map->cells[r]) {
              char cell[32];
              std::snprintf(cell, sizeof cell, "%.1f (%u)", results[i].mean_cm_s, results[i].fell);
              std::printf(" %11s", cell);
            }
            std::printf("\n");
          }
        }
        return kExitOk;
      });
  cmd->add_option("--net", a->net, "Controller network (JSON)")->required();
  add_course_options(cmd, a->course);
  cmd->add_option("--axes", a->axes, "Axes of the tables, e.g. mass,strength (default: all of them)")->delimiter(',');
  cmd->add_option("--axis", a->grids, "Values of an axis, e.g. strength=0.5,0.75,1 (repeatable)");
  cmd->add_option("--map", a->map, "Two axes crossed in a map, ROWS,COLUMNS, or none")->capture_default_str();
  cmd->add_flag("--json", a->json_out, "Print JSON");
  cmd->add_option("--svg", a->svg, "Also draw the map as a heat map into this SVG file");
}

}  // namespace isee::cli
