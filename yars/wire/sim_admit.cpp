// SimService, stage 1: what of a call's requests can run, grouped by episode.
#include <fmt/format.h>

#include "common/version.hpp"
#include "yars/wire/codec.hpp"
#include "yars/wire/sim_error.hpp"
#include "yars/wire/sim_service.hpp"

namespace yars::wire {

void SimService::welcome(pb::Reply& reply) const {
  auto* w = reply.mutable_welcome();
  w->set_protocol(kSimProtocol);
  w->set_major(kSimMajor);
  w->set_minor(kSimMinor);
  w->set_server(std::string("yars ") + isee::kVersion);
  *w->mutable_robot() = to_wire(robot_);
  w->set_max_episodes(limits_.max_episodes);
  w->set_max_commands(limits_.max_commands);
}

std::vector<SimService::Job> SimService::admit(const std::vector<std::string>& keys,
                                               const std::vector<pb::Request>& requests,
                                               std::vector<pb::Reply>& replies) {
  const auto now = std::chrono::steady_clock::now();
  std::vector<Job> jobs;
  std::unordered_map<std::string, std::unordered_map<std::uint64_t, std::size_t>> job_index;
  auto refuse = [&](pb::Error& error, pb::ErrorCode code, std::string text, std::uint64_t episode = 0) {
    set_error(error, code, std::move(text), episode);
    ++stats_.errors;
  };

  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto& req = requests[i];
    auto& reply = replies[i];
    reply.set_request_id(req.request_id());
    ++stats_.requests;
    Session& session = sessions_[keys[i]];
    session.last_seen = now;

    if (req.has_hello()) {
      if (req.commands_size() > 0) {
        refuse(*reply.mutable_error(), pb::MALFORMED, "a Hello request must carry no commands");
      } else if (auto err = check_hello(req.hello())) {
        refuse(*reply.mutable_error(), err->code, err->text);
      } else {
        session.greeted = true;
        welcome(reply);
      }
      continue;
    }
    if (!session.greeted) {
      refuse(*reply.mutable_error(), pb::NO_HELLO, "the first request of a connection must be a Hello");
      continue;
    }
    if (static_cast<unsigned>(req.commands_size()) > limits_.max_commands) {
      refuse(*reply.mutable_error(), pb::TOO_MANY_COMMANDS,
             fmt::format("request has {} commands, the limit is {}", req.commands_size(), limits_.max_commands));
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
          refuse(*reply.mutable_results(j)->mutable_error(), pb::MALFORMED, fmt::format("command #{} is empty", j));
          continue;
      }
      if (cmd.has_reset() && !session.episodes.contains(id)) {
        if (session.episodes.size() >= limits_.max_episodes) {
          refuse(*reply.mutable_results(j)->mutable_error(), pb::TOO_MANY_EPISODES,
                 fmt::format("{} episodes are open on this connection, the limit is {}", session.episodes.size(),
                             limits_.max_episodes),
                 id);
          continue;
        }
        session.episodes.emplace(id, Slot{});  // created in this thread; jobs only fill it
      }
      auto& per_session = job_index[keys[i]];
      auto [it, inserted] = per_session.try_emplace(id, jobs.size());
      if (inserted) jobs.push_back(Job{id, &session, nullptr, {}});
      jobs[it->second].commands.emplace_back(i, j);
    }
  }
  for (Job& job : jobs) {
    auto it = job.session->episodes.find(job.episode_id);
    if (it != job.session->episodes.end()) job.slot = &it->second;
  }
  return jobs;
}

}  // namespace yars::wire
