#pragma once
// Stopping on a signal, the same way in every daemon and command: SIGINT and SIGTERM add to one
// process-wide counter that the loops poll at their next safe point (a tick, a message, a
// generation boundary), so nothing is cut off half-written. The counter also takes requests that
// are not signals (evosun's control endpoint: "stop"). And the line a daemon announces its bound
// endpoint with, which the local launcher and the tests read from its stdout.
#include <atomic>
#include <string>

namespace isee {

// Installs the SIGINT/SIGTERM handlers (once; later calls only return the counter).
std::atomic<int>& stop_signals();
// A stop was asked for (installs the handlers too).
bool stop_requested();

// "<what> <endpoint>" on stdout, flushed: e.g. "endpoint tcp://127.0.0.1:40123".
void announce_endpoint(const std::string& what, const std::string& endpoint);

}  // namespace isee
