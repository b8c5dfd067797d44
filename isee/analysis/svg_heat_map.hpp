#pragma once
// A heat map as SVG text (no dependency): a grid of coloured cells with their value written in
// them, labelled rows and columns, and a colour scale. Used for isee robust's map (mean speed of a
// gait over two conditions, with the falls of each cell).
#include <string>
#include <vector>

namespace isee::analysis {

struct HeatMap {
  std::string title, row_label, column_label, value_label;
  std::vector<double> rows, columns;           // the axis values
  std::vector<std::vector<double>> value;      // [row][column]: the colour and the number in the cell
  std::vector<std::vector<std::string>> note;  // [row][column]: a second line in the cell (may be empty)
};

// Low values dark blue, high values yellow (viridis). Throws std::invalid_argument when the
// value (or a non-empty note) grid does not match the rows and columns.
std::string render_heat_map_svg(const HeatMap& map, int cell_width = 90, int cell_height = 44);

}  // namespace isee::analysis
