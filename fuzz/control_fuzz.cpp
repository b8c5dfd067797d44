// isee.control requests as evosun's operator endpoint receives them: the bytes go to
// RunControl::answer (what poll() sends back for a received frame) of a real session and farm.
// Invariants: every input gets a parsable ControlReply with a text; ok only for a parsable
// isee.control 1 request with a known command; STATUS carries the status JSON.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "evosun/wire/run_control.hpp"
#include "fuzz/fuzz_support.hpp"
#include "proto/farm.pb.h"
#include "tests/farm/farm_fixture.hpp"

namespace fs = std::filesystem;
namespace fpb = isee::farm::v1;

namespace {

struct Daemon {
  fs::path dir = fs::temp_directory_path() / ("isee-control-fuzz-" + std::to_string(::getpid()));
  evosun::Session session;
  evosun::FarmEvaluator farm;
  std::atomic<int> interrupts{0};
  evosun::RunControl control;

  static evosun::Session start(const fs::path& dir) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "exp.yaml")
        << "robot: point\nseed: 4\nevaluation: {steps: 30, trials: 1}\n"
           "populations:\n  - name: point\n    empty: {inputs: [x.sense], outputs: [v.cmd]}\n";
    evosun::NewRunArgs args;
    args.config = (dir / "exp.yaml").string();
    args.run_dir = (dir / "run").string();
    return evosun::start_session(args);
  }
  static evosun::FarmOptions farm_options() {
    auto o = farmtest::fast_options();
    o.bind = "inproc://fuzz-farm";
    return o;
  }

  Daemon()
      : session(start(dir)),
        farm(farm_options(), farmtest::point_spec()),
        control("inproc://fuzz-control", session, farm, interrupts) {}
  ~Daemon() { fs::remove_all(dir); }
};

Daemon& daemon() {
  static Daemon d;  // one run for the whole campaign: answers only read or flip flags
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = isee::fuzz::quiet();
  (void)quiet;
  auto& d = daemon();
  const std::string bytes = d.control.answer(std::string_view(reinterpret_cast<const char*>(data), size));
  fpb::ControlReply reply;
  FUZZ_CHECK(reply.ParseFromString(bytes), "every reply parses");
  FUZZ_CHECK(!reply.text().empty(), "every reply explains itself");
  fpb::ControlRequest req;
  const bool valid = req.ParseFromArray(data, static_cast<int>(size)) && req.protocol() == evosun::kControlProtocol &&
                     req.major() == 1 && fpb::ControlRequest::Command_IsValid(req.command()) && req.command() != 0;
  FUZZ_CHECK(reply.ok() == valid, "ok exactly for a valid request");
  if (valid && req.command() == fpb::ControlRequest::STATUS)
    FUZZ_CHECK(reply.status_json().starts_with("{\"run_id\": "), "STATUS carries the status JSON");
  d.farm.set_paused(false);
  d.interrupts.store(0);
  return 0;
}
