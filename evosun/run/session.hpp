#pragma once
// A run session: a new run created from an experiment file, or a stopped run resumed from its
// directory, driven with some evaluator until its budget or a stop. Shared by `isee run --inline`
// (InlineEvaluator) and the evosun daemon (FarmEvaluator).
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "evosun/run/run_loop.hpp"

namespace evosun {

struct NewRunArgs {
  std::string config;  // experiment file
  std::string run_dir;
  std::optional<std::uint64_t> seed, generations;
  std::optional<unsigned> workers;
  std::string command_line;
};

struct Session {
  std::string dir;
  RunStore store;
  Experiment experiment;
  std::unique_ptr<Evolution> evolution;
  bool finished = false;  // the budget was already reached (resume of a finished run)
};

// Creates DIR/run.db, records the experiment text, seed, budgets and worker count, and the
// generation-0 checkpoint. Throws isee::InputError for a bad experiment or an existing run.
Session start_session(const NewRunArgs& args);

// Opens DIR and continues from its checkpoint; `generations` replaces the recorded budget. The
// resume is recorded in the run's config changes.
Session resume_session(const std::string& dir, std::optional<std::uint64_t> generations);

// What resume_session would continue, read without changing the run: the launcher looks before it
// starts `evosun --resume`, which then records the resume itself (once).
struct ResumePreview {
  std::string robot;
  unsigned workers = 1;
  std::uint64_t generation = 0;
  bool finished = false;  // with `generations` as the budget, if given
};
ResumePreview preview_resume(const std::string& dir, std::optional<std::uint64_t> generations);

// Extra hooks of a session, e.g. an operator control endpoint.
struct SessionHooks {
  std::function<void()> poll;                             // often: during evaluation and between generations
  std::function<void()> at_boundary;                      // before each generation starts
  std::function<void(const RunProgress&)> on_generation;  // after each generation is saved
};

// Runs generations until the budget or until `interrupts` becomes non-zero, logging a progress
// line per generation to the log (stderr). Returns the exit code (0).
int drive_session(Session& session, RunEvaluator& evaluator, const std::atomic<int>& interrupts, const std::string& who,
                  const SessionHooks& extra = {});

}  // namespace evosun
