#pragma once
// What a farm worker does with one frame from the evolution server, without the socket: the
// worker loop (farm_worker.cpp) applies every received frame here, and the fuzz target
// (fuzz/worker_frame_fuzz.cpp) feeds it arbitrary bytes.
#include <chrono>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hinton/wire/eval_codec.hpp"

namespace hinton::wire {

// The part of the worker's state that server messages change.
struct ServerView {
  std::deque<fpb::Task> queue;           // leased tasks not yet evaluated
  std::vector<std::uint64_t> cancelled;  // Cancel ids not in `queue`: the task may be running
  std::chrono::milliseconds heartbeat;   // the server's, once welcomed
  unsigned liveness;
  bool welcomed = false;
  // The server does not know this connection (Error NO_HELLO): it declared this worker dead while
  // the connection survived, e.g. across a network partition. The worker says Hello again.
  bool hello_needed = false;
};

// A Welcome's heartbeat and liveness are clamped to these (evosun accepts at most 60 s and 100).
inline constexpr std::uint32_t kMaxHeartbeatMs = 60000;
inline constexpr std::uint32_t kMaxLiveness = 100;

enum class FrameOutcome { Unparsable, Applied };

// The server refused this worker for good (VERSION_MISMATCH, BAD_REQUEST): retrying cannot help.
struct FarmRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Applies one frame. Throws FarmRefused when the server refuses this worker for good; everything
// else a server sends is applied or ignored.
FrameOutcome apply_server_frame(std::string_view frame, ServerView& view);

}  // namespace hinton::wire
