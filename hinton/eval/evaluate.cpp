#include "hinton/eval/evaluate.hpp"

#include <cmath>

#include "hinton/eval/episode_batch.hpp"

namespace hinton {

std::vector<FitnessTerm> default_terms() { return {FitnessTerm{TermKind::SignedSquareSum, "x", 1.0, "", 0.0}}; }

std::string_view eval_status_name(EvalStatus status) {
  switch (status) {
    case EvalStatus::Ok: return "ok";
    case EvalStatus::Fell: return "fell";
    case EvalStatus::Aborted: return "aborted";
    case EvalStatus::Error: return "error";
  }
  return "?";
}

std::vector<std::string> validation_errors(const EvalSpec& s) {
  std::vector<std::string> e;
  if (s.steps == 0) e.push_back("steps must be at least 1");
  if (s.warmup_steps >= s.steps && s.steps > 0)
    e.push_back("warmup_steps (" + std::to_string(s.warmup_steps) + ") must be below steps (" +
                std::to_string(s.steps) + ")");
  if (s.trial_seeds.empty()) e.push_back("trial_seeds must hold at least one seed");
  if (s.net_updates_per_tick < 1 || s.net_updates_per_tick > 100)
    e.push_back("net_updates_per_tick must be in [1, 100]");
  for (std::size_t i = 0; i < s.terms.size(); ++i) {
    if (!std::isfinite(s.terms[i].weight)) e.push_back("terms[" + std::to_string(i) + "].weight is not finite");
    if (s.terms[i].channel.empty()) e.push_back("terms[" + std::to_string(i) + "].channel is empty");
    if (!std::isfinite(s.terms[i].distance) || s.terms[i].distance < 0)
      e.push_back("terms[" + std::to_string(i) + "].distance must be finite and >= 0");
    if (!std::isfinite(s.terms[i].free_hz) || s.terms[i].free_hz < 0)
      e.push_back("terms[" + std::to_string(i) + "].free_hz must be finite and >= 0");
    else if (s.terms[i].free_hz != 0 && s.terms[i].kind != TermKind::DirectionChanges)
      e.push_back("terms[" + std::to_string(i) + "].free_hz applies to direction_changes only");
  }
  for (const auto& p : isee::settings_problems(s.sim)) e.push_back(p.message);
  return e;
}

std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks, SimPort& port, const EvaluateOptions& options) {
  using namespace detail;
  const double t0 = options.clock ? options.clock() : 0.0;
  EpisodeBatch batch(tasks, port, options);
  prepare_tasks(batch);
  bool cancelled = false;
  // Several batches in flight where the port has a wire to hide; a trace keeps lockstep, so that
  // its rows come tick by tick.
  const bool overlapped = port.overlaps() && !options.trace && options.in_flight > 1;
  if (overlapped) cancelled = run_overlapped(batch, options.in_flight);
  while (!overlapped && (take_feed(batch), !batch.pending.empty() || !batch.active.empty())) {
    if (options.cancelled && options.cancelled()) {
      cancelled = true;
      break;
    }
    start_episodes(batch);
    retire_ended(batch);
    if (!batch.active.empty()) step_episodes(batch);
  }
  if (cancelled) abort_running(batch);
  return combine_trials(batch, options.clock ? options.clock() - t0 : 0.0);
}

}  // namespace hinton
