// Input schedules for run-net: one row per step, one column per INPUT neuron.
#include "hinton/io/inputs_csv.hpp"

#include <catch2/catch.hpp>
#include <sstream>

#include "common/app.hpp"

namespace {

std::vector<std::vector<double>> parse(const std::string& text, std::size_t columns) {
  std::istringstream in(text);
  return hinton::read_input_rows(in, columns, "in.csv");
}

}  // namespace

TEST_CASE("input rows parse numbers exactly", "[hinton][csv]") {
  const auto rows = parse("0.1, -2\n+3e-5,4\r\n 0.30000000000000004 ,-0\n", 2);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] == std::vector<double>{0.1, -2.0});
  CHECK(rows[1] == std::vector<double>{3e-5, 4.0});
  CHECK(rows[2][0] == 0.30000000000000004);
  CHECK(std::signbit(rows[2][1]));
  CHECK(parse("", 2).empty());
  CHECK(parse("\n\n", 0).size() == 2);  // a network without inputs: empty rows
}

TEST_CASE("bad input rows name row and column", "[hinton][csv]") {
  CHECK_THROWS_WITH(parse("1,2\n3\n", 2),
                    "in.csv: row 2: has 1 column(s), expected 2 (one per INPUT "
                    "neuron, ascending id)");
  CHECK_THROWS_WITH(parse("1,2\n3,x\n", 2), "in.csv: row 2, column 2: 'x' is not a finite number");
  CHECK_THROWS_WITH(parse("1,\n", 2), "in.csv: row 1, column 2: '' is not a finite number");
  CHECK_THROWS_WITH(parse("nan,1\n", 2), Catch::Contains("row 1, column 1: 'nan'"));
  CHECK_THROWS_WITH(parse("1e999,1\n", 2), Catch::Contains("'1e999' is not a finite number"));
  CHECK_THROWS_WITH(parse("+-1,1\n", 2), Catch::Contains("'+-1'"));
  CHECK_THROWS_WITH(parse("1 2,1\n", 2), Catch::Contains("'1 2'"));
  CHECK_THROWS_AS(parse("\n", 1), isee::InputError);
  CHECK_THROWS_WITH(hinton::load_input_rows("/nonexistent/in.csv", 1),
                    Catch::Contains("/nonexistent/in.csv: inputs file not found"));
}
