#pragma once
// A gait's mean course speed over two crossed conditions (isee robust's map; isee report
// --robust), and its heat map.
#include <string>
#include <vector>

#include "isee/analysis/robustness.hpp"
#include "isee/analysis/svg_heat_map.hpp"
#include "isee/cli/course.hpp"

namespace isee::cli {

struct SpeedMap {
  analysis::AxisGrid rows, columns;
  std::vector<std::vector<CourseSummary>> cells;  // [row][column]
};

// Every cell runs `base` with the two axes set; all cells share the seeds (common random numbers)
// and run in one batch.
SpeedMap measure_speed_map(const hinton::NetSpec& net, const CourseOptions& base, const analysis::AxisGrid& rows,
                           const analysis::AxisGrid& columns);

// Mean speed per cell, with its falls noted.
analysis::HeatMap speed_heat_map(const SpeedMap& map, const std::string& net_name, unsigned runs);

}  // namespace isee::cli
