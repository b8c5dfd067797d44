#include "common/stop_signal.hpp"

#include <csignal>
#include <cstdio>

namespace isee {
namespace {

std::atomic<int> g_stops{0};
extern "C" void on_stop_signal(int) { g_stops.fetch_add(1); }

}  // namespace

std::atomic<int>& stop_signals() {
  static const bool installed = [] {
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    return true;
  }();
  (void)installed;
  return g_stops;
}

bool stop_requested() { return stop_signals().load() > 0; }

void announce_endpoint(const std::string& what, const std::string& endpoint) {
  std::printf("%s %s\n", what.c_str(), endpoint.c_str());
  std::fflush(stdout);
}

}  // namespace isee
