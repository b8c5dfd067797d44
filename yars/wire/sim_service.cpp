#include "yars/wire/sim_service.hpp"

#include <fmt/format.h>

#include <atomic>
#include <thread>

#include "common/version.hpp"
#include "yars/wire/codec.hpp"

namespace yars::wire {
namespace {

void set_error(pb::Error& e, pb::ErrorCode code, std::string text, std::uint64_t episode = 0, std::uint64_t step = 0) {
  e.set_code(code);
  e.set_text(std::move(text));
  e.set_episode_id(episode);
  e.set_step(step);
}

// All commands of one episode within one call, in arrival order.
struct Job {
  std::uint64_t episode_id = 0;
  void* session = nullptr;
  std::vector<std::pair<std::size_t, int>> commands;  // (request index, command index)
};

}  // namespace

SimService::SimService(std::shared_ptr<const RobotModel> model, unsigned threads, ServiceLimits limits, bool realtime)
    : model_(std::move(model)), robot_(describe(*model_)), pool_(threads), limits_(limits), realtime_(realtime) {}

std::size_t SimService::episode_count() const {
  std::size_t n = 0;
  for (const auto& [key, s] : sessions_) n += s.episodes.size();
  return n;
}

std::vector<std::string> SimService::handle(const std::vector<Incoming>& incoming) {
  std::vector<std::string> sessions;
  std::vector<pb::Request> requests(incoming.size());
  std::vector<bool> parsed(incoming.size());
  sessions.reserve(incoming.size());
  for (std::size_t i = 0; i < incoming.size(); ++i) {
    sessions.push_back(incoming[i].session);
    parsed[i] = incoming[i].refusal.empty() && requests[i].ParseFromString(incoming[i].payload);
  }
  // Unparsable requests get a MALFORMED reply and take no part in the batch.
  std::vector<std::string> good_sessions;
  std::vector<pb::Request> good;
  for (std::size_t i = 0; i < incoming.size(); ++i) {
    if (!parsed[i]) continue;
    good_sessions.push_back(sessions[i]);
    good.push_back(std::move(requests[i]));
  }
  auto replies = handle_parsed(good_sessions, good);
  std::vector<std::string> out(incoming.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < incoming.size(); ++i) {
    if (parsed[i]) {
      out[i] = replies[k++].SerializeAsString();
    } else {
      ++stats_.errors;
      pb::Reply r;
      set_error(*r.mutable_error(), pb::MALFORMED,
                !incoming[i].refusal.empty() ? incoming[i].refusal
                                             : fmt::format("request of {} bytes is not a parsable isee.sim.v1.Request",
                                                           incoming[i].payload.size()));
      out[i] = r.SerializeAsString();
    }
  }
  return out;
}

std::vector<pb::Reply> SimService::handle_parsed(const std::vector<std::string>& keys,
                                                 const std::vector<pb::Request>& requests) {
  const auto now = std::chrono::steady_clock::now();
  std::vector<pb::Reply> replies(requests.size());
  std::vector<Job> jobs;
  std::unordered_map<std::string, std::unordered_map<std::uint64_t, std::size_t>> job_index;

  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto& req = requests[i];
    auto& reply = replies[i];
    reply.set_request_id(req.request_id());
    ++stats_.requests;
    Session& session = sessions_[keys[i]];
    session.last_seen = now;

    if (req.has_hello()) {
      if (req.commands_size() > 0) {
        set_error(*reply.mutable_error(), pb::MALFORMED, "a Hello request must carry no commands");
        ++stats_.errors;
        continue;
      }
      if (auto err = check_hello(req.hello())) {
        set_error(*reply.mutable_error(), err->code, err->text);
        ++stats_.errors;
        continue;
      }
      session.greeted = true;
      auto* w = reply.mutable_welcome();
      w->set_protocol(kSimProtocol);
      w->set_major(kSimMajor);
      w->set_minor(kSimMinor);
      w->set_server(std::string("yars ") + isee::kVersion);
      *w->mutable_robot() = to_wire(robot_);
      w->set_max_episodes(limits_.max_episodes);
      w->set_max_commands(limits_.max_commands);
      continue;
    }
    if (!session.greeted) {
      set_error(*reply.mutable_error(), pb::NO_HELLO, "the first request of a connection must be a Hello");
      ++stats_.errors;
      continue;
    }
    if (static_cast<unsigned>(req.commands_size()) > limits_.max_commands) {
      set_error(*reply.mutable_error(), pb::TOO_MANY_COMMANDS,
                fmt::format("request has {} commands, the limit is {}", req.commands_size(), limits_.max_commands));
      ++stats_.errors;
      continue;
    }
    for (int j = 0; j < req.commands_size(); ++j) reply.add_results();
    for (int j = 0; j < req.commands_size(); ++j) {
      const auto& cmd = req.commands(j);
      std::uint64_t id = 0;
      switch (cmd.command_case()) {
        case pb::Command::kReset: id = cmd.reset().episode_id(); break;
        case pb::Command::kStep: id = cmd.step().episode_id(); break;
        case pb::Command::kClose: id = cmd.close().episode_id(); break;
        default:
          set_error(*reply.mutable_results(j)->mutable_error(), pb::MALFORMED, fmt::format("command #{} is empty", j));
          ++stats_.errors;
          continue;
      }
      if (cmd.has_reset() && !session.episodes.contains(id)) {
        if (session.episodes.size() >= limits_.max_episodes) {
          set_error(*reply.mutable_results(j)->mutable_error(), pb::TOO_MANY_EPISODES,
                    fmt::format("{} episodes are open on this connection, the limit is {}", session.episodes.size(),
                                limits_.max_episodes),
                    id);
          ++stats_.errors;
          continue;
        }
        session.episodes.emplace(id, Slot{});  // created in this thread; jobs only fill it
      }
      auto& per_session = job_index[keys[i]];
      auto [it, inserted] = per_session.try_emplace(id, jobs.size());
      if (inserted) jobs.push_back(Job{id, &session, {}});
      jobs[it->second].commands.emplace_back(i, j);
    }
  }

