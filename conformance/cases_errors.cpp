// Cases of sim.md 6: every error reply for bad input, and serving on after errors.
#include <limits>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "conformance/catalog.hpp"
#include "conformance/observation_check.hpp"
#include "conformance/requests.hpp"

namespace conformance {
namespace {

// Resetting more episodes than this, or sending more commands than this in one request, is not
// cheap enough for a conformance run: the limit case is skipped above it.
constexpr unsigned kMaxEpisodesToExceed = 64;
constexpr unsigned kMaxCommandsToExceed = 100000;

// Every per-command error names its code, a text, the episode and (for a Step) the step (sim.md 6).
void expect_error(const pb::Error& err, pb::ErrorCode code, std::uint64_t id, const std::string& what,
                  std::optional<std::uint64_t> step = std::nullopt) {
  require(err.code() == code, "{} refused with {} '{}', expected {}", what, code_name(err.code()), err.text(),
          code_name(code));
  require(!err.text().empty(), "the {} error for {} has no text", code_name(code), what);
  require(err.episode_id() == id, "the {} error for {} names episode {}, expected {}", code_name(code), what,
          err.episode_id(), id);
  if (step)
    require(err.step() == *step, "the {} error for {} names step {}, expected {}", code_name(code), what, err.step(),
            *step);
}

// The episode was left unchanged by a refused Step: Step `step` is accepted and answers step + 1.
void expect_unchanged(Connection& c, CaseContext& ctx, std::uint64_t id, std::uint64_t step, const char* after) {
  auto r = step_request(id, step, std::vector<double>(ctx.motor_count(), 0.0));
  check_observation(c.observation(r), id, step + 1, ctx.welcome().robot(),
                    fmt::format("the Step {} following {}", step, after));
}

void expect_closed(Connection& c, CaseContext& ctx, std::uint64_t id, const std::string& after) {
  auto r = step_request(id, 0, std::vector<double>(ctx.motor_count(), 0.0));
  const auto err = c.command_error(r);
  require(err.code() == pb::UNKNOWN_EPISODE,
          "after {} a Step on the id got {}, expected UNKNOWN_EPISODE (a refused "
          "Reset leaves the id closed)",
          after, code_name(err.code()));
}

std::uint64_t open_episode(Connection& c, CaseContext& ctx) {
  const auto id = ctx.fresh_episode_id();
  auto r = reset_request(id, 61);
  c.observation(r);
  return id;
}

std::string garbage(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto reply = c->exchange_frames({std::string("\xff\xfe not protobuf", 16)});
  require(reply.has_error() && reply.error().code() == pb::MALFORMED,
          "an unparsable frame got {}, expected a MALFORMED Reply.error",
          reply.has_error() ? code_name(reply.error().code()) : std::string("no error"));
  c->greet();
  return "an unparsable payload is refused with MALFORMED; the connection stays usable";
}

std::string frame_layout(CaseContext& ctx) {
  auto c = ctx.greeted();
  // Every frame is a valid Request, so a simulator that picks any one of them answers it instead.
  auto r = reset_request(ctx.fresh_episode_id(), 1);
  r.set_request_id(77);
  const std::string valid = r.SerializeAsString();
  for (const auto& frames : {std::vector<std::string>{valid, valid, valid}, std::vector<std::string>{valid, valid}}) {
    const auto reply = c->exchange_frames(frames);
    require(reply.has_error() && reply.error().code() == pb::MALFORMED,
            "a message of {} payload frames (each a valid Request) got {}, expected a MALFORMED Reply.error",
            frames.size(),
            reply.has_error() ? code_name(reply.error().code()) : fmt::format("{} result(s)", reply.results_size()));
  }
  expect_closed(*c, ctx, r.commands(0).reset().episode_id(), "the refused multi-frame Reset");
  return "messages of 3 and 2 payload frames (each a valid Reset) are refused with MALFORMED, nothing executed";
}

std::string empty_command(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  pb::Request r;
  r.add_commands();  // no oneof member set
  add_reset(r, id, 62);
  const auto results = c->results(r);
  require(results[0].has_error() && results[0].error().code() == pb::MALFORMED,
          "an empty Command got {}, expected MALFORMED", describe(results[0]));
  require(results[1].has_observation(), "a Reset after an empty Command in the same request got {}",
          describe(results[1]));
  auto cl = close_request(id);
  c->observation(cl);
  return "an empty Command is MALFORMED; the next command of the request still runs";
}

std::string unknown_episode(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = ctx.fresh_episode_id();
  auto s = step_request(id, 0, std::vector<double>(ctx.motor_count(), 0.0));
  expect_error(c->command_error(s), pb::UNKNOWN_EPISODE, id, "a Step on a never-reset id", 0);
  auto cl = close_request(id);
  expect_error(c->command_error(cl), pb::UNKNOWN_EPISODE, id, "a Close on a never-reset id");
  return "Step and Close on a never-reset id are UNKNOWN_EPISODE naming the id";
}

std::string bad_motor_count(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = open_episode(*c, ctx);
  const std::size_t n = ctx.motor_count();
  require(n > 0, "the robot describes no motors");
  std::vector<std::size_t> counts{0, n + 1};
  if (n > 1) counts.insert(counts.begin() + 1, n - 1);
  for (std::size_t count : counts) {
    auto s = step_request(id, 0, std::vector<double>(count, 0.0));
    expect_error(c->command_error(s), pb::BAD_MOTOR_COUNT, id, fmt::format("a Step with {} of {} motors", count, n), 0);
  }
  expect_unchanged(*c, ctx, id, 0, "BAD_MOTOR_COUNT");
  auto cl = close_request(id);
  c->observation(cl);
  return fmt::format("Steps with {} motor values (of {}) are BAD_MOTOR_COUNT; the episode is unchanged",
                     fmt::join(counts, ", "), n);
}

std::string non_finite(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = open_episode(*c, ctx);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    std::vector<double> motors(ctx.motor_count(), 0.0);
    motors.back() = bad;
    auto s = step_request(id, 0, motors);
    expect_error(c->command_error(s), pb::NON_FINITE, id, fmt::format("a Step with a motor value {}", bad), 0);
  }
  expect_unchanged(*c, ctx, id, 0, "NON_FINITE");
  auto cl = close_request(id);
  c->observation(cl);
  const auto fresh = ctx.fresh_episode_id();
  auto r = reset_request(fresh, 63);
  r.mutable_commands(0)->mutable_reset()->set_sensor_noise(std::numeric_limits<double>::quiet_NaN());
  const auto err = c->command_error(r);
  expect_error(err, pb::NON_FINITE, fresh, "a Reset with sensor_noise NaN");
  require(err.text().find("sensor_noise") != std::string::npos, "the NON_FINITE text '{}' does not name sensor_noise",
          err.text());
  expect_closed(*c, ctx, fresh, "the refused Reset");
  return "NaN, +inf, -inf motor values and a NaN sensor_noise are NON_FINITE; the episode is unchanged";
}

std::string step_mismatch(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto id = open_episode(*c, ctx);
  const std::vector<double> zeros(ctx.motor_count(), 0.0);
  auto ahead = step_request(id, 5, zeros);
  expect_error(c->command_error(ahead), pb::STEP_MISMATCH, id, "Step 5 on a step-0 episode", 5);
  for (std::uint64_t k = 0; k < 3; ++k) expect_unchanged(*c, ctx, id, k, "a STEP_MISMATCH");
  for (std::uint64_t bad : {std::uint64_t{1}, std::uint64_t{4}}) {  // n-2 and n+1 at counter 3
    auto s = step_request(id, bad, zeros);
    expect_error(c->command_error(s), pb::STEP_MISMATCH, id, fmt::format("Step {} at counter 3", bad), bad);
  }
  expect_unchanged(*c, ctx, id, 3, "STEP_MISMATCH");
  auto cl = close_request(id);
  c->observation(cl);
  return "Steps 5 (at 0), 1 and 4 (at 3) are STEP_MISMATCH naming the step; the counter is unchanged";
}

std::string bad_parameter(CaseContext& ctx) {
  auto c = ctx.greeted();
  struct Bad {
    const char* field;
    void (*apply)(pb::Reset&);
  };
  const Bad cases[] = {
      {"substeps", [](pb::Reset& r) { r.set_substeps(0); }},
      {"body_mass", [](pb::Reset& r) { r.mutable_randomization()->set_body_mass(-0.5); }},
      {"sensor_noise", [](pb::Reset& r) { r.set_sensor_noise(-1.0); }},
  };
  for (const auto& bad : cases) {
    const auto id = ctx.fresh_episode_id();
    pb::Request r;
    bad.apply(add_reset(r, id, 64));
    const auto err = c->command_error(r);
    expect_error(err, pb::BAD_PARAMETER, id, fmt::format("a Reset with an out-of-range {}", bad.field));
    require(err.text().find(bad.field) != std::string::npos, "the BAD_PARAMETER text '{}' does not name {}", err.text(),
            bad.field);
    expect_closed(*c, ctx, id, fmt::format("the Reset with a bad {}", bad.field));
  }
  // Since 1.3 the settings travel as one message, Reset.settings, which a simulator uses instead of
  // the flat fields of 1.0-1.2 whenever it is present.
  const bool message = ctx.welcome().minor() >= 3;
  if (message) {
    const auto id = ctx.fresh_episode_id();
    pb::Request r;
    auto& reset = add_reset(r, id, 64);
    reset.set_substeps(2);                      // valid, but not what a 1.3 simulator reads
    reset.mutable_settings()->set_substeps(0);  // out of range
    const auto err = c->command_error(r);
    expect_error(err, pb::BAD_PARAMETER, id, "a Reset whose settings message has substeps 0 (1.3)");
    require(err.text().find("substeps") != std::string::npos, "the BAD_PARAMETER text '{}' does not name substeps",
            err.text());
    expect_closed(*c, ctx, id, "the Reset with a bad settings.substeps");
  }
  const auto open = open_episode(*c, ctx);  // a refused restart closes an open id too
  pb::Request r;
  add_reset(r, open, 65).set_substeps(0);
  expect_error(c->command_error(r), pb::BAD_PARAMETER, open, "a restart with substeps 0");
  expect_closed(*c, ctx, open, "the refused restart of an open episode");
  return std::string("substeps 0, randomization.body_mass -0.5, sensor_noise -1") +
         (message ? " (flat, and substeps 0 in the 1.3 settings message)" : "") +
         " are BAD_PARAMETER naming the field; the id stays closed";
}

std::string too_many_episodes(CaseContext& ctx) {
  auto c = ctx.greeted();
  const unsigned limit = ctx.welcome().max_episodes();
  const unsigned per_request = ctx.welcome().max_commands();
  if (limit > kMaxEpisodesToExceed)
    throw CaseSkipped(
        fmt::format("max_episodes {} is above {}, too many to open cheaply", limit, kMaxEpisodesToExceed));
  std::vector<std::uint64_t> ids;
  while (ids.size() < limit) {
    pb::Request r;
    for (unsigned j = 0; j < per_request && ids.size() < limit; ++j) {
      ids.push_back(ctx.fresh_episode_id());
      add_reset(r, ids.back(), 66);
    }
    for (const auto& result : c->results(r))
      require(result.has_observation(), "opening {} episodes (the limit): a Reset got {}", limit, describe(result));
  }
  const auto extra = ctx.fresh_episode_id();
  auto over = reset_request(extra, 67);
  expect_error(c->command_error(over), pb::TOO_MANY_EPISODES, extra,
               fmt::format("Reset #{} (limit {})", limit + 1, limit));
  auto restart = reset_request(ids.front(), 68);  // an open id restarts, it does not count twice
  c->observation(restart);
  auto cl = close_request(ids.front());
  c->observation(cl);
  c->observation(over);  // a slot is free again
  ids.front() = extra;
  for (auto id : ids) {
    auto r = close_request(id);
    c->observation(r);
  }
  return fmt::format("Reset #{} beyond max_episodes {} is TOO_MANY_EPISODES; after a Close it succeeds", limit + 1,
                     limit);
}

std::string too_many_commands(CaseContext& ctx) {
  auto c = ctx.greeted();
  const unsigned limit = ctx.welcome().max_commands();
  if (limit > kMaxCommandsToExceed)
    throw CaseSkipped(
        fmt::format("max_commands {} is above {}, too many to send cheaply", limit, kMaxCommandsToExceed));
  pb::Request r;
  const auto base = ctx.fresh_episode_id();
  for (unsigned j = 0; j <= limit; ++j) add_close(r, base);  // Close of an unknown id: cheap to answer
  const auto err = c->request_error(r);
  require(err.code() == pb::TOO_MANY_COMMANDS, "{} commands (limit {}) refused with {}, expected TOO_MANY_COMMANDS",
          limit + 1, limit, code_name(err.code()));
  r.mutable_commands()->RemoveLast();
  for (const auto& result : c->results(r))
    require(result.has_error() && result.error().code() == pb::UNKNOWN_EPISODE,
            "in a request of exactly max_commands {} Closes of an unknown id, one got {}", limit, describe(result));
  return fmt::format("{} commands are TOO_MANY_COMMANDS; exactly {} are answered", limit + 1, limit);
}

std::string keeps_serving(CaseContext& ctx) {
  auto bystander = ctx.greeted();
  const auto id = open_episode(*bystander, ctx);
  expect_unchanged(*bystander, ctx, id, 0, "the Reset");
  {
    auto rude = ctx.greeted();
    (void)rude->exchange_frames({std::string("\x08\x96\x01\x12", 4)});  // a truncated field
    (void)rude->exchange_frames({"p", "q", "r", "s"});
    auto s = step_request(id, 1, std::vector<double>(ctx.motor_count(), std::numeric_limits<double>::infinity()));
    (void)rude->exchange(s);  // the bystander's id is unknown here
    auto stranger = ctx.connect();
    (void)stranger->hello("isee.sim", 9, 9);
    (void)stranger->exchange(s);  // NO_HELLO
  }
  expect_unchanged(*bystander, ctx, id, 1, "errors on other connections");
  auto newcomer = ctx.greeted();
  const auto other = open_episode(*newcomer, ctx);
  expect_unchanged(*newcomer, ctx, other, 0, "errors on other connections");
  for (auto [conn, episode] : {std::pair{bystander.get(), id}, std::pair{newcomer.get(), other}}) {
    auto cl = close_request(episode);
    conn->observation(cl);
  }
  return "after garbage, bad layouts, bad Steps and refused Hellos elsewhere, other connections keep stepping";
}

}  // namespace

