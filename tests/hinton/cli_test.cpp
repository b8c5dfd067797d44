// The `hinton` binary: run-net, net-dot, validate; stdout carries only results, errors go to
// stderr; exit codes 0 ok, 1 bad input file, 2 bad command line.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

const std::string kHinton = std::string(ISEE_BIN_DIR) + "/hinton";
const std::string kData = ISEE_TESTDATA_DIR;

// Per-process scratch files: ctest -j and other build dirs may run this test at the same time.
std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("hinton_cli_test_" + std::to_string(::getpid()) + "_" + name);
}

// Removes this process's scratch files when the test executable exits.
const struct ScratchCleanup {
  ~ScratchCleanup() {
    std::error_code ec;
    for (const char* name : {"out", "err", "net.svg"}) std::filesystem::remove(scratch(name), ec);
  }
} kScratchCleanup;

struct Run {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `hinton <args>` through the shell from /tmp, capturing stdout and stderr separately.
Run hinton(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto out = scratch("out"), err = scratch("err");
  const std::string command =
      "cd " + dir.string() + " && " + kHinton + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(command.c_str());
  Run run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  return run;
}

// The binary runs glibc's tanh; a volatile argument keeps GCC from folding a correctly rounded one.
double tanh_rt(double x) {
  volatile double v = x;
  return std::tanh(v);
}

std::string g17(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

TEST_CASE("run-net prints every neuron's output per step", "[hinton][cli]") {
  // chain.json: 0 (input) -0.5-> 1 (hidden, bias 0.1) -(-2)-> 2 (output), 2 -0.3-> 2.
  const Run run = hinton("run-net --net " + kData + "/chain.json --steps 3");
  CHECK(run.code == 0);
  CHECK(run.err.empty());
  const double o1 = tanh_rt(0.1);
  const double o2_2 = tanh_rt(-2.0 * o1);
  const double o2_3 = tanh_rt(-2.0 * o1 + 0.3 * o2_2);
  const std::string expected = "step,0,1,2\n1,0," + g17(o1) + ",0\n2,0," + g17(o1) + "," + g17(o2_2) + "\n3,0," +
                               g17(o1) + "," + g17(o2_3) + "\n";
  CHECK(run.out == expected);
  CHECK(hinton("run-net --csv --net " + kData + "/chain.json --steps 3").out == expected);
}

TEST_CASE("run-net reads one input row per step, missing rows are 0", "[hinton][cli]") {
  const Run run = hinton("run-net --net " + kData + "/chain.json --steps 3 --inputs " + kData + "/chain_inputs.csv");
  REQUIRE(run.code == 0);
  // rows: x = 1, 0.5, (missing) 0.
  const double h1 = tanh_rt(0.1 + 0.5 * 1.0), h2 = tanh_rt(0.1 + 0.5 * 0.5), h3 = tanh_rt(0.1);
  const double y2 = tanh_rt(-2.0 * h1), y3 = tanh_rt(-2.0 * h2 + 0.3 * y2);
  CHECK(run.out == "step,0,1,2\n1,1," + g17(h1) + ",0\n2,0.5," + g17(h2) + "," + g17(y2) + "\n3,0," + g17(h3) + "," +
                       g17(y3) + "\n");
  CHECK(hinton("run-net --net " + kData + "/chain.json --steps 0").out == "step,0,1,2\n");
}

TEST_CASE("run-net rejects bad input tables naming row and column", "[hinton][cli]") {
  Run run = hinton("run-net --net " + kData + "/chain.json --steps 3 --inputs " + kData + "/bad_columns.csv");
  CHECK(run.code == 1);
  CHECK(run.out.empty());
  CHECK_THAT(run.err, Catch::Contains("bad_columns.csv: row 2: has 2 column(s), expected 1"));
  run = hinton("run-net --net " + kData + "/chain.json --steps 3 --inputs " + kData + "/bad_cell.csv");
  CHECK(run.code == 1);
  CHECK(run.out.empty());
  CHECK_THAT(run.err, Catch::Contains("bad_cell.csv: row 3, column 1: 'abc' is not a finite number"));
}

TEST_CASE("bad network files exit 1 with the error on stderr only", "[hinton][cli]") {
  for (const std::string command : {"run-net --steps 1 --net", "net-dot --net", "validate --net"}) {
    const Run run = hinton(command + " " + kData + "/into_input.json");
    INFO(command);
    CHECK(run.code == 1);
    CHECK(run.out.empty());
    CHECK_THAT(run.err, Catch::Contains("into_input.json: synapse #1 (1 -> 0): target 0 is an INPUT neuron"));
  }
  const Run missing = hinton("validate --net no_such_net.json");
  CHECK(missing.code == 1);
  CHECK(missing.out.empty());
  CHECK_THAT(missing.err, Catch::Contains("no_such_net.json"));
  const Run malformed = hinton("validate --net " + kData + "/malformed.json");
  CHECK(malformed.code == 1);
  CHECK_THAT(malformed.err, Catch::Contains("malformed.json: not a valid network JSON file"));
}

TEST_CASE("validate summarises a good file", "[hinton][cli]") {
  const Run run = hinton("validate --net " + kData + "/chain.json");
  CHECK(run.code == 0);
  CHECK(run.out == "ok: 3 neurons (1/1/1), 3 synapses\n");
  const Run many = hinton("validate --net " + kData + "/duplicate_id.json");
  CHECK(many.code == 1);
  CHECK_THAT(many.err, Catch::Contains("duplicate id 3") && Catch::Contains("1 problem(s)"));
}

TEST_CASE("the shipped example networks are valid and found through the data dir", "[hinton][cli]") {
  const auto dir = std::filesystem::path(ISEE_SOURCE_DIR) / "examples" / "networks";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    // A path relative to the data dir works from any working directory (the test runs in /tmp).
    const Run run = hinton("validate --net examples/networks/" + entry.path().filename().string());
    INFO(entry.path());
    CHECK(run.code == 0);
    CHECK_THAT(run.out, Catch::StartsWith("ok: "));
    ++checked;
  }
  CHECK(checked >= 2);
}

TEST_CASE("net-dot writes DOT to stdout and SVG on request", "[hinton][cli]") {
  const Run run = hinton("net-dot --net " + kData + "/chain.json");
  CHECK(run.code == 0);
  CHECK_THAT(run.out, Catch::StartsWith("digraph \"chain\" {") &&
                          Catch::Contains("n2 -> n2 [color=red, fontcolor=red, label=\"0.3\"]"));
  if (std::system("command -v dot > /dev/null 2>&1") == 0) {
    const auto svg = scratch("net.svg");
    std::filesystem::remove(svg);
    const Run with_svg = hinton("net-dot --net " + kData + "/chain.json --svg " + svg.string());
    CHECK(with_svg.code == 0);
    CHECK_THAT(slurp(svg), Catch::Contains("<svg"));
    std::filesystem::remove(svg);
  }
  const std::string env_prefix = "PATH=/nonexistent ";
  const auto dir = std::filesystem::temp_directory_path();
  const std::string command = "cd " + dir.string() + " && " + env_prefix + kHinton + " net-dot --net " + kData +
                              "/chain.json --svg x.svg > /dev/null 2> " + scratch("err").string();
  const int status = std::system(command.c_str());
  CHECK(WEXITSTATUS(status) == 1);
  CHECK_THAT(slurp(scratch("err")), Catch::Contains("Graphviz 'dot' is not installed"));
}

TEST_CASE("command-line mistakes exit 2, --help and --version exit 0", "[hinton][cli]") {
  CHECK(hinton("run-net --net " + kData + "/chain.json").code == 2);  // --steps missing
  CHECK(hinton("run-net --net " + kData + "/chain.json --steps -1").code == 2);
  CHECK(hinton("run-net --net " + kData + "/chain.json --steps many").code == 2);
  CHECK(hinton("run-net --steps 3").code == 2);
  CHECK(hinton("validate --net x --bogus").code == 2);
  CHECK(hinton("frobnicate").code == 2);
  const Run bare = hinton("");
  CHECK(bare.code == 2);
  CHECK(bare.out.empty());
  const Run help = hinton("--help");
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Catch::Contains("run-net") && Catch::Contains("net-dot") && Catch::Contains("validate"));
  const Run version = hinton("--version");
  CHECK(version.code == 0);
  CHECK_THAT(version.out, Catch::StartsWith("hinton "));
}
