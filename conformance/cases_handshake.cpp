// Cases of sim.md 2 (transport) and 3.1-3.2 (Hello, Welcome, RobotDescription).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "conformance/catalog.hpp"
#include "conformance/description_check.hpp"
#include "conformance/requests.hpp"

namespace conformance {
namespace {

// A refused Hello must leave the connection usable for a corrected one (sim.md 3.1).
void expect_corrected_hello_accepted(Connection& c) {
  const auto reply = c.hello("isee.sim", 1, 0);
  require(reply.has_welcome() && !reply.has_error(),
          "after the refusal a corrected Hello isee.sim 1.0 on the same connection got no Welcome{}",
          reply.has_error() ? " but " + code_name(reply.error().code()) : "");
}

void expect_version_mismatch(const pb::Reply& reply, const char* sent) {
  require(reply.has_error(), "Hello {} got {} instead of a VERSION_MISMATCH Reply.error", sent,
          reply.has_welcome() ? "a Welcome" : "no error");
  require(reply.error().code() == pb::VERSION_MISMATCH, "Hello {} refused with {}, expected VERSION_MISMATCH", sent,
          code_name(reply.error().code()));
  require(!reply.has_welcome(), "a refused Hello also carries a Welcome");
}

std::string hello(CaseContext& ctx) {
  auto c = ctx.connect();
  const auto reply = c->hello("isee.sim", 1, 0);
  require(!reply.has_error(), "Hello isee.sim 1.0 refused: {} '{}'", code_name(reply.error().code()),
          reply.error().text());
  require(reply.has_welcome(), "Hello isee.sim 1.0 answered without a Welcome");
  const auto& w = reply.welcome();
  require(w.protocol() == "isee.sim", "Welcome.protocol = '{}', expected 'isee.sim'", w.protocol());
  require(w.major() == 1, "Welcome.major = {}, expected 1", w.major());
  require(w.has_robot(), "Welcome carries no RobotDescription");
  require(w.max_episodes() >= 1, "Welcome.max_episodes = {}, expected >= 1", w.max_episodes());
  require(w.max_commands() >= 1, "Welcome.max_commands = {}, expected >= 1", w.max_commands());
  require(reply.results_size() == 0, "the Hello reply carries {} results", reply.results_size());
  return fmt::format("Welcome isee.sim {}.{} from '{}', robot '{}', max_episodes {}, max_commands {}", w.major(),
                     w.minor(), w.server(), w.robot().robot(), w.max_episodes(), w.max_commands());
}

std::string any_minor(CaseContext& ctx) {
  for (unsigned minor : {0u, 1u, 999u, 4294967295u}) {
    auto c = ctx.connect();
    const auto reply = c->hello("isee.sim", 1, minor);
    require(reply.has_welcome() && !reply.has_error(), "Hello isee.sim 1.{} refused{}: every minor must be accepted",
            minor, reply.has_error() ? " with " + code_name(reply.error().code()) : "");
  }
  return "minors 0, 1, 999 and 4294967295 accepted";
}

std::string wrong_major(CaseContext& ctx) {
  auto c = ctx.connect();
  for (unsigned major : {7u, 0u}) {
    const auto reply = c->hello("isee.sim", major, 0);
    const auto sent = fmt::format("isee.sim {}.0", major);
    expect_version_mismatch(reply, sent.c_str());
    const std::string& text = reply.error().text();
    require(text.find(std::to_string(major)) != std::string::npos && text.find('1') != std::string::npos,
            "VERSION_MISMATCH text '{}' does not name both versions ({} sent, 1 spoken)", text, major);
  }
  expect_corrected_hello_accepted(*c);
  return "majors 7 and 0 refused with VERSION_MISMATCH naming both versions; corrected Hello accepted";
}

std::string wrong_protocol(CaseContext& ctx) {
  auto c = ctx.connect();
  const auto reply = c->hello("isee.farm", 1, 0);
  expect_version_mismatch(reply, "isee.farm 1.0");
  require(reply.error().text().find("isee.farm") != std::string::npos,
          "VERSION_MISMATCH text '{}' does not name the refused protocol 'isee.farm'", reply.error().text());
  expect_corrected_hello_accepted(*c);
  return "protocol 'isee.farm' refused with VERSION_MISMATCH naming it; corrected Hello accepted";
}

std::string no_hello(CaseContext& ctx) {
  auto c = ctx.connect();
  auto reset = reset_request(ctx.fresh_episode_id(), 1);
  const auto err = c->request_error(reset);
  require(err.code() == pb::NO_HELLO, "a Reset before any Hello refused with {}, expected NO_HELLO",
          code_name(err.code()));
  require(!err.text().empty(), "the NO_HELLO error has no text");
  c->greet();
  return "Reset before Hello refused with NO_HELLO; Hello afterwards accepted";
}

std::string hello_with_commands(CaseContext& ctx) {
  auto c = ctx.connect();
  pb::Request r;
  auto* h = r.mutable_hello();
  h->set_protocol("isee.sim");
  h->set_major(1);
  add_reset(r, ctx.fresh_episode_id(), 1);
  const auto err = c->request_error(r);
  require(err.code() == pb::MALFORMED, "a Hello carrying a Reset refused with {}, expected MALFORMED",
          code_name(err.code()));
  c->greet();
  return "Hello with a command refused with MALFORMED; a plain Hello afterwards accepted";
}

std::string req_client(CaseContext& ctx) {
  auto c = ctx.connect(SocketKind::Req);
  c->greet();  // a REQ socket only accepts a reply carrying its envelope
  const auto id = ctx.fresh_episode_id();
  auto reset = reset_request(id, 1);
  const auto obs = c->observation(reset);
  require(obs.episode_id() == id && obs.step() == 0, "REQ client's Reset answered with episode {} step {}",
          obs.episode_id(), obs.step());
  auto close = close_request(id);
  c->observation(close);
  return "a REQ client was answered with its envelope (Hello, Reset, Close)";
}

std::string describe_robot(CaseContext& ctx) {
  auto c = ctx.greeted();
  const auto& robot = ctx.welcome().robot();
  const auto problems = description_problems(robot);
  require(problems.empty(), "{}", fmt::join(problems, "; "));
  return fmt::format("robot '{}': {} sensors, {} motors, {} observables, control period {} s", robot.robot(),
                     robot.sensors_size(), robot.motors_size(), robot.observables_size(), robot.control_period_s());
}

}  // namespace

std::vector<Case> handshake_cases() {
  return {
      {"hello", Level::Required, "Hello isee.sim 1.0 is answered with a Welcome (protocol, major 1, robot, limits)",
       hello},
      {"hello.any_minor", Level::Required, "Hello with minors 0, 1, 999, 2^32-1 is accepted", any_minor},
      {"hello.wrong_major", Level::Required,
       "Hello with major 7 and 0 -> VERSION_MISMATCH naming both versions; a corrected Hello then works", wrong_major},
      {"hello.wrong_protocol", Level::Required,
       "Hello 'isee.farm' -> VERSION_MISMATCH naming it; a corrected Hello then works", wrong_protocol},
      {"hello.required_first", Level::Required, "a Reset before the Hello -> NO_HELLO; the Hello then works", no_hello},
      {"hello.with_commands", Level::Required, "a Hello carrying commands -> MALFORMED", hello_with_commands},
      {"hello.req_client", Level::Required, "a REQ socket is answered with the REQ envelope", req_client},
      {"describe", Level::Required,
       "the Welcome's robot: unique named channels, ranges, units, control period > 0, motor joint ranges",
       describe_robot},
  };
}

}  // namespace conformance
