#pragma once
// Waiting in a test for the event it needs (a state, a counter, a log line, a file), never for a
// guessed time: `done` is polled until it holds or `deadline` passes, and between polls `step`
// runs - the work that makes progress (serving a socket) or, by default, a 10 ms polling
// interval. Deadlines are generous (tens of seconds): they only bound a test that has already
// failed, so a loaded machine slows a test down instead of failing it. The caller checks the
// result, so a miss fails with the test's own message.
#include <chrono>
#include <thread>

namespace testwait {

template <class Done, class Step>
bool wait_until(Done done, std::chrono::steady_clock::duration deadline, Step step) {
  const auto until = std::chrono::steady_clock::now() + deadline;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    step();
  }
  return true;
}

template <class Done>
bool wait_until(Done done, std::chrono::steady_clock::duration deadline = std::chrono::seconds(60)) {
  return wait_until(done, deadline, [] { std::this_thread::sleep_for(std::chrono::milliseconds(10)); });
}

}  // namespace testwait
