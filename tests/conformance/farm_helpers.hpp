#pragma once
// Helpers of the farm-conformance tests: the executable, a temporary directory, line counting and
// the tiny experiment the evolution server under test runs.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace farmtest {

namespace fs = std::filesystem;

inline std::string farm_exe() { return std::string(ISEE_BIN_DIR) + "/farm-conformance"; }

// The experiment the server under test runs: one small population on the Aibo, short episodes,
// and a budget no suite run reaches (farm-conformance.md, "the server under test").
inline const char* kTinyExperiment = R"(robot: aibo
seed: 3
budget: {generations: 100000}
evaluation: {steps: 50, trials: 1}
populations:
  - name: leg
    empty: {inputs: [rf1.angle], outputs: [rf1.cmd]}
    params: {target_size: 6, cost_neuron: 0, cost_synapse: 0}
)";

inline std::size_t count_prefix(const std::string& text, const std::string& prefix) {
  std::size_t n = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    if (text.compare(pos, prefix.size(), prefix) == 0) ++n;
    const auto end = text.find('\n', pos);
    pos = end == std::string::npos ? text.size() : end + 1;
  }
  return n;
}

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/farm-conformance-test-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace farmtest