std::vector<Case> error_cases() {
  return {
      {"error.malformed_payload", Level::Required, "an unparsable payload -> MALFORMED Reply.error", garbage},
      {"error.malformed_frames", Level::Required, "3 or 2 payload frames from a DEALER -> MALFORMED Reply.error",
       frame_layout},
      {"error.empty_command", Level::Required, "a Command with nothing set -> per-command MALFORMED", empty_command},
      {"error.unknown_episode", Level::Required, "Step/Close of a never-reset id -> UNKNOWN_EPISODE", unknown_episode},
      {"error.bad_motor_count", Level::Required, "Step with 0, n-1, n+1 motors -> BAD_MOTOR_COUNT, episode unchanged",
       bad_motor_count},
      {"error.non_finite", Level::Required,
       "NaN/inf motor -> NON_FINITE, episode unchanged; NaN sensor_noise -> NON_FINITE", non_finite},
      {"error.step_mismatch", Level::Required, "Step neither n nor n-1 -> STEP_MISMATCH, counter unchanged",
       step_mismatch},
      {"error.bad_parameter", Level::Required,
       "Reset with substeps 0, negative randomization or noise -> BAD_PARAMETER naming it, id closed", bad_parameter},
      {"error.too_many_episodes", Level::Required, "one Reset beyond max_episodes -> TOO_MANY_EPISODES (if <= 64)",
       too_many_episodes},
      {"error.too_many_commands", Level::Required,
       "max_commands + 1 commands -> TOO_MANY_COMMANDS Reply.error (if <= 100000)", too_many_commands},
      {"error.keeps_serving", Level::Required, "bad input on one connection does not disturb another", keeps_serving},
  };
}

}  // namespace conformance
