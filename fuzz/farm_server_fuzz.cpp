// isee.farm worker messages as evosun's farm server receives them, through
// FarmEvaluator::handle_offline: the socket loop's own handling of a received message (frame
// layout check, parse, hello/heartbeat/result/goodbye, the task ledger) and the dealing of tasks
// that follows, with replies captured instead of sent. The ledger holds a real generation.
//
// Input: frames (fuzz_support.hpp). A frame's first byte picks the connection (4 routing ids) and
// the frame layout (bit 7: two payload frames, bit 6: none); the rest is the payload.
// Invariants: every reply is a parsable ServerMessage; a bad layout or unparsable payload gets a
// MALFORMED error; tasks handed out are tasks of the generation; no task counts twice.
#include <set>

#include "evosun/core/evolution.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "fuzz/fuzz_support.hpp"
#include "proto/farm.pb.h"
#include "tests/farm/farm_fixture.hpp"

namespace fpb = isee::farm::v1;

namespace {

const std::vector<evosun::EvalTask>& generation() {
  static const auto tasks = [] {
    evosun::Evolution evo(farmtest::point_config(), 77);
    auto t = evo.tasks();
    t.resize(std::min<std::size_t>(t.size(), 6));  // enough to lease, finish and duplicate
    return t;
  }();
  return tasks;
}

bool has_error(const std::vector<std::pair<std::string, std::string>>& replies, const std::string& routing,
               fpb::ErrorCode code) {
  for (const auto& [to, bytes] : replies) {
    fpb::ServerMessage m;
    if (to == routing && m.ParseFromString(bytes) && m.has_error() && m.error().code() == code) return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = isee::fuzz::quiet();
  (void)quiet;
  const auto frames = isee::fuzz::split_frames(data, size);
  if (frames.size() > 256) return 0;
  auto options = farmtest::fast_options();
  options.bind = "inproc://fuzz-farm";  // its own context: nothing leaves the process
  evosun::FarmEvaluator farm(options, farmtest::point_spec());
  const auto& tasks = generation();
  farm.load_offline(tasks);
  std::set<std::uint64_t> ids;
  for (const auto& t : tasks) ids.insert(t.id);

  for (const auto& f : frames) {
    const std::uint8_t head = f.empty() ? 0 : static_cast<std::uint8_t>(f[0]);
    const std::string routing = "r" + std::to_string(head & 3);
    const std::string payload = f.empty() ? std::string() : f.substr(1);
    std::vector<std::string> message;
    if (head & 0x80)
      message = {payload.substr(0, payload.size() / 2), payload.substr(payload.size() / 2)};
    else if (!(head & 0x40))
      message = {payload};
    std::vector<std::pair<std::string, std::string>> replies;
    try {
      replies = farm.handle_offline(routing, message);
    } catch (const std::runtime_error& e) {
      // The one deliberate stop: a task that came back ERROR max_attempts times ends the run.
      FUZZ_CHECK(std::string(e.what()).find("failed") != std::string::npos, "only a failing task stops the run",
                 e.what());
      return 0;
    }
    for (const auto& [to, bytes] : replies) {
      fpb::ServerMessage m;
      FUZZ_CHECK(m.ParseFromString(bytes), "every reply parses");
      if (m.has_task()) FUZZ_CHECK(ids.count(m.task().task_id()) == 1, "only tasks of the generation are dealt");
    }
    fpb::WorkerMessage parsed;
    if (message.size() != 1 || !parsed.ParseFromString(message[0]))
      FUZZ_CHECK(has_error(replies, routing, fpb::MALFORMED), "a bad message gets MALFORMED");
    FUZZ_CHECK(farm.done_offline() <= tasks.size(), "no task finishes twice");
    FUZZ_CHECK(farm.counters().results == farm.done_offline(), "every accepted result finishes one task");
    for (const auto& w : farm.workers())
      FUZZ_CHECK(w.leased <= tasks.size(), "a worker holds only tasks of the generation");
  }
  return 0;
}
