#include "hinton/wire/server_frame.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

namespace hinton::wire {

FrameOutcome apply_server_frame(std::string_view frame, ServerView& view) {
  fpb::ServerMessage m;
  if (!m.ParseFromArray(frame.data(), static_cast<int>(frame.size()))) {
    spdlog::warn("unparsable message from the server ({} bytes) ignored", frame.size());
    return FrameOutcome::Unparsable;
  }
  switch (m.body_case()) {
    case fpb::ServerMessage::kWelcome:
      view.welcomed = true;
      view.hello_needed = false;
      // Clamped to what evosun can be configured with, so heartbeat * liveness cannot overflow.
      if (m.welcome().heartbeat_ms() > 0)
        view.heartbeat =
            std::chrono::milliseconds(std::min<std::uint32_t>(m.welcome().heartbeat_ms(), kMaxHeartbeatMs));
      if (m.welcome().liveness() > 0) view.liveness = std::min<std::uint32_t>(m.welcome().liveness(), kMaxLiveness);
      spdlog::info("joined run {} (heartbeat {} ms)", m.welcome().run_id(), view.heartbeat.count());
      break;
    case fpb::ServerMessage::kTask: view.queue.push_back(m.task()); break;
    case fpb::ServerMessage::kCancel:
      for (auto id : m.cancel().task_ids())
        if (std::erase_if(view.queue, [&](const fpb::Task& t) { return t.task_id() == id; }) == 0)
          view.cancelled.push_back(id);
      break;
    case fpb::ServerMessage::kError:
      if (m.error().code() == fpb::VERSION_MISMATCH || m.error().code() == fpb::BAD_REQUEST)
        throw FarmRefused("the server refused this worker: " + m.error().text());
      if (m.error().code() == fpb::NO_HELLO) {
        view.hello_needed = true;
        view.welcomed = false;
      }
      spdlog::warn("server error: {}", m.error().text());
      break;
    default: break;  // heartbeat
  }
  return FrameOutcome::Applied;
}

}  // namespace hinton::wire
