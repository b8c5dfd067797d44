#include "evosun/wire/run_control.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <zmq.hpp>

#include "common/app.hpp"
#include "common/json_text.hpp"
#include "common/transport.hpp"
#include "proto/farm.pb.h"

namespace evosun {
namespace {

namespace fpb = isee::farm::v1;

isee::transport::ServerSocketOptions control_socket(const std::string& bind,
                                                    const isee::curve::ServerSecurity& security) {
  isee::transport::ServerSocketOptions o;
  o.type = zmq::socket_type::rep;
  o.bind = bind;
  o.max_message_bytes = std::int64_t{1} << 16;  // a control request is a few bytes
  o.security = security;
  o.domain = "control";
  o.limit_name = "the control endpoint's message limit";
  return o;
}

}  // namespace

struct RunControl::Impl {
  Session& session;
  FarmEvaluator& farm;
  std::atomic<int>& interrupts;
  isee::transport::ServerSocket server;
  zmq::socket_t& rep = server.socket();
  bool pending_reload = false;
  std::string last_stats_json = "[]";
  double evals_per_s = 0;
  std::uint64_t evaluations = 0;
  double best_so_far = 0;
  bool have_best = false;

  Impl(Session& s, FarmEvaluator& f, std::atomic<int>& i, const isee::transport::ServerSocketOptions& o)
      : session(s), farm(f), interrupts(i), server(o) {}
};

RunControl::RunControl(const std::string& bind, Session& session, FarmEvaluator& farm, std::atomic<int>& interrupts,
                       const isee::curve::ServerSecurity& security)
    : impl_(std::make_unique<Impl>(session, farm, interrupts, control_socket(bind, security))) {}

RunControl::~RunControl() = default;

const std::string& RunControl::endpoint() const { return impl_->server.endpoint(); }

std::string RunControl::status_json() const {
  const Impl& s = *impl_;
  std::string out =
      "{\"run_id\": " + isee::json_string(s.session.store.record().run_id) +
      ", \"run_dir\": " + isee::json_string(std::filesystem::absolute(s.session.dir).string()) +
      ", \"generation\": " + std::to_string(s.session.evolution->generation()) +
      ", \"paused\": " + (s.farm.paused() ? "true" : "false") + ", \"evaluations\": " + std::to_string(s.evaluations) +
      ", \"evaluations_per_s\": " + isee::json_number(s.evals_per_s) +
      ", \"best_so_far\": " + (s.have_best ? isee::json_number(s.best_so_far) : "null") + ", \"workers\": [";
  const auto workers = s.farm.workers();
  for (std::size_t i = 0; i < workers.size(); ++i) {
    const auto& w = workers[i];
    out += (i ? ", " : "") + std::string("{\"id\": ") + isee::json_string(w.id) +
           ", \"host\": " + isee::json_string(w.host) + ", \"capacity\": " + std::to_string(w.capacity) +
           ", \"leased\": " + std::to_string(w.leased) + ", \"silent_s\": " + isee::json_number(w.silent_s) +
           ", \"results\": " + std::to_string(w.results) + "}";
  }
  const auto& c = s.farm.counters();
  out += "], \"ledger\": {\"results\": " + std::to_string(c.results) +
         ", \"duplicates\": " + std::to_string(c.duplicates) + ", \"stale\": " + std::to_string(c.stale) +
         ", \"reissued\": " + std::to_string(c.reissued) + ", \"worker_deaths\": " + std::to_string(c.worker_deaths) +
         "}, \"populations\": " + s.last_stats_json + "}";
  return out;
}

void RunControl::on_generation(const RunProgress& p) {
  Impl& s = *impl_;
  s.evals_per_s = p.evaluations_per_s;
  s.evaluations = p.evaluations_total;
  std::string j = "[";
  for (std::size_t i = 0; i < p.stats.populations.size(); ++i) {
    const auto& pop = p.stats.populations[i];
    const double best = pop.best.fitness.value_or(0);
    j += (i ? ", " : "") + std::string("{\"name\": ") + isee::json_string(pop.name) +
         ", \"size\": " + std::to_string(pop.size) + ", \"best\": " + isee::json_number(best) +
         ", \"mean\": " + isee::json_number(pop.mean_fitness) + "}";
    if (!s.have_best || best > s.best_so_far) {
      s.best_so_far = best;
      s.have_best = true;
    }
  }
  s.last_stats_json = j + "]";
}

std::string RunControl::reload() {
  Impl& s = *impl_;
  auto& rec = s.session.store.record();
  const std::string path = rec.experiment_path;
  std::ifstream in(path);
  if (!in) throw isee::InputError("cannot read the experiment file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  auto fresh = parse_experiment(text.str(), path, std::filesystem::path(path).parent_path(), false);
  if (fresh.robot != s.session.experiment.robot)
    throw isee::InputError("reload: the robot cannot change in a running run ('" + s.session.experiment.robot +
                           "' -> '" + fresh.robot + "')");
  std::vector<std::string> changed;
  auto& evo = *s.session.evolution;
  for (const auto& pop : fresh.evolution.populations) {
    const auto i = evo.population_index(pop.name);  // throws std::out_of_range for an unknown population
    if (!(evo.state().populations[i].params == pop.params)) {
      evo.set_params(pop.name, pop.params);
      changed.push_back("params of " + pop.name);
    }
  }
  if (!(fresh.evaluation == s.session.experiment.evaluation)) {
    s.farm.set_spec(fresh.evaluation);
    s.session.experiment.evaluation = fresh.evaluation;
    changed.push_back("evaluation (fitness, environment, steps)");
  }
  auto updated = rec;
  updated.experiment_yaml = text.str();
  s.session.store.update_budget(updated);
  const std::string what = changed.empty() ? "nothing changed" : [&] {
    std::string w;
    for (const auto& c : changed) w += (w.empty() ? "" : ", ") + c;
    return w;
  }();
  s.session.store.add_config_change(evo.generation(), "reload " + path + ": " + what);
  spdlog::info("reload at generation {}: {}", evo.generation(), what);
  return what;
}

void RunControl::poll() {
  Impl& s = *impl_;
  for (int n = 0; n < 16; ++n) {
    zmq::message_t msg;
    if (!s.rep.recv(msg, zmq::recv_flags::dontwait)) return;
    s.rep.send(zmq::buffer(answer(std::string_view(static_cast<const char*>(msg.data()), msg.size()))),
               zmq::send_flags::none);
  }
}

std::string RunControl::answer(std::string_view request) {
  Impl& s = *impl_;
  fpb::ControlRequest req;
  fpb::ControlReply reply;
  if (!req.ParseFromArray(request.data(), static_cast<int>(request.size()))) {
    reply.set_text("not a parsable isee.control request");
  } else if (req.protocol() != kControlProtocol || req.major() != 1) {
    reply.set_text("protocol " + req.protocol() + " " + std::to_string(req.major()) +
                   " is not supported; this server speaks isee.control 1.0");
  } else {
    reply.set_ok(true);
    switch (req.command()) {
      case fpb::ControlRequest::STATUS:
        reply.set_status_json(status_json());
        reply.set_text("status");
        break;
      case fpb::ControlRequest::PAUSE:
        s.farm.set_paused(true);
        reply.set_text("paused: no new tasks are handed out");
        break;
      case fpb::ControlRequest::RESUME:
        s.farm.set_paused(false);
        reply.set_text("resumed");
        break;
      case fpb::ControlRequest::RELOAD:
        s.pending_reload = true;
        reply.set_text("reload at the start of the next generation");
        break;
      case fpb::ControlRequest::STOP:
        s.interrupts.fetch_add(1);
        reply.set_text("stopping at the last checkpoint");
        break;
      default: reply.set_ok(false); reply.set_text("unknown command");
    }
  }
  return reply.SerializeAsString();
}

void RunControl::at_boundary() {
  Impl& s = *impl_;
  poll();
  if (reload_requested_.exchange(false)) s.pending_reload = true;
  if (s.pending_reload) {
    s.pending_reload = false;
    try {
      reload();
    } catch (const std::exception& e) {
      spdlog::error("reload refused, the run continues unchanged: {}", e.what());
      s.session.store.add_event(s.session.evolution->generation(), "reload_refused", e.what());
    }
  }
  while (s.farm.paused() && s.interrupts.load() == 0) {
    s.farm.serve_idle(std::chrono::milliseconds(100));
    poll();
    if (reload_requested_.exchange(false) || s.pending_reload) {
      s.pending_reload = false;
      try {
        reload();
      } catch (const std::exception& e) {
        spdlog::error("reload refused: {}", e.what());
      }
    }
  }
}

}  // namespace evosun
