#include "conformance/runner.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/app.hpp"
#include "common/json_text.hpp"

namespace conformance {
namespace {

// Episode ids of a run start here, far from the small ids clients usually pick, and never repeat.
constexpr std::uint64_t kFirstEpisodeId = 1'000'001;

CaseResult run_one(const Case& c, const RunOptions& options, zmq::context_t& zmq, std::uint64_t& next_id) {
  CaseResult result{c.name, c.level, Outcome::Pass, {}, 0.0};
  const auto start = std::chrono::steady_clock::now();
  try {
    CaseContext ctx(options, zmq, next_id);
    result.reason = c.run(ctx);
  } catch (const CaseSkipped& e) {
    result.outcome = Outcome::Skip;
    result.reason = e.what();
  } catch (const std::exception& e) {  // CaseFailure, or zmq/protobuf trouble while talking to the simulator
    result.outcome = Outcome::Fail;
    result.reason = e.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

// A fresh connection's Hello gets some parsable Reply: the simulator is still serving.
bool still_serving(const RunOptions& options, zmq::context_t& zmq, std::string& why) {
  try {
    Connection probe(zmq, options.endpoint, options.timeout);
    (void)probe.hello("isee.sim", 1, 0);
    return true;
  } catch (const std::exception& e) {
    why = e.what();
    return false;
  }
}

std::size_t count(const std::vector<CaseResult>& results, Outcome outcome) {
  return static_cast<std::size_t>(
      std::count_if(results.begin(), results.end(), [&](const CaseResult& r) { return r.outcome == outcome; }));
}

}  // namespace

std::vector<Case> select_cases(const std::vector<Case>& all, const std::vector<std::string>& names) {
  if (names.empty()) return all;
  std::vector<Case> chosen;
  for (const auto& c : all)
    if (std::find(names.begin(), names.end(), c.name) != names.end()) chosen.push_back(c);
  for (const auto& name : names)
    if (std::none_of(all.begin(), all.end(), [&](const Case& c) { return c.name == name; }))
      throw isee::InputError(fmt::format("unknown case '{}' (--list shows the cases)", name));
  return chosen;
}

std::vector<CaseResult> run_cases(const std::vector<Case>& cases, const RunOptions& options) {
  zmq::context_t zmq(1);
  std::uint64_t next_id = kFirstEpisodeId;
  std::vector<CaseResult> results;
  std::string gone_after;  // the case after which the simulator stopped answering
  for (const auto& c : cases) {
    if (!gone_after.empty()) {
      results.push_back({c.name, c.level, Outcome::Fail,
                         fmt::format("not run: the simulator stopped answering after case {}", gone_after), 0.0});
      continue;
    }
    spdlog::debug("case {}", c.name);
    results.push_back(run_one(c, options, zmq, next_id));
    std::string why;
    if (!still_serving(options, zmq, why)) {
      auto& r = results.back();
      r.outcome = Outcome::Fail;
      r.reason =
          fmt::format("{}{}the simulator no longer answers a Hello: {}", r.reason, r.reason.empty() ? "" : "; ", why);
      gone_after = c.name;
    }
    spdlog::debug("{} {} ({:.3f} s)", outcome_name(results.back().outcome), c.name, results.back().seconds);
  }
  return results;
}

std::string format_summary(const std::vector<CaseResult>& results) {
  std::string s = fmt::format("{} passed, {} failed", count(results, Outcome::Pass), count(results, Outcome::Fail));
  if (const auto skipped = count(results, Outcome::Skip); skipped > 0) s += fmt::format(", {} skipped", skipped);
  return s;
}

std::string format_text(const std::vector<CaseResult>& results) {
  std::string out;
  for (const auto& r : results)
    out += fmt::format("{} {} {}: {}\n", outcome_name(r.outcome), level_name(r.level), r.name, r.reason);
  return out + format_summary(results) + "\n";
}

std::string format_json(const std::string& endpoint, const std::vector<CaseResult>& results) {
  const auto required_failed = std::count_if(results.begin(), results.end(), [](const CaseResult& r) {
    return r.outcome == Outcome::Fail && r.level == Level::Required;
  });
  std::string out = fmt::format(
      "{{\"endpoint\": {}, \"passed\": {}, \"failed\": {}, \"skipped\": {}, "
      "\"required_failed\": {}, \"cases\": [",
      isee::json_string(endpoint), count(results, Outcome::Pass), count(results, Outcome::Fail),
      count(results, Outcome::Skip), required_failed);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    out +=
        fmt::format("{}\n  {{\"name\": {}, \"level\": \"{}\", \"outcome\": \"{}\", \"reason\": {}, \"seconds\": {}}}",
                    i == 0 ? "" : ",", isee::json_string(r.name), level_name(r.level), outcome_name(r.outcome),
                    isee::json_string(r.reason), isee::json_number(r.seconds));
  }
  return out + "\n]}\n";
}

std::string format_list(const std::vector<Case>& cases) {
  std::string out;
  for (const auto& c : cases) out += fmt::format("{} {}: {}\n", c.name, level_name(c.level), c.description);
  return out;
}

int exit_status(const std::vector<CaseResult>& results) {
  const bool required_failed = std::any_of(results.begin(), results.end(), [](const CaseResult& r) {
    return r.outcome == Outcome::Fail && r.level == Level::Required;
  });
  return required_failed ? isee::kExitFailure : isee::kExitOk;
}

}  // namespace conformance
