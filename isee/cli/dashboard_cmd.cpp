// `isee dashboard --server CONTROL [--run-dir DIR] [--http 127.0.0.1:8080]`: a live page for a
// running farm. A separate, read-only process (not an HTTP endpoint inside evosun): the evolution
// server keeps its small attack surface and its timing, and a dashboard that fails cannot stop a
// run. It polls evosun's control endpoint (STATUS, with the operator's CURVE keys when secured)
// and reads run.db (SQLite WAL: readers never block the writer) for the curves; GET /replay makes
// the 3-D replay of the current best on demand.
#include <spdlog/spdlog.h>

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "common/curve_keys.hpp"
#include "common/stop_signal.hpp"
#include "evosun/store/run_store.hpp"
#include "evosun/wire/control_client.hpp"
#include "isee/cli/best_controller.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/replay_file.hpp"
#include "isee/view/page.hpp"
#include "isee/view/run_history.hpp"

namespace isee::cli {
namespace {

using json = nlohmann::json;
namespace fpb = isee::farm::v1;

struct DashboardArgs {
  std::string server, run_dir, http = "127.0.0.1:8080", server_key, curve_secret;
  unsigned poll_ms = 1000;
};

// "host:port" -> (host, port); InputError naming the flag.
std::pair<std::string, int> parse_http(const std::string& text) {
  const auto colon = text.rfind(':');
  int port = -1;
  try {
    if (colon != std::string::npos) port = std::stoi(text.substr(colon + 1));
  } catch (const std::exception&) {}
  if (colon == std::string::npos || colon == 0 || port < 0 || port > 65535)
    throw InputError("--http '" + text + "' is not HOST:PORT (e.g. 127.0.0.1:8080; port 0 picks a free one)");
  return {text.substr(0, colon), port};
}

bool is_loopback(const std::string& host) { return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0; }

// What the page shows, refreshed by the poller; workers' tasks/s from the change of their result
// counts between polls.
class LiveState {
 public:
  explicit LiveState(const DashboardArgs& a)
      : args_(a),
        client_(a.server, curve::load_client_security(a.server_key, a.curve_secret), std::chrono::milliseconds(3000)) {}

  void poll() {
    json status = nullptr, history = nullptr;
    std::string status_error, history_error;
    try {
      status = json::parse(client_.ask(fpb::ControlRequest::STATUS).status_json());
      add_rates(status);
    } catch (const std::exception& e) {
      status_error = e.what();
    }
    std::string dir = args_.run_dir;
    if (dir.empty() && status.is_object() && status.contains("run_dir")) dir = status["run_dir"].get<std::string>();
    if (!dir.empty()) {
      try {
        auto store = evosun::RunStore::open(dir);
        history = view::history_json(view::read_history(store));
      } catch (const std::exception& e) {
        history_error = e.what();
      }
    } else {
      history_error = "no run directory known yet (give --run-dir, or wait for evosun to answer)";
    }
    std::lock_guard lock(mutex_);
    ++polls_;
    state_ = {{"polls", polls_},
              {"server", args_.server},
              {"run_dir", dir},
              {"status", status},
              {"status_error", status_error},
              {"history", history},
              {"history_error", history_error}};
    run_dir_ = dir;
  }

  std::string state_text() {
    std::lock_guard lock(mutex_);
    return state_.dump(-1, ' ', false, json::error_handler_t::replace);
  }

  std::string run_dir() {
    std::lock_guard lock(mutex_);
    return run_dir_;
  }

  // The replay page of the best of the last generation (cached per generation).
  std::string best_replay() {
    const auto dir = run_dir();
    if (dir.empty()) throw InputError("no run directory known yet");
    auto store = evosun::RunStore::open(dir);
    const auto best = best_controller(store);
    std::lock_guard lock(replay_mutex_);
    if (replay_generation_ != best.generation || replay_page_.empty()) {
      ReplaySettings settings;
      replay_page_ = view::replay_page(make_replay(
          best.controller, "best of generation " + std::to_string(best.generation) + " of " + store.record().run_id,
          settings));
      replay_generation_ = best.generation;
    }
    return replay_page_;
  }

