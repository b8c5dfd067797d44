// The yars binary: describe (table and JSON), episode CSV, byte-identical across processes and
// equal to the same episode run in this process; exit codes for bad input.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_util.hpp"
#include "yars/cli/describe_command.hpp"
#include "yars/cli/episode_csv.hpp"
#include "yars/core/joint_mapping.hpp"

using namespace yars;
using Catch::Matchers::Contains;

namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("yars_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the yars binary; returns the exit code, stdout and stderr.
struct Run {
  int code;
  std::string out, err;
};

Run yars_cli(const std::string& args) {
  const fs::path dir = scratch();
  const std::string cmd =
      std::string(ISEE_BIN_DIR) + "/yars " + args + " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

}  // namespace

TEST_CASE("cli: describe --json lists every channel", "[yars][cli]") {
  const Run r = yars_cli("describe --robot aibo --json");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("\"robot\": \"aibo\"") && Contains("\"control_period_s\": 0.008"));
  CHECK_THAT(r.out, Contains("{\"name\": \"rf2.cmd\", \"min_rad\": -0.1745, \"max_rad\": 1.535}"));
  CHECK_THAT(r.out, Contains("{\"name\": \"lf.contact\", \"min\": 0, \"max\": 1, \"unit\": \"1\"}"));
  CHECK_THAT(r.out, Contains("{\"name\": \"rf1.torque\", \"unit\": \"N m\"}"));
  CHECK(r.out == description_json(describe(*test::aibo())));
  const Run table = yars_cli("describe --robot arm");
  REQUIRE(table.code == 0);
  CHECK_THAT(table.out, Contains("robot arm") && Contains("shoulder.cmd") && Contains("tip.paw_force"));
}

TEST_CASE("cli: JSON strings are escaped", "[yars][cli]") {
  RobotDescription d;
  d.robot = "a\"b\\c\nd\x01";
  CHECK_THAT(description_json(d), Contains(R"("robot": "a\"b\\c\nd\u0001")"));
}

TEST_CASE("cli: episode CSV is byte-identical across processes and equals the in-process run",
          "[yars][cli][determinism]") {
  const fs::path dir = scratch();
  const std::string args = "episode --robot aibo --seed 9 --steps 300 --motors sine --csv ";
  const Run a = yars_cli(args + (dir / "a.csv").string());
  const Run b = yars_cli(args + (dir / "b.csv").string());
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  const std::string csv = slurp(dir / "a.csv");
  CHECK(csv == slurp(dir / "b.csv"));
  CHECK_THAT(a.err, Contains("mean speed") && Contains("cm/s") && Contains("step_limit"));

  // Header and row count.
  const std::string header = csv.substr(0, csv.find('\n'));
  CHECK(header.rfind("step,t,x,y,z,roll,pitch,yaw,rf1.angle,", 0) == 0);
  CHECK_THAT(header, Contains(",lf.contact,rf1.cmd,") && Contains("lf3.cmd"));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 302);  // header + steps 0..300

  // The same episode in this process, written with the same CSV code.
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.seed = 9;
  spec.max_steps = 300;
  Episode e(m, spec);
  std::FILE* f = std::fopen((dir / "in_process.csv").c_str(), "w");
  REQUIRE(f != nullptr);
  write_csv_header(f, describe(*m));
  std::vector<double> hold;  // row 0: the servo targets = the start pose
  for (int i = 0; i < 12; ++i)
    hold.push_back(to_normalised(m->dofs[i], e.observation().observables[kObservablePoseCount + 3 * i]));
  write_csv_row(f, e.observation(), hold);
  while (!e.observation().done) {
    const auto c = sine_gait_commands(*m, e.observation().t);
    write_csv_row(f, e.step(c), c);
  }
  std::fclose(f);
  CHECK(slurp(dir / "in_process.csv") == csv);

  const Run to_stdout = yars_cli("episode --robot aibo --seed 9 --steps 300 --motors sine --csv -");
  CHECK(to_stdout.out == csv);
  fs::remove_all(dir);
}

TEST_CASE("cli: bad input exits 1 with a message, a bad command line exits 2", "[yars][cli][errors]") {
  const Run unknown = yars_cli("describe --robot nosuchbot");
  CHECK(unknown.code == 1);
  CHECK_THAT(unknown.err, Contains("unknown robot 'nosuchbot'"));
  const Run bad_file = yars_cli(std::string("episode --steps 5 --robot ") + ISEE_TESTDATA_DIR + "/bad_mesh.urdf");
  CHECK(bad_file.code == 1);
  CHECK_THAT(bad_file.err, Contains("mesh"));
  CHECK(yars_cli("episode --motors wiggle").code == 2);
  CHECK(yars_cli("episode --substeps 0").code == 2);
  const Run barriers = yars_cli("episode --steps 50 --env barriers --substeps 4 --noise 0 --motors zero");
  CHECK(barriers.code == 0);
}

TEST_CASE("cli: the cart-pole described (JSON null for an unbounded range) and run as CSV", "[yars][cli]") {
  const Run json = yars_cli("describe --robot double-pole --json");
  REQUIRE(json.code == 0);
  CHECK_THAT(json.out, Contains("\"name\": \"cart.v\", \"min\": null, \"max\": null"));
  CHECK_THAT(json.out, Contains("\"name\": \"cart.cmd\""));
  CHECK(json.out.find("inf") == std::string::npos);  // JSON has no infinity
  const Run table = yars_cli("describe --robot double-pole");
  CHECK_THAT(table.out, Contains("cart.cmd          (not a joint)") && Contains("balanced"));

  const Run csv = yars_cli("episode --robot double-pole --motors zero --steps 300 --csv -");
  REQUIRE(csv.code == 0);
  std::istringstream lines(csv.out);
  std::string header, row, last;
  std::getline(lines, header);
  CHECK(header.rfind("step,x,vx,pole1.q,pole1.qd,pole2.q,pole2.qd,force,t,fell,balanced,cart.x,", 0) == 0);
  int rows = 0;
  while (std::getline(lines, row)) {
    last = row;
    ++rows;
  }
  // Left alone the poles fall before the step limit: the last row is the fall.
  CHECK(rows > 2);
  CHECK(rows < 301);
  CHECK_THAT(csv.err, Contains("double-pole:") && Contains("status fell"));
  // The same episode in this process: the last row's pole angle, bit for bit.
  Episode e(load_robot("double-pole"), EpisodeSpec{.max_steps = 300});
  while (!e.observation().done) e.step(std::vector<double>{0.0});
  char q[64];
  std::snprintf(q, sizeof q, ",%.17g,", e.observation().observables[2]);
  CHECK_THAT(last, Contains(q));

  const Run sine = yars_cli("episode --robot double-pole --motors sine");
  CHECK(sine.code == 1);
  CHECK_THAT(sine.err, Contains("the cart-pole takes --motors zero"));
}
