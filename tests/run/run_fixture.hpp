#pragma once
// Shared pieces of the run tests: the FakeSim experiment (testdata/fake.yaml: three populations,
// a blueprint with a port and a substitution, two trials), scratch run directories, and a
// field-by-field comparison of `isee stats` rows (PopulationRow has no operator==).
#include <unistd.h>
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "evosun/config/experiment.hpp"
#include "evosun/core/evaluator.hpp"
#include "evosun/core/evolution.hpp"
#include "evosun/run/inline_evaluator.hpp"
#include "evosun/run/run_loop.hpp"
#include "evosun/store/run_store.hpp"
#include "tests/eval/fake_sim.hpp"

namespace runtest {

namespace fs = std::filesystem;

inline fs::path testdata(const std::string& name) { return fs::path(ISEE_TESTDATA_DIR) / name; }

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline evosun::Experiment fake_experiment() { return evosun::load_experiment(testdata("fake.yaml")); }

// A fresh, empty directory under the temp dir, removed with everything in it at scope exit.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("isee-run-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline evosun::RunRecord record_for(const evosun::Experiment& e, const std::string& id) {
  evosun::RunRecord r;
  r.run_id = id;
  r.experiment_path = testdata("fake.yaml").string();
  r.experiment_yaml = read_file(testdata("fake.yaml"));
  r.seed = e.seed;
  r.workers = e.workers;
  r.generations = e.budget.generations;
  return r;
}

// Hooks with a fake clock that advances one second per generation, so runs are deterministic.
struct FakeClock {
  double now = 0;
  evosun::RunHooks hooks() {
    evosun::RunHooks h;
    h.clock = [this] { return now; };
    return h;
  }
};

// A new run of the FakeSim experiment in `dir`: store created, initial state saved.
struct FakeRun {
  evosun::Experiment experiment = fake_experiment();
  evaltest::FakeSim sim;
  evosun::InlineEvaluator evaluator{sim, experiment.evaluation};
  evosun::TrialCombining combining() const { return evosun::trial_combining(experiment); }
};

inline void check_rows_equal(const std::vector<evosun::GenerationRow>& a, const std::vector<evosun::GenerationRow>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t g = 0; g < a.size(); ++g) {
    CHECK(a[g].index == b[g].index);
    CHECK(a[g].evaluations == b[g].evaluations);
    REQUIRE(a[g].populations.size() == b[g].populations.size());
    for (std::size_t p = 0; p < a[g].populations.size(); ++p) {
      const auto& x = a[g].populations[p];
      const auto& y = b[g].populations[p];
      INFO("generation " << a[g].index << " population " << x.name);
      CHECK(x.name == y.name);
      CHECK(x.size == y.size);
      CHECK(x.best == y.best);  // bit-identical, not approximately equal
      CHECK(x.best_system == y.best_system);
      CHECK(x.mean == y.mean);
      CHECK(x.mean_system == y.mean_system);
      CHECK(x.best_id == y.best_id);
      CHECK(x.best_hidden == y.best_hidden);
      CHECK(x.best_synapses == y.best_synapses);
      CHECK(x.next_size == y.next_size);
    }
  }
}

}  // namespace runtest
