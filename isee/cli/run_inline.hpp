#pragma once
// A run session evaluated in this process (isee run --inline, isee resume --inline, isee
// replicate): yars in process with the run's recorded worker count as threads (or `threads`);
// Ctrl-C stops it at the next tick, discarding the unfinished generation.
#include <optional>

#include "evosun/run/session.hpp"

namespace isee::cli {

int run_inline(evosun::Session& session, std::optional<unsigned> threads = std::nullopt);
// A stop (SIGINT, SIGTERM) arrived during run_inline.
bool inline_run_interrupted();

}  // namespace isee::cli