 private:
  void add_rates(json& status) {
    const auto now = std::chrono::steady_clock::now();
    if (!status.contains("workers")) return;
    for (auto& w : status["workers"]) {
      const auto id = w.value("id", std::string());
      const auto results = w.value("results", std::uint64_t{0});
      // Over the last ~10 s: a worker returns its results in bursts (a batch at a time), so the
      // change between two polls alone would mostly read 0.
      auto& samples = history_[id];
      if (!samples.empty() && results < samples.back().second) samples.clear();  // a restarted worker
      samples.emplace_back(now, results);
      while (samples.size() > 2 && now - samples[1].first >= kRateWindow) samples.pop_front();
      const double dt = std::chrono::duration<double>(now - samples.front().first).count();
      w["tasks_per_s"] = dt > 0 ? static_cast<double>(results - samples.front().second) / dt : 0.0;
      const double silent = w.value("silent_s", 0.0);
      w["state"] = silent > 10 ? "silent" : w.value("leased", 0) > 0 ? "busy" : "idle";
    }
  }

  const DashboardArgs& args_;
  evosun::ControlClient client_;
  std::mutex mutex_, replay_mutex_;
  json state_ = json::object();
  std::uint64_t polls_ = 0;
  std::string run_dir_;
  static constexpr std::chrono::seconds kRateWindow{10};
  std::map<std::string, std::deque<std::pair<std::chrono::steady_clock::time_point, std::uint64_t>>> history_;
  std::uint64_t replay_generation_ = 0;
  std::string replay_page_;
};

std::string dashboard_page() {
  return view::page({"isee dashboard",
                     "isee dashboard",
                     "isee-page isee-report isee-dashboard",
                     "<main id=\"report\"><p class=\"muted\">Waiting for the first answer of the dashboard…</p></main>",
                     {"viewer.css", "report.css"},
                     {"replay.js", "report.js", "dashboard.js"},
                     ""});
}

}  // namespace

void add_dashboard_command(Program& program) {
  auto a = std::make_shared<DashboardArgs>();
  auto* cmd = program.add_command("dashboard", "Serve a live page of a running farm (read-only)", [a] {
    const auto [host, port] = parse_http(a->http);
    if (!is_loopback(host))
      spdlog::warn(
          "--http {}: the dashboard is reachable from other hosts; it shows the run read-only, without authentication",
          a->http);
    const std::string page = dashboard_page();  // fails early when a library is missing
    LiveState live(*a);
    httplib::Server http;
    http.Get("/", [&](const httplib::Request&, httplib::Response& res) {
      res.set_content(page, "text/html; charset=utf-8");
    });
    http.Get("/api/state", [&](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(live.state_text(), "application/json");
    });
    http.Get("/replay", [&](const httplib::Request&, httplib::Response& res) {
      try {
        res.set_content(live.best_replay(), "text/html; charset=utf-8");
      } catch (const std::exception& e) {
        res.status = 503;
        res.set_content(std::string("no replay yet: ") + e.what() + "\n", "text/plain; charset=utf-8");
      }
    });
    const int bound = port == 0 ? http.bind_to_any_port(host) : (http.bind_to_port(host, port) ? port : -1);
    if (bound < 0)
      throw InputError("--http " + a->http + ": cannot listen there (in use, or not an address of this host?)");
    (void)stop_signals();
    live.poll();
    std::thread server([&] { http.listen_after_bind(); });
    const std::string url =
        "http://" + (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" + std::to_string(bound) + "/";
    std::printf("dashboard %s\n", url.c_str());
    std::fflush(stdout);
    spdlog::info("dashboard of {} at {} (Ctrl-C stops it)", a->server, url);
    auto next = std::chrono::steady_clock::now();
    while (!stop_requested()) {
      next += std::chrono::milliseconds(a->poll_ms);
      while (!stop_requested() && std::chrono::steady_clock::now() < next)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!stop_requested()) live.poll();
    }
    http.stop();
    server.join();
    return kExitOk;
  });
  cmd->add_option("--server", a->server, "evosun's control endpoint (isee run logs it: 'watch it live: ...')")
      ->required();
  cmd->add_option("--run-dir", a->run_dir, "The run's directory (default: the one evosun reports)");
  cmd->add_option("--http", a->http, "HOST:PORT to serve the page on (loopback by default; port 0 picks one)")
      ->capture_default_str();
  cmd->add_option("--poll-ms", a->poll_ms, "How often to ask evosun and read run.db")
      ->check(CLI::Range(100u, 600000u))
      ->capture_default_str();
  cmd->add_option("--server-key", a->server_key,
                  "evosun's CURVE public key file (control endpoint secured with --control-allow)");
  cmd->add_option("--curve-secret", a->curve_secret, "The operator's CURVE secret key file");
}

}  // namespace isee::cli
