#pragma once
// Input schedules for `hinton run-net --inputs`: CSV without header, one row per step, one column
// per INPUT neuron (ascending id). Cells are decimal numbers (surrounding spaces allowed); a row
// must have exactly the expected number of cells; non-finite values are rejected.
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace hinton {

// rows[step - 1][input]; throws isee::InputError naming source, 1-based row and column.
std::vector<std::vector<double>> read_input_rows(std::istream& in, std::size_t n_columns, const std::string& source);
std::vector<std::vector<double>> load_input_rows(const std::filesystem::path& path, std::size_t n_columns);

}  // namespace hinton
