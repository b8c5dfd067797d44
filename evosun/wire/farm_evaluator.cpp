#include "evosun/wire/farm_evaluator.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <deque>
#include <exception>
#include <map>
#include <thread>
#include <unordered_map>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/transport.hpp"
#include "hinton/wire/eval_codec.hpp"

namespace evosun {
namespace {

using Clock = std::chrono::steady_clock;
namespace fpb = isee::farm::v1;

struct Worker {
  std::string routing;
  std::string host;  // the peer's address as ZeroMQ reports it (TCP), else "local"
  unsigned capacity = 1;
  Clock::time_point last_heard, last_sent;
  std::uint64_t results = 0;
};

}  // namespace

struct FarmEvaluator::Impl {
  FarmOptions options;
  hinton::EvalSpec spec;
  std::unique_ptr<isee::transport::ServerSocket> server;
  zmq::socket_t* router = nullptr;                          // server's socket
  std::map<std::string, Worker> workers;                    // by worker id
  bool waited_for_workers = false;                          // for FarmOptions::min_workers
  std::unordered_map<std::string, std::string> by_routing;  // routing id -> worker id
  // Connections of workers declared dead or replaced by a reconnect (routing id -> worker id):
  // results still arriving on them are judged by the ledger. Bounded: oldest forgotten first.
  std::unordered_map<std::string, std::string> retired;
  std::deque<std::string> retired_order;
  std::vector<std::string> wire_tasks;  // ServerMessage{task} serialised once per generation
  std::vector<RunEvent> events;
  TaskLedger ledger;  // made in the constructor, with the options and this event sink
  std::uint64_t worker_deaths = 0, malformed = 0;
  bool paused = false;
  // Set by handle_offline: replies are collected here instead of sent.
  std::vector<std::pair<std::string, std::string>>* outbox = nullptr;

  void event(std::string kind, std::string text) {
    spdlog::debug("{}: {}", kind, text);
    events.push_back(RunEvent{std::move(kind), std::move(text)});
  }

  bool send_to(Worker& w, const fpb::ServerMessage& m) { return send_bytes(w, m.SerializeAsString()); }

  bool send_bytes(Worker& w, const std::string& bytes) {
    if (outbox) {
      outbox->emplace_back(w.routing, bytes);
      w.last_sent = Clock::now();
      return true;
    }
    try {
      router->send(zmq::buffer(w.routing), zmq::send_flags::sndmore);
      router->send(zmq::buffer(bytes), zmq::send_flags::dontwait);
      w.last_sent = Clock::now();
      return true;
    } catch (const zmq::error_t& e) {  // EHOSTUNREACH: the connection is gone
      return false;
    }
  }

  void send_error(const std::string& routing, fpb::ErrorCode code, const std::string& text) {
    fpb::ServerMessage m;
    m.mutable_error()->set_code(code);
    m.mutable_error()->set_text(text);
    if (outbox) return outbox->emplace_back(routing, m.SerializeAsString()), void();
    try {
      router->send(zmq::buffer(routing), zmq::send_flags::sndmore);
      router->send(zmq::buffer(m.SerializeAsString()), zmq::send_flags::dontwait);
    } catch (const zmq::error_t&) {}
  }

  // `id` by value: callers pass the worker id held by by_routing, which the erase below frees
  // (a use-after-free on every Goodbye, found by fuzz/farm_server_fuzz.cpp under ASan).
  void drop_worker(std::string id, const std::string& why) {
    auto it = workers.find(id);
    if (it == workers.end()) return;
    ledger.release_worker(id, why);
    by_routing.erase(it->second.routing);
    retire(it->second.routing, id);
    workers.erase(it);
    event("worker_left", id + ": " + why);
  }

  void retire(const std::string& routing, const std::string& worker_id) {
    if (retired.emplace(routing, worker_id).second) retired_order.push_back(routing);
    while (retired_order.size() > 4096) {
      retired.erase(retired_order.front());
      retired_order.pop_front();
    }
  }

