#include "isee/cli/speed_map.hpp"

namespace isee::cli {

SpeedMap measure_speed_map(const hinton::NetSpec& net, const CourseOptions& base, const analysis::AxisGrid& rows,
                           const analysis::AxisGrid& columns) {
  std::vector<CourseOptions> options;
  for (double r : rows.values)
    for (double c : columns.values) {
      CourseOptions o = base;
      analysis::apply_axis(rows.axis, r, o.sim);
      analysis::apply_axis(columns.axis, c, o.sim);
      options.push_back(o);
    }
  std::vector<CourseCase> cases;
  for (const auto& o : options) cases.push_back({&net, &o});
  const auto results = run_course_cases(cases);
  SpeedMap map{rows, columns, {}};
  for (std::size_t r = 0; r < rows.values.size(); ++r)
    map.cells.emplace_back(results.begin() + static_cast<std::ptrdiff_t>(r * columns.values.size()),
                           results.begin() + static_cast<std::ptrdiff_t>((r + 1) * columns.values.size()));
  return map;
}

analysis::HeatMap speed_heat_map(const SpeedMap& map, const std::string& net_name, unsigned runs) {
  analysis::HeatMap h;
  h.title = "mean speed of " + net_name + " (cm/s), falls of " + std::to_string(runs) + " runs";
  h.row_label = std::string(analysis::axis_meaning(map.rows.axis));
  h.column_label = std::string(analysis::axis_meaning(map.columns.axis));
  h.value_label = "cm/s";
  h.rows = map.rows.values;
  h.columns = map.columns.values;
  for (const auto& row : map.cells) {
    h.value.emplace_back();
    h.note.emplace_back();
    for (const auto& s : row) {
      h.value.back().push_back(s.mean_cm_s);
      h.note.back().push_back(s.fell ? std::to_string(s.fell) + " fell" : "");
    }
  }
  return h;
}

}  // namespace isee::cli
