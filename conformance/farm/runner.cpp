#include "conformance/farm/runner.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "common/app.hpp"

namespace farmconf {
namespace {

using Clock = std::chrono::steady_clock;

template <typename C>
std::vector<C> select_from(const std::vector<C>& all, const std::vector<std::string>& names) {
  if (names.empty()) return all;
  for (const auto& name : names)
    if (std::none_of(all.begin(), all.end(), [&](const C& c) { return c.name == name; }))
      throw isee::InputError(fmt::format("unknown case '{}' (--list shows the cases)", name));
  std::vector<C> chosen;
  for (const auto& c : all)
    if (std::find(names.begin(), names.end(), c.name) != names.end()) chosen.push_back(c);
  return chosen;
}

template <typename C>
std::string list(const std::vector<C>& cases) {
  std::string out;
  for (const auto& c : cases)
    out += fmt::format("{} {}: {}\n", c.name, conformance::level_name(c.level), c.description);
  return out;
}

// Runs `body` as the case `c`, turning its outcome into a CaseResult.
template <typename C, typename Body>
CaseResult run_one(const C& c, Body&& body) {
  CaseResult result{c.name, c.level, Outcome::Pass, {}, 0.0};
  const auto start = Clock::now();
  try {
    result.reason = body();
  } catch (const CaseSkipped& e) {
    result.outcome = Outcome::Skip;
    result.reason = e.what();
  } catch (const std::exception& e) {  // CaseFailure, or zmq/protobuf trouble while talking to the peer
    result.outcome = Outcome::Fail;
    result.reason = e.what();
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  spdlog::debug("{} {} ({:.3f} s)", conformance::outcome_name(result.outcome), c.name, result.seconds);
  return result;
}

bool still_serving(const ServerOptions& options, zmq::context_t& zmq, std::string& why) {
  try {
    ServerContext ctx(options, zmq, "probe");
    auto probe = ctx.link();
    probe->greet();
    probe->goodbye("farm-conformance probe");
    return true;
  } catch (const std::exception& e) {
    why = e.what();
    return false;
  }
}

}  // namespace

std::vector<ServerCase> select_cases(const std::vector<ServerCase>& all, const std::vector<std::string>& names) {
  return select_from(all, names);
}
std::vector<WorkerCase> select_cases(const std::vector<WorkerCase>& all, const std::vector<std::string>& names) {
  return select_from(all, names);
}
std::string format_list(const std::vector<ServerCase>& cases) { return list(cases); }
std::string format_list(const std::vector<WorkerCase>& cases) { return list(cases); }

std::vector<CaseResult> run_cases(const std::vector<ServerCase>& cases, const ServerOptions& options) {
  zmq::context_t zmq(1);
  std::vector<CaseResult> results;
  std::string gone_after;
  for (const auto& c : cases) {
    if (!gone_after.empty()) {
      results.push_back({c.name, c.level, Outcome::Fail,
                         fmt::format("not run: the server stopped welcoming workers after case {}", gone_after), 0.0});
      continue;
    }
    results.push_back(run_one(c, [&] {
      ServerContext ctx(options, zmq, c.name);
      return c.run(ctx);
    }));
    std::string why;
    if (!still_serving(options, zmq, why)) {
      auto& r = results.back();
      r.outcome = Outcome::Fail;
      r.reason = fmt::format("{}{}the server no longer welcomes a new worker: {}", r.reason,
                             r.reason.empty() ? "" : "; ", why);
      gone_after = c.name;
    }
  }
  return results;
}

std::vector<CaseResult> run_cases(const std::vector<WorkerCase>& cases, const WorkerOptions& options) {
  zmq::context_t zmq(1);
  std::vector<CaseResult> results;
  for (const auto& c : cases) {
    std::optional<int> crashed;  // the wait status of a worker that died of a signal during the case
    results.push_back(run_one(c, [&] {
      WorkerContext ctx(options, zmq);
      std::string reason;
      try {
        reason = c.run(ctx);
      } catch (...) {
        if (auto s = ctx.child().wait_exit(Ms(0)); s && WIFSIGNALED(*s) && WTERMSIG(*s) != SIGTERM) crashed = s;
        throw;
      }
      if (auto s = ctx.child().wait_exit(Ms(0)); s && WIFSIGNALED(*s) && WTERMSIG(*s) != SIGTERM) crashed = s;
      return reason;
    }));
    if (crashed) {
      auto& r = results.back();
      r.outcome = Outcome::Fail;
      r.reason = fmt::format("{}{}the worker crashed: it {}", r.reason, r.reason.empty() ? "" : "; ",
                             ChildProcess::describe_status(*crashed));
    }
  }
  return results;
}

}  // namespace farmconf