  void on_hello(const std::string& routing, const fpb::Hello& h, std::string host) {
    if (h.protocol() != hinton::wire::kFarmProtocol || h.major() != hinton::wire::kFarmMajor)
      return send_error(routing, fpb::VERSION_MISMATCH,
                        "protocol " + h.protocol() + " " + std::to_string(h.major()) + "." + std::to_string(h.minor()) +
                            " is not supported; this server speaks isee.farm 1.0");
    if (h.worker_id().empty()) return send_error(routing, fpb::BAD_REQUEST, "hello.worker_id is empty");
    // A worker ignores fields newer than its minor version: one that would drop a setting of this
    // run's tasks must not evaluate them.
    auto newer = isee::field_newer_than(spec.sim, h.minor(), isee::SettingsProtocol::Farm);
    if (!newer) newer = hinton::wire::term_newer_than(spec, h.minor());
    if (newer)
      return send_error(
          routing, fpb::VERSION_MISMATCH,
          "this run's tasks use " + *newer + "; the worker speaks isee.farm 1." + std::to_string(h.minor()));
    if (h.capacity() == 0) return send_error(routing, fpb::BAD_REQUEST, "hello.capacity must be at least 1");
    if (h.robot() != options.robot)
      return send_error(routing, fpb::BAD_REQUEST,
                        "worker drives robot '" + h.robot() + "', this run needs '" + options.robot + "'");
    auto [it, fresh] = workers.try_emplace(h.worker_id());
    Worker& w = it->second;
    if (!fresh && w.routing != routing) {  // reconnected: it dropped what it had queued
      by_routing.erase(w.routing);
      retire(w.routing, h.worker_id());
      ledger.release_worker(h.worker_id(), "reconnected");
    }
    w.routing = routing;
    w.host = std::move(host);
    retired.erase(routing);
    w.capacity = std::min<unsigned>(h.capacity(), 4096);
    w.last_heard = Clock::now();
    by_routing[routing] = h.worker_id();
    event(fresh ? "worker_join" : "worker_rejoin", h.worker_id() + " capacity " + std::to_string(w.capacity));
    fpb::ServerMessage m;
    auto* wel = m.mutable_welcome();
    wel->set_protocol(hinton::wire::kFarmProtocol);
    wel->set_major(hinton::wire::kFarmMajor);
    wel->set_minor(hinton::wire::kFarmMinor);
    wel->set_run_id(options.run_id);
    wel->set_heartbeat_ms(static_cast<std::uint32_t>(options.heartbeat.count()));
    wel->set_liveness(options.liveness);
    send_to(w, m);
  }

  // `w` is null for a result on a retired connection: a worker declared dead whose connection
  // survived (a healed partition), or one replaced by a reconnect, still has its result judged.
  void on_result(Worker* w, const std::string& worker_id, const fpb::Result& r) {
    hinton::EvalResult res;
    try {
      res = hinton::wire::decode(r);
    } catch (const std::exception& ex) {
      ++malformed;
      event("bad_result", worker_id + ": " + ex.what());
      ledger.reject(r.task_id(), worker_id, "after a bad result", w != nullptr);
      return;
    }
    const auto task = res.task_id;
    const auto verdict = ledger.submit(worker_id, std::move(res), w != nullptr);
    if (verdict == TaskLedger::Verdict::Accepted && w) ++w->results;
    // A late result (the task was reissued and answered, or belongs to an earlier generation) is
    // dropped; the run database keeps a record of each, beside the reissues.
    if (verdict == TaskLedger::Verdict::Duplicate)
      event("late_result", "task " + std::to_string(task) + " from " + worker_id + ": a duplicate, dropped");
    else if (verdict == TaskLedger::Verdict::Stale)
      event("late_result", "task " + std::to_string(task) + " from " + worker_id + ": stale, dropped");
  }

  // Where a message came from, for the operator's view: ZeroMQ knows it for TCP peers only.
  static std::string peer_address(const zmq::message_t& payload) {
    const char* address = zmq_msg_gets(payload.handle(), "Peer-Address");  // null: not a TCP peer
    return address && *address ? address : "local";
  }

