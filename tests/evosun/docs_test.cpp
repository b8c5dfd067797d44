// docs/ens3.md is the spec: its parameter table must list exactly the fields of Ens3Params with
// the defaults of default_ens3_params().
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>

#include "evosun/core/ens3_params.hpp"

using namespace evosun;

namespace {

// Rows "| `name` | default | meaning |" between <!-- ens3-params:begin --> and <!-- ens3-params:end -->.
std::map<std::string, std::string> documented_defaults() {
  std::ifstream in(ISEE_SOURCE_DIR "/docs/ens3.md");
  REQUIRE(in);
  std::map<std::string, std::string> rows;
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("<!-- ens3-params:begin -->") != std::string::npos)
      inside = true;
    else if (line.find("<!-- ens3-params:end -->") != std::string::npos)
      inside = false;
    else if (inside && line.rfind("| `", 0) == 0) {
      const auto name_end = line.find('`', 3);
      const auto cell = line.find('|', name_end);
      const auto cell_end = line.find('|', cell + 1);
      std::string value = line.substr(cell + 1, cell_end - cell - 1);
      value.erase(0, value.find_first_not_of(' '));
      value.erase(value.find_last_not_of(' ') + 1);
      const bool fresh = rows.emplace(line.substr(3, name_end - 3), value).second;
      CHECK(fresh);
    }
  }
  return rows;
}

}  // namespace

TEST_CASE("docs/ens3.md parameter table equals default_ens3_params()", "[evosun][docs]") {
  auto rows = documented_defaults();
  const Ens3Params defaults = default_ens3_params();
  for_each_param(defaults, [&](std::string_view name, const auto& value) {
    INFO("field " << name);
    const auto row = rows.find(std::string(name));
    REQUIRE(row != rows.end());
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, Freeze>)
      CHECK(row->second == freeze_name(value));
    else if constexpr (std::is_same_v<T, PortWiring>)
      CHECK(row->second == port_wiring_name(value));
    else if constexpr (std::is_same_v<T, Algorithm>)
      CHECK(row->second == algorithm_name(value));
    else if constexpr (std::is_same_v<T, double>)
      CHECK(std::stod(row->second) == value);
    else
      CHECK(std::stoull(row->second) == value);
    rows.erase(row);
  });
  CHECK(rows.empty());  // no documented field that the code does not have
}
