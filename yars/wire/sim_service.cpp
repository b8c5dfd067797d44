#include "yars/wire/sim_service.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "yars/wire/codec.hpp"
#include "yars/wire/sim_error.hpp"

namespace yars::wire {

SimService::SimService(std::shared_ptr<const RobotModel> model, unsigned threads, ServiceLimits limits, bool realtime)
    : model_(std::move(model)), robot_(describe(*model_)), pool_(threads), limits_(limits), realtime_(realtime) {}

std::size_t SimService::episode_count() const {
  std::size_t n = 0;
  for (const auto& [key, s] : sessions_) n += s.episodes.size();
  return n;
}

std::vector<std::string> SimService::handle(const std::vector<Incoming>& incoming) {
  std::vector<std::string> out(incoming.size());
  handle_each(incoming, [&](std::size_t i, const std::string& reply) { out[i] = reply; });
  return out;
}

void SimService::handle_each(const std::vector<Incoming>& incoming, const Answer& answer) {
  std::vector<pb::Request> requests(incoming.size());
  std::vector<bool> parsed(incoming.size());
  for (std::size_t i = 0; i < incoming.size(); ++i)
    parsed[i] = incoming[i].refusal.empty() && requests[i].ParseFromString(incoming[i].payload);
  std::vector<std::string> sessions;
  std::vector<pb::Request> group;
  std::vector<std::size_t> where;  // the group's indices into `incoming`
  std::size_t commands = 0;
  auto run_group = [&] {
    if (group.empty()) return;
    const auto replies = handle_parsed(sessions, group);
    for (std::size_t k = 0; k < replies.size(); ++k) answer(where[k], replies[k].SerializeAsString());
    sessions.clear();
    group.clear();
    where.clear();
    commands = 0;
  };
  for (std::size_t i = 0; i < incoming.size(); ++i) {
    if (!parsed[i]) {  // a MALFORMED reply; it takes no part in a group
      ++stats_.errors;
      pb::Reply r;
      set_error(*r.mutable_error(), pb::MALFORMED,
                !incoming[i].refusal.empty() ? incoming[i].refusal
                                             : fmt::format("request of {} bytes is not a parsable isee.sim.v1.Request",
                                                           incoming[i].payload.size()));
      answer(i, r.SerializeAsString());
      continue;
    }
    // One request per connection in a group: a client's requests in flight are answered one
    // by one, so that its first reply does not wait for its second request's physics.
    if (std::find(sessions.begin(), sessions.end(), incoming[i].session) != sessions.end()) run_group();
    sessions.push_back(incoming[i].session);
    commands += static_cast<std::size_t>(std::max(1, requests[i].commands_size()));
    group.push_back(std::move(requests[i]));
    where.push_back(i);
    if (commands >= threads()) run_group();
  }
  run_group();
}

std::vector<pb::Reply> SimService::handle_parsed(const std::vector<std::string>& keys,
                                                 const std::vector<pb::Request>& requests) {
  std::vector<pb::Reply> replies(requests.size());
  const std::vector<Job> jobs = admit(keys, requests, replies);
  Tally tally;
  pool_.parallel_for(jobs.size(), [&](std::size_t k) { execute(jobs[k], requests, replies, tally); });
  stats_.steps += tally.steps.load();
  stats_.errors += tally.errors.load();
  // Slots emptied by Close or by a failed Reset are removed.
  for (const Job& job : jobs)
    if (job.slot != nullptr && !job.slot->episode) job.session->episodes.erase(job.episode_id);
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
