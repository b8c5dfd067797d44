// Experiment files (docs/experiments.md) as evosun and isee read them: evosun::parse_experiment
// on arbitrary YAML text, without loading start networks (no file access from fuzz input).
// Invariant: it returns an experiment or throws isee::InputError naming the problem; any other
// exception (yaml-cpp's, std::out_of_range, ...) escapes as a crash.
#include "common/app.hpp"
#include "evosun/config/experiment.hpp"
#include "fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = isee::fuzz::quiet();
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto e = evosun::parse_experiment(text, "fuzz.yaml", "/nonexistent", false);
    FUZZ_CHECK(!e.robot.empty(), "an accepted experiment names its robot");
  } catch (const isee::InputError&) {}
  return 0;
}
