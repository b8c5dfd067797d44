// Cases of sim.md 2, 3.3 and 5 that the farm relies on beyond the MUSTs: determinism, independent
// concurrent episodes, episodes owned by their connection, pipelined requests.
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "conformance/catalog.hpp"
#include "conformance/observation_check.hpp"
#include "conformance/requests.hpp"

namespace conformance {
namespace {

constexpr std::uint64_t kTicks = 20;

using Trace = std::vector<pb::Observation>;

// Resets a fresh episode with `seed` and steps it kTicks times with `motors(tick)`; closes it.
template <typename Motors>
Trace run_alone(Connection& c, CaseContext& ctx, std::uint64_t seed, Motors motors) {
  const auto id = ctx.fresh_episode_id();
  Trace trace;
  auto r = reset_request(id, seed);
  trace.push_back(c.observation(r));
  for (std::uint64_t k = 0; k < kTicks; ++k) {
    auto s = step_request(id, k, motors(k));
    trace.push_back(c.observation(s));
    check_observation(trace.back(), id, k + 1, ctx.welcome().robot(), fmt::format("step {}", k));
  }
  auto cl = close_request(id);
  c.observation(cl);
  return trace;
}

void require_same(const Trace& a, const Trace& b, const pb::RobotDescription& robot, const char* what) {
  for (std::size_t k = 0; k < a.size(); ++k)
    require(same_observation(a[k], b[k]), "{}: {}", what, first_difference(a[k], b[k], robot));
}

std::string determinism(CaseContext& ctx) {
  auto first = ctx.greeted();
  const auto n = ctx.motor_count();
  auto pattern = [n](std::uint64_t k) { return motor_pattern(n, k); };
  const Trace a = run_alone(*first, ctx, 77, pattern);
  auto second = ctx.greeted();
  const Trace b = run_alone(*second, ctx, 77, pattern);
  require_same(a, b, ctx.welcome().robot(), "two episodes with seed 77 and the same motors differ");
  return fmt::format("two episodes (seed 77, {} ticks, two connections) are bit-identical", kTicks);
}

std::string clamp_equivalent(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto n = ctx.motor_count();
  auto loud = [n](std::uint64_t k) {
    auto m = motor_pattern(n, k);
    for (auto& v : m) v *= 4.0;  // up to +-2
    return m;
  };
  auto clamped = [&](std::uint64_t k) {
    auto m = loud(k);
    for (auto& v : m) v = std::clamp(v, -1.0, 1.0);
    return m;
  };
  const Trace a = run_alone(*c, ctx, 78, loud);
  const Trace b = run_alone(*c, ctx, 78, clamped);
  require_same(a, b, ctx.welcome().robot(), "motors up to +-2 and the same motors clamped to [-1, 1] differ");
  return "motor values up to +-2 act exactly like the values clamped to [-1, 1]";
}

std::string concurrency(CaseContext& ctx) {
  auto c = ctx.greeted();
  if (ctx.welcome().max_commands() < 2 || ctx.welcome().max_episodes() < 2)
    throw CaseSkipped("the limits allow no two episodes in one request");
  const auto n = ctx.motor_count();
  const Trace reference = run_alone(*c, ctx, 81, [n](std::uint64_t k) { return motor_pattern(n, k); });
  // The same episode again, now sharing every request with another episode that is restarted midway.
  const auto a = ctx.fresh_episode_id();
  const auto b = ctx.fresh_episode_id();
  pb::Request resets;
  add_reset(resets, b, 82);
  add_reset(resets, a, 81);
  auto results = c->results(resets);
  require(results[1].has_observation(), "episode A's Reset beside episode B got {}", describe(results[1]));
  Trace shared{results[1].observation()};
  std::uint64_t b_step = 0;
  for (std::uint64_t k = 0; k < kTicks; ++k) {
    pb::Request tick;
    if (k == 7) {
      add_reset(tick, b, 83);
      b_step = 0;
    } else {
      add_step(tick, b, b_step++, motor_pattern(n, k, 1.5));
    }
    add_step(tick, a, k, motor_pattern(n, k));
    results = c->results(tick);
    require(results[1].has_observation(), "episode A's Step {} beside episode B got {}", k, describe(results[1]));
    shared.push_back(results[1].observation());
  }
  require_same(reference, shared, ctx.welcome().robot(), "episode A alone and A beside B differ");
  for (auto id : {a, b}) {
    auto cl = close_request(id);
    c->observation(cl);
  }
  return fmt::format(
      "an episode stepped beside another (in the same requests, restarted midway) equals it alone "
      "over {} ticks",
      kTicks);
}

std::string ownership(CaseContext& ctx) {
  auto owner = ctx.greeted();
  auto other = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  const std::vector<double> zeros(ctx.motor_count(), 0.0);
  auto r = reset_request(id, 91);
  owner->observation(r);
  auto s0 = step_request(id, 0, zeros);
  owner->observation(s0);
  auto s1 = step_request(id, 1, zeros);
  auto err = other->command_error(s1);
  require(err.code() == pb::UNKNOWN_EPISODE,
          "another connection's Step on the episode got {}, expected "
          "UNKNOWN_EPISODE",
          code_name(err.code()));
  auto cl = close_request(id);
  err = other->command_error(cl);
  require(err.code() == pb::UNKNOWN_EPISODE,
          "another connection's Close of the episode got {}, expected "
          "UNKNOWN_EPISODE",
          code_name(err.code()));
  auto r2 = reset_request(id, 92);
  check_observation(other->observation(r2), id, 0, ctx.welcome().robot(), "the same id reset on another connection");
  check_observation(owner->observation(s1), id, 2, ctx.welcome().robot(),
                    "the owner's Step 1 after another connection used the id");
  owner->observation(cl);
  other->observation(cl);
  return "an episode id is invisible to other connections, which may use the same id independently";
}

std::string pipelining(CaseContext& ctx) {
  auto c = ctx.greeted();
  const unsigned k = std::min(3u, ctx.welcome().max_episodes());
  std::vector<std::uint64_t> ids;
  for (unsigned e = 0; e < k; ++e) {
    ids.push_back(ctx.fresh_episode_id());
    auto r = reset_request(ids.back(), 93 + e);
    c->observation(r);
  }
  std::map<std::uint64_t, std::uint64_t> episode_of_request;
  for (auto id : ids) {
    auto s = step_request(id, 0, std::vector<double>(ctx.motor_count(), 0.0));
    episode_of_request[c->send(s)] = id;
  }
  for (unsigned e = 0; e < k; ++e) {
    const auto reply = c->receive();
    const auto it = episode_of_request.find(reply.request_id());
    require(it != episode_of_request.end(), "a pipelined reply carries request_id {}, which is not in flight",
            reply.request_id());
    require(reply.results_size() == 1 && reply.results(0).has_observation(),
            "pipelined request {} answered with {} results", reply.request_id(), reply.results_size());
    check_observation(reply.results(0).observation(), it->second, 1, ctx.welcome().robot(),
                      fmt::format("pipelined request {}", reply.request_id()));
    episode_of_request.erase(it);
  }
  for (auto id : ids) {
    auto cl = close_request(id);
    c->observation(cl);
  }
  return fmt::format("{} requests in flight on one DEALER, each answered once with its request_id", k);
}

}  // namespace

std::vector<Case> property_cases() {
  return {
      {"determinism.seed", Level::Recommended, "two episodes, same seed and motors -> bit-identical observations",
       determinism},
      {"determinism.clamp", Level::Recommended, "motors beyond [-1, 1] act exactly like their clamped values",
       clamp_equivalent},
      {"concurrency.independent", Level::Recommended,
       "an episode's observations are the same alone and beside another episode", concurrency},
      {"connection.ownership", Level::Recommended, "episodes belong to their connection", ownership},
      {"connection.pipelining", Level::Recommended, "several requests in flight on a DEALER, matched by request_id",
       pipelining},
  };
}

std::vector<Case> all_cases() {
  std::vector<Case> all;
  for (auto group : {handshake_cases(), episode_cases(), error_cases(), property_cases()})
    all.insert(all.end(), group.begin(), group.end());
  return all;
}

}  // namespace conformance
