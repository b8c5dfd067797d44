#pragma once
// A whole text as one number, as std::stod reads it: "0.5" is 0.5, while "0.5x", "" and "1 2" are
// not numbers. "nan" and "inf" are read: the caller's range check names them (e.g. settings_problems:
// "sensor_noise is not finite"). One reading for every flag, file field and axis value.
#include <optional>
#include <stdexcept>
#include <string>

namespace isee {

inline std::optional<double> parse_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return v;
}

}  // namespace isee
