// The local farm as a user runs it: `isee run` starts evosun, workers and simulators as processes.
// Killing a worker mid-run changes nothing in the statistics; killing the launcher leaves no
// process behind. Slow (real physics, several processes): label "slow".
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "evosun/store/run_store.hpp"
#include "tests/wait_until.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kIsee = std::string(ISEE_BIN_DIR) + "/isee";

fs::path scratch(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("isee-launcher-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A small co-evolution on the Aibo, generations of about a second each.
fs::path write_experiment(const fs::path& dir, int generations = 3) {
  const auto nets = fs::path(ISEE_SOURCE_DIR) / "experiments" / "networks";
  std::ofstream f(dir / "tiny.yaml");
  f << "robot: aibo\nseed: 3\nworkers: 2\nbudget: {generations: " << generations
    << "}\n"
       "evaluation: {steps: 150, fitness: [{kind: signed_square_sum, channel: x}]}\n"
       "populations:\n"
       "  - {name: legs, start: "
    << (nets / "leg-empty.json").string()
    << ", params: {target_size: 10, min_size: 2, max_size: 30, p_weight: 0.5, sigma_weight: 0.5}}\n"
       "  - {name: cpg, start: "
    << (nets / "cpg-so2.json").string()
    << ", params: {freeze: full, target_size: 1, min_size: 1, max_size: 2}}\n"
       "blueprint:\n"
       "  - {population: legs, instance: rf, substitutions: {leg: rf}}\n"
       "  - {population: legs, instance: rh, substitutions: {leg: rh}}\n"
       "  - {population: legs, instance: lh, substitutions: {leg: lh}}\n"
       "  - {population: legs, instance: lf, substitutions: {leg: lf}}\n"
       "  - {population: cpg, instance: cpg}\n";
  return dir / "tiny.yaml";
}

std::string stats_of(const fs::path& run_dir) {
  auto store = evosun::RunStore::open(run_dir);
  std::string out;
  char buf[128];
  for (const auto& g : store.generations())
    for (const auto& p : g.populations) {
      std::snprintf(buf, sizeof buf, "%llu %s %llu %.17g %.17g\n", static_cast<unsigned long long>(g.index),
                    p.name.c_str(), static_cast<unsigned long long>(p.size), p.best, p.mean);
      out += buf;
    }
  return out;
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Processes whose command line contains `pattern` (its first character bracketed, so that the
// shell running pgrep does not count itself).
// Waits until the run in `run_dir` has saved at least one generation (the database is read while
// evosun writes it: WAL).
void wait_for_generation(const fs::path& run_dir) {
  const bool saved = testwait::wait_until(
      [&] {
        if (!fs::exists(run_dir / "run.db")) return false;
        try {
          return !evosun::RunStore::open(run_dir).generations().empty();
        } catch (const std::exception&) {
          return false;  // being created
        }
      },
      std::chrono::seconds(120));
  if (!saved) FAIL("no generation was saved in " << run_dir);
}

// The step of a wait whose every look runs a process (pgrep, pkill, a database open): look every
// 100 ms rather than wait_until's 10.
void between_looks() { std::this_thread::sleep_for(std::chrono::milliseconds(100)); }

// Runs a shell command; true if it exited 0 (pkill: something was killed).
bool sh(const std::string& cmd) { return WEXITSTATUS(std::system(cmd.c_str())) == 0; }

int count_processes(const std::string& pattern) {
  const std::string re = "[" + pattern.substr(0, 1) + "]" + pattern.substr(1);
  const std::string cmd = "pgrep -f -c '" + re + "' > /tmp/isee-pgrep-" + std::to_string(::getpid());
  std::system(cmd.c_str());
  std::ifstream in("/tmp/isee-pgrep-" + std::to_string(::getpid()));
  int n = 0;
  in >> n;
  return n;
}

}  // namespace

TEST_CASE("killing a worker mid-run leaves the statistics identical to an inline run", "[farm][slow]") {
  const auto dir = scratch("kill");
  const auto exp = write_experiment(dir, 8);
  REQUIRE(wait_exit(spawn({kIsee, "run", exp.string(), "--run-dir", (dir / "inline").string(), "--inline",
                           "--log-level", "warn"})) == 0);
  const auto reference = stats_of(dir / "inline");
  REQUIRE_FALSE(reference.empty());

  const auto farm_dir = dir / "farm";
  const pid_t pid = spawn({kIsee, "run", exp.string(), "--run-dir", farm_dir.string(), "--log-level", "warn"});
  // Once the first generation is saved, kill worker 0 with SIGKILL. evosun is paused (SIGSTOP)
  // meanwhile, so the kill lands while the run still goes, however fast the machine.
  wait_for_generation(farm_dir);
  const std::string server = "'[e]vosun .*" + farm_dir.string() + "'";  // [e]: not this shell itself
  REQUIRE(sh("pkill -STOP -f " + server));
  CHECK(sh("pkill -9 -f '[h]inton worker.*farm/w0'"));
  REQUIRE(sh("pkill -CONT -f " + server));
  REQUIRE(wait_exit(pid) == 0);
  CHECK(stats_of(farm_dir) == reference);
  auto store = evosun::RunStore::open(farm_dir);
  const auto events = store.event_counts();
  // Two workers joined, and the one the launcher restarted joined again (as a rejoin if it came back
  // before the server declared it dead).
  const auto joined = (events.count("worker_join") ? events.at("worker_join") : 0) +
                      (events.count("worker_rejoin") ? events.at("worker_rejoin") : 0);
  CHECK(joined >= 3);
  fs::remove_all(dir);
}

TEST_CASE(
    "isee run --simulator-processes --in-flight: each worker keeps the batches asked for, the statistics unchanged",
    "[farm][slow]") {
  const auto dir = scratch("inflight");
  const auto exp = write_experiment(dir);
  REQUIRE(wait_exit(spawn({kIsee, "run", exp.string(), "--run-dir", (dir / "inline").string(), "--inline",
                           "--log-level", "warn"})) == 0);
  // Each worker names its simulator and its batches in flight once, at debug level and above.
  const auto count_in = [](const fs::path& log, const std::string& what) {
    std::ifstream in(log);
    int n = 0;
    for (std::string line; std::getline(in, line);) n += line.find(what) != std::string::npos;
    return n;
  };
  for (const std::string in_flight : {"3", "1"}) {
    const auto run_dir = dir / ("farm" + in_flight);
    const auto log = dir / ("farm" + in_flight + ".log");
    REQUIRE(sh(kIsee + " run " + exp.string() + " --run-dir " + run_dir.string() +
               " --simulator-processes --in-flight " + in_flight + " --log-level debug > " + log.string() + " 2>&1"));
    CHECK(count_in(log, in_flight == "1" ? "lockstep (1 batch in flight)" : "3 batches in flight") == 2);
    CHECK(stats_of(run_dir) == stats_of(dir / "inline"));
  }
  fs::remove_all(dir);
}

TEST_CASE("no farm process outlives a launcher killed with SIGKILL", "[farm][slow]") {
  const auto dir = scratch("orphans");
  const auto exp = write_experiment(dir);
  const auto run_dir = dir / "orphan-run";
  const pid_t pid =
      spawn({kIsee, "run", exp.string(), "--run-dir", run_dir.string(), "--generations", "50", "--log-level", "warn"});
  REQUIRE(testwait::wait_until([] { return count_processes("orphan-run/w1") >= 1; }, std::chrono::seconds(60),
                               between_looks));
  REQUIRE(count_processes("orphan-run") >= 3);
  ::kill(pid, SIGKILL);
  wait_exit(pid);
  CHECK(
      testwait::wait_until([] { return count_processes("orphan-run") == 0; }, std::chrono::seconds(60), between_looks));
  fs::remove_all(dir);
}

TEST_CASE("killing a simulator under a worker leaves the statistics identical", "[farm][slow]") {
  const auto dir = scratch("yarskill");
  const auto exp = write_experiment(dir, 8);
  REQUIRE(wait_exit(spawn({kIsee, "run", exp.string(), "--run-dir", (dir / "inline").string(), "--inline",
                           "--log-level", "warn"})) == 0);
  const auto run_dir = dir / "yarskill";
  const pid_t pid = spawn(
      {kIsee, "run", exp.string(), "--run-dir", run_dir.string(), "--simulator-processes", "--log-level", "warn"});
  wait_for_generation(run_dir);
  // The simulator of worker 0: its endpoint is on the worker's command line.
  const std::string kill =
      "pgrep -af '[h]inton worker.*yarskill/w0' | sed -n 's/.*--sim \\([^ ]*\\).*/\\1/p' | head -1 | "
      "xargs -I{} pkill -9 -f 'yars serve --bind {}'";
  CHECK(sh(kill));
  REQUIRE(wait_exit(pid) == 0);
  CHECK(stats_of(run_dir) == stats_of(dir / "inline"));
  fs::remove_all(dir);
}

TEST_CASE("killing evosun and resuming gives the statistics of an undisturbed run", "[farm][slow]") {
  const auto dir = scratch("evokill");
  const auto exp = write_experiment(dir, 8);
  REQUIRE(wait_exit(spawn({kIsee, "run", exp.string(), "--run-dir", (dir / "inline").string(), "--inline",
                           "--log-level", "warn"})) == 0);
  const auto run_dir = dir / "evokill";
  const pid_t pid = spawn({kIsee, "run", exp.string(), "--run-dir", run_dir.string(), "--log-level", "warn"});
  wait_for_generation(run_dir);
  CHECK(sh("pkill -9 -f '[e]vosun --config .*evokill'"));
  CHECK(wait_exit(pid) != 0);  // the launcher reports evosun's death and stops the farm
  REQUIRE(wait_exit(spawn({kIsee, "resume", run_dir.string(), "--log-level", "warn"})) == 0);
  CHECK(stats_of(run_dir) == stats_of(dir / "inline"));
  // The launcher only looks; evosun --resume records the resume, once.
  int resumes = 0;
  for (const auto& [generation, what] : evosun::RunStore::open(run_dir).config_changes())
    resumes += what.rfind("resume", 0) == 0;
  CHECK(resumes == 1);
  fs::remove_all(dir);
}

namespace {

// A TCP port nobody listens on now (the kernel's pick for port 0).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  socklen_t len = sizeof addr;
  REQUIRE(::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0);
  ::close(fd);
  return ntohs(addr.sin_port);
}

bool has_event(const fs::path& run_dir, const std::string& kind, const std::string& text_prefix) {
  if (!fs::exists(run_dir / "run.db")) return false;
  try {
    for (const auto& e : evosun::RunStore::open(run_dir).events(10000))
      if (e.kind == kind && e.text.rfind(text_prefix, 0) == 0) return true;
  } catch (const std::exception&) {}
  return false;
}

}  // namespace

TEST_CASE("isee run --bind: a worker of another machine joins the launcher's farm, results unchanged", "[farm][slow]") {
  const auto dir = scratch("bind");
  const auto exp = write_experiment(dir, 6);
  REQUIRE(wait_exit(spawn({kIsee, "run", exp.string(), "--run-dir", (dir / "inline").string(), "--inline",
                           "--log-level", "warn"})) == 0);
  const auto run_dir = dir / "bindrun";
  const std::string endpoint = "tcp://127.0.0.1:" + std::to_string(free_port());
  const pid_t pid = spawn({kIsee, "run", exp.string(), "--run-dir", run_dir.string(), "--workers", "1", "--bind",
                           endpoint, "--log-level", "warn"});
  // The launcher's own worker is paused until the other one has joined, so the run cannot end
  // without it (the paused worker's leases are reissued once it is declared silent).
  REQUIRE(testwait::wait_until([] { return sh("pkill -STOP -f '[h]inton worker.*bindrun/w0'"); },
                               std::chrono::seconds(60), between_looks));
  const pid_t remote = spawn({std::string(ISEE_BIN_DIR) + "/hinton", "worker", "--server", endpoint, "--id", "remote",
                              "--threads", "1", "--log-level", "warn"});
  CHECK(testwait::wait_until([&] { return has_event(run_dir, "worker_join", "remote"); }, std::chrono::seconds(120),
                             between_looks));
  CHECK(sh("pkill -CONT -f '[h]inton worker.*bindrun/w0'"));
  REQUIRE(wait_exit(pid) == 0);
  ::kill(remote, SIGTERM);
  wait_exit(remote);
  CHECK(stats_of(run_dir) == stats_of(dir / "inline"));
  std::size_t by_remote = 0;
  auto store = evosun::RunStore::open(run_dir);
  for (const auto& g : store.generations())
    for (const auto& t : store.tasks(g.index)) by_remote += t.worker == "remote";
  CHECK(by_remote > 0);
  fs::remove_all(dir);
}