  std::vector<Slot*> slots(jobs.size(), nullptr);
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    auto& episodes = static_cast<Session*>(jobs[k].session)->episodes;
    auto it = episodes.find(jobs[k].episode_id);
    if (it != episodes.end()) slots[k] = &it->second;
  }

  std::atomic<std::uint64_t> steps{0};
  std::atomic<std::uint64_t> errors{0};
  pool_.parallel_for(jobs.size(), [&](std::size_t k) {
    Slot* slot = slots[k];
    const std::uint64_t id = jobs[k].episode_id;
    for (auto [i, j] : jobs[k].commands) {
      const auto& cmd = requests[i].commands(j);
      auto* result = replies[i].mutable_results(j);
      auto fail = [&](pb::ErrorCode code, std::string text, std::uint64_t step = 0) {
        set_error(*result->mutable_error(), code, std::move(text), id, step);
        ++errors;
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
          const auto due =
              slot->started +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(robot_.control_period_s * static_cast<double>(current.step + 1)));
          std::this_thread::sleep_until(due);
        }
        try {
          const Observation& next = slot->episode->step(
              std::span<const double>(st.motors().data(), static_cast<std::size_t>(st.motors_size())));
          to_wire(next, id, *result->mutable_observation());
          ++steps;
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
  });
  stats_.steps += steps.load();
  stats_.errors += errors.load();

  // Slots emptied by Close or by a failed Reset are removed.
  for (std::size_t k = 0; k < jobs.size(); ++k)
    if (slots[k] != nullptr && !slots[k]->episode)
      static_cast<Session*>(jobs[k].session)->episodes.erase(jobs[k].episode_id);
  return replies;
}

std::size_t SimService::reap_idle(std::chrono::steady_clock::time_point now) {
  std::size_t n = 0;
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    if (now - it->second.last_seen > limits_.idle_timeout) {
      it = sessions_.erase(it);
      ++n;
    } else {
      ++it;
    }
  }
  return n;
}

}  // namespace yars::wire
