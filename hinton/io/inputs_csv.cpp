#include "hinton/io/inputs_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

#include "common/app.hpp"

namespace hinton {
namespace {

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

std::vector<std::vector<double>> read_input_rows(std::istream& in, std::size_t n_columns, const std::string& source) {
  std::vector<std::vector<double>> rows;
  std::string line;
  for (std::size_t row = 1; std::getline(in, line); ++row) {
    const std::string where = source + ": row " + std::to_string(row);
    // An empty line is a row with no cells: right only for a network without INPUT neurons.
    const std::vector<std::string> cells = trim(line).empty() ? std::vector<std::string>{} : split_cells(line);
    if (cells.size() != n_columns) {
      throw isee::InputError(where + ": has " + std::to_string(cells.size()) + " column(s), expected " +
                             std::to_string(n_columns) + " (one per INPUT neuron, ascending id)");
    }
    std::vector<double>& values = rows.emplace_back(n_columns);
    for (std::size_t c = 0; c < n_columns; ++c) {
      const std::string& cell = cells[c];
      const char* first = cell.data();
      const char* last = cell.data() + cell.size();
      // from_chars takes no leading '+'; "+-1" stays an error.
      if (last - first > 1 && *first == '+' && first[1] != '-') ++first;
      const auto [end, ec] = std::from_chars(first, last, values[c]);
      if (cell.empty() || ec != std::errc() || end != last || !std::isfinite(values[c])) {
        throw isee::InputError(where + ", column " + std::to_string(c + 1) + ": '" + cell + "' is not a finite number");
      }
    }
  }
  return rows;
}

std::vector<std::vector<double>> load_input_rows(const std::filesystem::path& path, std::size_t n_columns) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw isee::InputError(path.string() + ": inputs file not found (or not a regular file)");
  }
  std::ifstream in(path);
  if (!in) throw isee::InputError(path.string() + ": cannot read inputs file");
  return read_input_rows(in, n_columns, path.string());
}

}  // namespace hinton
