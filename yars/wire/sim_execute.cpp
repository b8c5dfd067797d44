// SimService, stage 2: the commands of one episode, in order, on a pool thread.
#include <fmt/format.h>

#include <thread>

#include "yars/wire/codec.hpp"
#include "yars/wire/sim_error.hpp"
#include "yars/wire/sim_service.hpp"

namespace yars::wire {

void SimService::execute(const Job& job, const std::vector<pb::Request>& requests, std::vector<pb::Reply>& replies,
                         Tally& tally) const {
  Slot* slot = job.slot;
  const std::uint64_t id = job.episode_id;
  for (auto [i, j] : job.commands) {
    const auto& cmd = requests[i].commands(j);
    auto* result = replies[i].mutable_results(j);
    auto fail = [&](pb::ErrorCode code, std::string text, std::uint64_t step = 0) {
      set_error(*result->mutable_error(), code, std::move(text), id, step);
      ++tally.errors;
    };
    if (cmd.has_reset()) {
      EpisodeSpec spec;
      if (auto err = from_wire(cmd.reset(), spec)) {
        if (slot != nullptr) slot->episode.reset();
        fail(err->code, err->text);
        continue;
      }
      try {
        slot->episode = std::make_unique<Episode>(model_, spec);
        slot->started = std::chrono::steady_clock::now();
        to_wire(slot->episode->observation(), id, *result->mutable_observation());
      } catch (const std::exception& e) {
        slot->episode.reset();
        fail(pb::BAD_PARAMETER, fmt::format("reset of episode {} failed: {}", id, e.what()));
      }
    } else if (cmd.has_step()) {
      const auto& st = cmd.step();
      if (slot == nullptr || !slot->episode) {
        fail(pb::UNKNOWN_EPISODE, fmt::format("episode {} is not open on this connection", id), st.step());
        continue;
      }
      if (auto err = check_motors(st, robot_)) {
        fail(err->code, err->text, st.step());
        continue;
      }
      const Observation& current = slot->episode->observation();
      if (st.step() + 1 == current.step) {  // a retransmitted step: answer it again, step nothing
        to_wire(current, id, *result->mutable_observation());
        continue;
      }
      if (st.step() != current.step) {
        fail(pb::STEP_MISMATCH,
             fmt::format("step {} for episode {} whose current step is {}", st.step(), id, current.step), st.step());
        continue;
      }
      if (current.done) {
        fail(pb::EPISODE_DONE, fmt::format("episode {} is done at step {}", id, current.step), st.step());
        continue;
      }
      if (realtime_) {
        const auto due = slot->started +
                         std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(
                             robot_.control_period_s * static_cast<double>(current.step + 1)));
        std::this_thread::sleep_until(due);
      }
      try {
        const Observation& next = slot->episode->step(
            std::span<const double>(st.motors().data(), static_cast<std::size_t>(st.motors_size())));
        to_wire(next, id, *result->mutable_observation());
        ++tally.steps;
      } catch (const std::exception& e) {
        slot->episode.reset();
        fail(pb::INTERNAL, fmt::format("episode {} failed at step {} and was dropped: {}", id, st.step(), e.what()),
             st.step());
      }
    } else {  // close
      if (slot == nullptr || !slot->episode) {
        fail(pb::UNKNOWN_EPISODE, fmt::format("episode {} is not open on this connection", id));
        continue;
      }
      const Observation& last = slot->episode->observation();
      auto* obs = result->mutable_observation();
      obs->set_episode_id(id);
      obs->set_step(last.step);
      obs->set_t(last.t);
      obs->set_done(true);
      obs->set_status(pb::CLOSED);
      slot->episode.reset();
    }
  }
}

}  // namespace yars::wire
