// isee.farm server messages as a hinton worker receives them: every frame goes to
// apply_server_frame (what FarmWorker's loop calls on each received frame), then every task it
// queued is decoded as the worker does before evaluating (hinton::wire::decode: network, spec).
// Invariants: only a refusal (VERSION_MISMATCH or BAD_REQUEST) throws, and only as
// std::runtime_error; a bad task is a std::exception the worker turns into an ERROR result; no
// frame queues more than one task; the heartbeat settings stay usable
// (positive, and bounded so that heartbeat * liveness cannot overflow).
#include "fuzz/fuzz_support.hpp"
#include "hinton/wire/server_frame.hpp"

namespace fpb = isee::farm::v1;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = isee::fuzz::quiet();
  (void)quiet;
  hinton::wire::ServerView view;
  view.heartbeat = std::chrono::milliseconds(1000);
  view.liveness = 3;
  for (const auto& f : isee::fuzz::split_frames(data, size)) {
    const std::size_t before = view.queue.size();
    try {
      hinton::wire::apply_server_frame(f, view);
    } catch (const std::runtime_error&) {
      fpb::ServerMessage m;
      FUZZ_CHECK(m.ParseFromString(f) && m.has_error() &&
                     (m.error().code() == fpb::VERSION_MISMATCH || m.error().code() == fpb::BAD_REQUEST),
                 "only a refusal stops the worker");
      return 0;
    }
    FUZZ_CHECK(view.queue.size() <= before + 1, "one frame queues at most one task");
    FUZZ_CHECK(view.heartbeat.count() > 0 && view.liveness > 0, "liveness settings stay positive");
    FUZZ_CHECK(view.heartbeat.count() <= hinton::wire::kMaxHeartbeatMs && view.liveness <= hinton::wire::kMaxLiveness,
               "heartbeat * liveness cannot overflow");
  }
  for (const auto& task : view.queue) {
    try {
      const auto t = hinton::wire::decode(task);
      FUZZ_CHECK(t.task_id == task.task_id(), "the decoded task keeps its id");
    } catch (const std::exception&) {  // answered with an ERROR result by the worker
    }
  }
  return 0;
}
