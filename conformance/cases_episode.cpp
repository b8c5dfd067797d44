// Cases of sim.md 3.3-4: the episode life cycle (Reset, Step, batches, retransmission, done, Close).
#include <algorithm>

#include <fmt/format.h>

#include "conformance/catalog.hpp"
#include "conformance/observation_check.hpp"
#include "conformance/requests.hpp"

namespace conformance {
namespace {

// Steps `id` from `from` to `to` with the motor pattern, checking every observation.
pb::Observation run_steps(Connection& c, CaseContext& ctx, std::uint64_t id, std::uint64_t from, std::uint64_t to) {
  pb::Observation obs;
  for (std::uint64_t k = from; k < to; ++k) {
    auto r = step_request(id, k, motor_pattern(ctx.motor_count(), k));
    obs = c.observation(r);
    check_observation(obs, id, k + 1, ctx.welcome().robot(), fmt::format("step {} -> {}", k, k + 1));
  }
  return obs;
}

void close_quietly(Connection& c, std::uint64_t id) {
  auto r = close_request(id);
  c.observation(r);
}

std::string reset(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  auto r = reset_request(id, 11);
  auto obs = c->observation(r);
  check_observation(obs, id, 0, ctx.welcome().robot(), "reset");
  require(!obs.done() && obs.status() == pb::RUNNING,
          "the step-0 observation has done = {}, status {}, expected "
          "RUNNING",
          obs.done(), pb::EpisodeStatus_Name(obs.status()));
  run_steps(*c, ctx, id, 0, 3);
  auto again = reset_request(id, 12);
  obs = c->observation(again);
  check_observation(obs, id, 0, ctx.welcome().robot(), "Reset of an open episode (a restart)");
  run_steps(*c, ctx, id, 0, 1);
  close_quietly(*c, id);
  return "Reset answers step 0 at t = 0 with the described sizes; a Reset of an open id restarts it";
}

std::string step(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  auto r = reset_request(id, 21);
  c->observation(r);
  const auto obs = run_steps(*c, ctx, id, 0, 10);
  require(!obs.done() && obs.status() == pb::RUNNING, "after 10 steps without a limit: done = {}, status {}",
          obs.done(), pb::EpisodeStatus_Name(obs.status()));
  // Out-of-range motor values are clamped, not refused (sim.md 3.3).
  std::vector<double> loud(ctx.motor_count(), 3.0);
  for (std::size_t i = 0; i < loud.size(); i += 2) loud[i] = -3.0;
  auto clamp = step_request(id, 10, loud);
  check_observation(c->observation(clamp), id, 11, ctx.welcome().robot(), "step with motors at +-3 (clamped)");
  close_quietly(*c, id);
  return "11 steps: counter +1 per Step, t = step * control_period_s, motors at +-3 clamped";
}

std::string batch(CaseContext& ctx) {
  auto c = ctx.greeted();
  const unsigned n = std::min({8u, ctx.welcome().max_episodes(), ctx.welcome().max_commands()});
  if (n < 2) throw CaseSkipped(fmt::format("the limits allow {} episode(s) per request", n));
  std::vector<std::uint64_t> ids;
  pb::Request resets;
  for (unsigned e = 0; e < n; ++e) {
    ids.push_back(ctx.fresh_episode_id());
    add_reset(resets, ids.back(), 100 + e);
  }
  auto results = c->results(resets);
  for (unsigned e = 0; e < n; ++e) {
    require(results[e].has_observation(), "batched Reset #{} answered with {}", e, describe(results[e]));
    check_observation(results[e].observation(), ids[e], 0, ctx.welcome().robot(), fmt::format("batched Reset #{}", e));
  }
  for (std::uint64_t k = 0; k < 5; ++k) {
    pb::Request tick;  // in reverse order of creation: the reply must follow the request, not the ids
    for (unsigned e = n; e-- > 0;) add_step(tick, ids[e], k, motor_pattern(ctx.motor_count(), k, e));
    results = c->results(tick);
    for (unsigned j = 0; j < n; ++j) {
      const auto id = ids[n - 1 - j];
      require(results[j].has_observation(), "batched Step #{} (episode {}) answered with {}", j, id,
              describe(results[j]));
      check_observation(results[j].observation(), id, k + 1, ctx.welcome().robot(),
                        fmt::format("result #{} of batched tick {}", j, k));
    }
  }
  std::string same_episode;
  if (ctx.welcome().max_commands() >= 2) {  // two Steps of one episode in one request run in order
    pb::Request two;
    add_step(two, ids[0], 5, motor_pattern(ctx.motor_count(), 5));
    add_step(two, ids[0], 6, motor_pattern(ctx.motor_count(), 6));
    results = c->results(two);
    for (int j = 0; j < 2; ++j) {
      require(results[j].has_observation(), "Step #{} of two for one episode answered with {}", j,
              describe(results[j]));
      check_observation(results[j].observation(), ids[0], 6 + j, ctx.welcome().robot(),
                        fmt::format("Step #{} of two for one episode in one request", j));
    }
    same_episode = ", two Steps of one episode in one request run in order";
  }
  if (ctx.welcome().max_commands() >= 3) {  // kinds mixed in one request
    pb::Request mixed;
    add_step(mixed, ids[1], 5, motor_pattern(ctx.motor_count(), 5));
    add_close(mixed, ids[1]);
    add_reset(mixed, ids[1], 7);
    results = c->results(mixed);
    require(results[0].has_observation() && results[0].observation().step() == 6,
            "Step in a Step+Close+Reset request answered with {}", describe(results[0]));
    require(results[1].has_observation() && results[1].observation().status() == pb::CLOSED,
            "Close in a Step+Close+Reset request answered with {}", describe(results[1]));
    require(results[2].has_observation() && results[2].observation().step() == 0,
            "Reset in a Step+Close+Reset request answered with {}", describe(results[2]));
  }
  pb::Request closes;
  for (auto id : ids) add_close(closes, id);
  c->results(closes);  // n <= max_commands
  return fmt::format("{} episodes reset and stepped 5 ticks in single requests, answered in request order{}", n,
                     same_episode);
}

std::string retransmission(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  auto r = reset_request(id, 31);
  c->observation(r);
  const auto second = run_steps(*c, ctx, id, 0, 2);  // counter is now 2
  for (int attempt = 0; attempt < 2; ++attempt) {
    // The same Step again, then with other motors: both answered with observation 2, nothing stepped.
    auto again = step_request(
        id, 1, attempt == 0 ? motor_pattern(ctx.motor_count(), 1) : std::vector<double>(ctx.motor_count(), 0.9));
    const auto repeat = c->observation(again);
    require(repeat.step() == 2, "a retransmitted Step 1 (counter 2) answered step {}, expected 2 again", repeat.step());
    require(same_observation(repeat, second), "the retransmitted answer differs from the first: {}",
            first_difference(repeat, second, ctx.welcome().robot()));
  }
  run_steps(*c, ctx, id, 2, 3);  // the counter did not move: Step 2 is accepted and answers 3
  close_quietly(*c, id);
  return "Step n-1 answered again bit for bit without stepping (twice); Step n then continues";
}

std::string done(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  auto r = reset_request(id, 41, 3);
  c->observation(r);
  for (std::uint64_t k = 0; k < 3; ++k) {
    auto s = step_request(id, k, std::vector<double>(ctx.motor_count(), 0.0));
    const auto obs = c->observation(s);
    check_observation(obs, id, k + 1, ctx.welcome().robot(), fmt::format("step {} of max_steps 3", k));
    if (k < 2)
      require(!obs.done() && obs.status() == pb::RUNNING, "step {} of max_steps 3: done = {}, status {}", k + 1,
              obs.done(), pb::EpisodeStatus_Name(obs.status()));
    else
      require(obs.done() && obs.status() == pb::STEP_LIMIT,
              "step 3 of max_steps 3: done = {}, status {}, expected done with STEP_LIMIT", obs.done(),
              pb::EpisodeStatus_Name(obs.status()));
  }
  auto past = step_request(id, 3, std::vector<double>(ctx.motor_count(), 0.0));
  const auto err = c->command_error(past);
  require(err.code() == pb::EPISODE_DONE, "Step on the done episode refused with {}, expected EPISODE_DONE",
          code_name(err.code()));
  require(err.episode_id() == id && err.step() == 3, "EPISODE_DONE names episode {} step {}, expected {} step 3",
          err.episode_id(), err.step(), id);
  close_quietly(*c, id);
  return "max_steps 3: RUNNING, RUNNING, done STEP_LIMIT; the next Step is EPISODE_DONE";
}

std::string close(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  auto r = reset_request(id, 51);
  c->observation(r);
  run_steps(*c, ctx, id, 0, 2);
  auto cl = close_request(id);
  const auto obs = c->observation(cl);
  require(obs.episode_id() == id && obs.status() == pb::CLOSED && obs.step() == 2,
          "Close answered episode {} step {} status {}, expected episode {} step 2 CLOSED", obs.episode_id(),
          obs.step(), pb::EpisodeStatus_Name(obs.status()), id);
  auto after = step_request(id, 2, std::vector<double>(ctx.motor_count(), 0.0));
  auto err = c->command_error(after);
  require(err.code() == pb::UNKNOWN_EPISODE, "Step after Close refused with {}, expected UNKNOWN_EPISODE",
          code_name(err.code()));
  err = c->command_error(cl);
  require(err.code() == pb::UNKNOWN_EPISODE, "a second Close refused with {}, expected UNKNOWN_EPISODE",
          code_name(err.code()));
  auto reopen = reset_request(id, 52);
  check_observation(c->observation(reopen), id, 0, ctx.welcome().robot(), "Reset of a closed id");
  close_quietly(*c, id);
  return "Close answers the last step with CLOSED; the id is then unknown, and can be reset again";
}

}  // namespace

std::vector<Case> episode_cases() {
  return {
      {"reset", Level::Required,
       "Reset -> step-0 observation (t = 0, described sizes, RUNNING); a second Reset restarts", reset},
      {"step", Level::Required, "10 Steps -> step +1 each, t = step * period; motors outside [-1, 1] are clamped",
       step},
      {"step.batch", Level::Required,
       "up to 8 episodes reset and stepped in single requests, answered in request order; mixed kinds", batch},
      {"step.retransmission", Level::Required, "Step n-1 is answered again, bit for bit, without stepping",
       retransmission},
      {"done.step_limit", Level::Required, "max_steps 3 -> done with STEP_LIMIT at step 3, then EPISODE_DONE", done},
      {"close", Level::Required, "Close -> last step with CLOSED; afterwards the id is UNKNOWN_EPISODE", close},
  };
}

}  // namespace conformance