  void handle(const std::string& routing, const zmq::message_t& payload) {
    fpb::WorkerMessage m;
    if (!m.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
      ++malformed;
      return send_error(
          routing, fpb::MALFORMED,
          "message of " + std::to_string(payload.size()) + " bytes is not a parsable isee.farm.v1.WorkerMessage");
    }
    if (m.has_hello()) return on_hello(routing, m.hello(), peer_address(payload));
    const auto wid = by_routing.find(routing);
    if (wid == by_routing.end()) {
      if (const auto old = retired.find(routing); old != retired.end() && m.has_result())
        on_result(nullptr, old->second, m.result());
      return send_error(routing, fpb::NO_HELLO, "say Hello first");
    }
    Worker& w = workers.at(wid->second);
    w.last_heard = Clock::now();
    switch (m.body_case()) {
      case fpb::WorkerMessage::kResult: on_result(&w, wid->second, m.result()); break;
      case fpb::WorkerMessage::kGoodbye: drop_worker(wid->second, "goodbye: " + m.goodbye().reason()); break;
      default: break;  // heartbeat
    }
  }

  void receive(std::chrono::milliseconds wait) {
    if (!isee::transport::wait_readable(*router, wait)) return;  // a signal too: the caller checks its stop flag
    for (int n = 0; n < 10000; ++n) {
      std::vector<zmq::message_t> frames;
      if (!zmq::recv_multipart(*router, std::back_inserter(frames), zmq::recv_flags::dontwait)) return;
      on_message(frames);
    }
  }

  // One received message: the routing id, then exactly one payload frame.
  void on_message(const std::vector<zmq::message_t>& frames) {
    if (frames.size() != 2) {
      ++malformed;
      if (!frames.empty()) send_error(frames[0].to_string(), fpb::MALFORMED, "expected one payload frame");
      return;
    }
    handle(frames[0].to_string(), frames[1]);
  }

  void load(std::span<const EvalTask> generation) {
    std::vector<std::uint64_t> ids;
    ids.reserve(generation.size());
    wire_tasks.assign(generation.size(), std::string{});
    fpb::ServerMessage m;  // reused: Clear keeps the allocations of the last task's network
    for (std::size_t i = 0; i < generation.size(); ++i) {
      m.Clear();
      hinton::wire::encode(to_hinton_task(generation[i], spec), *m.mutable_task());
      m.mutable_task()->set_generation(generation[i].generation);
      wire_tasks[i] = m.SerializeAsString();
      ids.push_back(generation[i].id);
    }
    ledger.load(ids);
  }

  // Deals pending tasks out one at a time in turn, so every worker gets its share of a
  // generation (and its simulator batches stay full) instead of the first one taking all.
  void dispatch() {
    if (paused) return;
    bool gave = true;
    while (gave) {
      gave = false;
      for (auto& [id, w] : workers) {
        if (ledger.leased_by(id) >= w.capacity) continue;
        const auto i = ledger.take_pending();
        if (!i) return;
        // Protobuf merges concatenated messages, so the attempt and lease are appended to the
        // task serialised once per generation instead of re-encoding the network every time.
        fpb::ServerMessage lease;
        lease.mutable_task()->set_attempt(ledger.next_attempt(*i));
        lease.mutable_task()->set_lease_ms(static_cast<std::uint32_t>(options.lease.count()));
        if (!send_bytes(w, wire_tasks[*i] + lease.SerializeAsString())) {
          ledger.put_back(*i);
          continue;
        }
        ledger.lease(*i, id, Clock::now());
        gave = true;
      }
    }
  }

  void housekeeping() {
    const auto now = Clock::now();
    std::vector<std::string> dead;
    for (auto& [id, w] : workers) {
      if (now - w.last_heard > options.heartbeat * options.liveness)
        dead.push_back(id);
      else if (now - w.last_sent >= options.heartbeat) {
        fpb::ServerMessage hb;
        hb.mutable_heartbeat();
        if (!send_to(w, hb)) dead.push_back(id);
      }
    }
    for (const auto& id : dead) {
      ++worker_deaths;
      drop_worker(id, "silent for " + std::to_string((options.heartbeat * options.liveness).count()) + " ms");
    }
    ledger.expire(now);
  }
};

FarmEvaluator::FarmEvaluator(FarmOptions options, hinton::EvalSpec spec) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = std::move(options);
  s.spec = std::move(spec);
  s.ledger = TaskLedger(LedgerOptions{s.options.lease, s.options.max_attempts},
                        [&s](std::string kind, std::string text) { s.event(std::move(kind), std::move(text)); });
  isee::transport::ServerSocketOptions so;
  so.bind = s.options.bind;
  so.max_message_bytes = s.options.max_message_bytes;
  so.security = s.options.security;
  so.domain = "farm";
  so.limit_name = "the farm's message limit";
  s.server = std::make_unique<isee::transport::ServerSocket>(so);
  s.router = &s.server->socket();
}

