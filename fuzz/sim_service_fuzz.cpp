// isee.sim requests as `yars serve` receives them: every frame is one request of a connection,
// handed to SimService::handle (the function the server loop calls on a received batch), then all
// frames once more as a single batch of two connections. Invariants: one reply per request, and
// every reply parses as an isee.sim.v1.Reply (an error reply for what is wrong).
#include <memory>

#include "fuzz/fuzz_support.hpp"
#include "yars/load/robot_loader.hpp"
#include "yars/wire/sim_service.hpp"

namespace {

std::shared_ptr<const yars::RobotModel> model() {
  static const auto m = yars::load_robot("aibo");
  return m;
}

void check_replies(const std::vector<yars::wire::SimService::Incoming>& in, const std::vector<std::string>& out) {
  FUZZ_CHECK(out.size() == in.size(), "one reply per request");
  for (std::size_t i = 0; i < out.size(); ++i) {
    isee::sim::v1::Reply r;
    FUZZ_CHECK(r.ParseFromString(out[i]), "every reply parses");
    if (r.has_error() || r.has_welcome()) continue;
    // Otherwise the request was accepted: one result per command, each an observation or an error.
    isee::sim::v1::Request q;
    FUZZ_CHECK(q.ParseFromString(in[i].payload), "an unparsable request got an error reply");
    FUZZ_CHECK(r.results_size() == q.commands_size(), "one result per command");
    for (const auto& res : r.results())
      FUZZ_CHECK(res.result_case() != isee::sim::v1::Result::RESULT_NOT_SET, "every result says something");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = isee::fuzz::quiet();
  (void)quiet;
  const auto frames = isee::fuzz::split_frames(data, size);
  if (frames.size() > 64) return 0;  // each request may step the physics: keep an input cheap
  // A fresh service per input: a failure reproduces from its input alone.
  yars::wire::SimService service(model(), 1, yars::wire::ServiceLimits{64, 256, std::chrono::seconds(600)});
  std::vector<yars::wire::SimService::Incoming> batch;
  for (const auto& f : frames) {
    std::vector<yars::wire::SimService::Incoming> one{{"a", f, ""}};
    check_replies(one, service.handle(one));
    batch.push_back({batch.size() % 2 ? "b" : "c", f, ""});
  }
  check_replies(batch, service.handle(batch));
  return 0;
}
