#pragma once
// The operator's endpoint of a running evosun (isee status / isee ctl): a REP socket answering
// isee.control requests. STATUS reports the live state; PAUSE/RESUME stop and restart handing out
// tasks; RELOAD re-reads the experiment file and applies its parameters, fitness and environment
// from the next generation on (recorded in the run database, and in the run's experiment text so
// a resume continues with them); STOP ends the run at its last checkpoint. SIGHUP asks for a reload.
#include <atomic>
#include <memory>
#include <string>
#include <string_view>

#include "common/curve_keys.hpp"
#include "evosun/run/session.hpp"
#include "evosun/wire/farm_evaluator.hpp"

namespace evosun {

inline constexpr const char* kControlProtocol = "isee.control";

class RunControl {
 public:
  // With `security` enabled the endpoint takes only CURVE clients in its allowlist (operators).
  RunControl(const std::string& bind, Session& session, FarmEvaluator& farm, std::atomic<int>& interrupts,
             const isee::curve::ServerSecurity& security = {});
  ~RunControl();

  const std::string& endpoint() const;

  void poll();  // answers waiting requests, never blocks
  // One request frame -> the serialised ControlReply that poll() sends back (every input gets a
  // reply; fuzz/control_fuzz.cpp feeds it arbitrary bytes).
  std::string answer(std::string_view request);
  void at_boundary();  // applies a pending reload; holds while paused
  void on_generation(const RunProgress& progress);
  void request_reload() { reload_requested_.store(true); }

  // The live state as JSON (also the STATUS reply).
  std::string status_json() const;
  // Re-reads the experiment file now; returns what changed (throws isee::InputError on a bad file).
  std::string reload();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> reload_requested_{false};
};

}  // namespace evosun