FarmEvaluator::~FarmEvaluator() = default;

const std::string& FarmEvaluator::endpoint() const { return impl_->server->endpoint(); }
void FarmEvaluator::set_spec(hinton::EvalSpec spec) { impl_->spec = std::move(spec); }
void FarmEvaluator::set_paused(bool paused) { impl_->paused = paused; }
bool FarmEvaluator::paused() const { return impl_->paused; }
FarmCounters FarmEvaluator::counters() const {
  const auto& l = impl_->ledger.counters();
  return FarmCounters{l.results, l.duplicates, l.stale, l.reissued, impl_->worker_deaths, impl_->malformed};
}

std::vector<WorkerInfo> FarmEvaluator::workers() const {
  std::vector<WorkerInfo> out;
  const auto now = Clock::now();
  for (const auto& [id, w] : impl_->workers)
    out.push_back(WorkerInfo{id, w.host, w.capacity, impl_->ledger.leased_by(id),
                             std::chrono::duration<double>(now - w.last_heard).count(), w.results});
  return out;
}

std::vector<RunEvent> FarmEvaluator::drain_events() { return std::exchange(impl_->events, {}); }

std::string FarmEvaluator::progress_note() const {
  const auto n = impl_->workers.size();
  return std::to_string(n) + (n == 1 ? " worker" : " workers");
}

void FarmEvaluator::serve_idle(std::chrono::milliseconds duration) {
  const auto until = Clock::now() + duration;
  while (Clock::now() < until) {
    impl_->receive(std::chrono::milliseconds(20));
    impl_->housekeeping();
  }
}

void FarmEvaluator::while_idle(const std::function<void()>& work) {
  std::atomic<bool> done{false};
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
    done.store(true);
  });
  while (!done.load()) serve_idle(std::chrono::milliseconds(20));
  worker.join();
  if (failure) std::rethrow_exception(failure);
}

std::vector<TaskOutcome> FarmEvaluator::evaluate(std::span<const EvalTask> tasks, const StopCheck& stop) {
  Impl& s = *impl_;
  s.load(tasks);
  auto last_house = Clock::now();
  if (!s.waited_for_workers) {  // once per process: the farm is starting
    s.waited_for_workers = true;
    const auto until = Clock::now() + s.options.min_workers_wait;
    while (s.workers.size() < s.options.min_workers && Clock::now() < until) {
      if (stop && stop()) throw EvaluationCancelled();
      s.receive(std::chrono::milliseconds(10));
    }
    if (s.workers.size() < s.options.min_workers)
      spdlog::warn("{} of {} workers joined within {} ms; going on with them", s.workers.size(), s.options.min_workers,
                   s.options.min_workers_wait.count());
  }
  while (!s.ledger.complete()) {
    if (stop && stop()) {
      s.ledger.clear_leases();
      throw EvaluationCancelled();
    }
    s.dispatch();
    s.receive(std::chrono::milliseconds(10));
    if (Clock::now() - last_house > std::chrono::milliseconds(100)) {
      s.housekeeping();
      last_house = Clock::now();
    }
  }
  s.ledger.clear_leases();
  return s.ledger.outcomes();
}

void FarmEvaluator::load_offline(std::span<const EvalTask> tasks) { impl_->load(tasks); }

std::vector<std::pair<std::string, std::string>> FarmEvaluator::handle_offline(const std::string& routing,
                                                                               const std::vector<std::string>& frames) {
  Impl& s = *impl_;
  std::vector<std::pair<std::string, std::string>> out;
  s.outbox = &out;
  struct Restore {
    Impl& s;
    ~Restore() { s.outbox = nullptr; }
  } restore{s};
  std::vector<zmq::message_t> message;
  message.emplace_back(routing.data(), routing.size());
  for (const auto& f : frames) message.emplace_back(f.data(), f.size());
  s.on_message(message);
  s.dispatch();
  return out;
}

std::size_t FarmEvaluator::done_offline() const { return impl_->ledger.done(); }

}  // namespace evosun
