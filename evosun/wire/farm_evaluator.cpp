#include "evosun/wire/farm_evaluator.hpp"

#include <spdlog/spdlog.h>

#include <deque>
#include <map>
#include <set>
#include <unordered_map>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/curve_guard.hpp"
#include "hinton/wire/eval_codec.hpp"

namespace evosun {
namespace {

using Clock = std::chrono::steady_clock;
namespace fpb = isee::farm::v1;

enum class Slot : std::uint8_t { Pending, Leased, Done };

struct Entry {
  Slot slot = Slot::Pending;
  std::uint32_t attempt = 0;   // attempts issued so far
  std::uint32_t failures = 0;  // ERROR results
  std::string worker;          // lease holder
  Clock::time_point deadline;
  hinton::EvalResult result;
  std::string result_worker;
};

struct Worker {
  std::string routing;
  std::string host;  // the peer's address as ZeroMQ reports it (TCP), else "local"
  unsigned capacity = 1;
  std::set<std::size_t> leased;  // entry indices
  Clock::time_point last_heard, last_sent;
  std::uint64_t results = 0;
};

}  // namespace

struct FarmEvaluator::Impl {
  FarmOptions options;
  hinton::EvalSpec spec;
  bool sum_trials;
  std::size_t trials;
  zmq::context_t context{1};
  std::unique_ptr<isee::curve::CurveGuard> guard;  // outlives the router (see curve_guard.hpp)
  zmq::socket_t router{context, zmq::socket_type::router};
  std::string endpoint;
  std::map<std::string, Worker> workers;                    // by worker id
  std::unordered_map<std::string, std::string> by_routing;  // routing id -> worker id
  // Connections of workers declared dead or replaced by a reconnect (routing id -> worker id):
  // results still arriving on them are judged by the ledger. Bounded: oldest forgotten first.
  std::unordered_map<std::string, std::string> retired;
  std::deque<std::string> retired_order;
  std::vector<EvalTask> tasks;
  std::vector<std::string> wire_tasks;  // ServerMessage{task} serialised once per generation
  std::vector<Entry> entries;
  std::unordered_map<std::uint64_t, std::size_t> by_task;
  std::deque<std::size_t> pending;
  std::size_t done = 0;
  std::vector<RunEvent> events;
  FarmCounters counters;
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
      router.send(zmq::buffer(w.routing), zmq::send_flags::sndmore);
      router.send(zmq::buffer(bytes), zmq::send_flags::dontwait);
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
      router.send(zmq::buffer(routing), zmq::send_flags::sndmore);
      router.send(zmq::buffer(m.SerializeAsString()), zmq::send_flags::dontwait);
    } catch (const zmq::error_t&) {}
  }

  void requeue(std::size_t i, const std::string& why) {
    Entry& e = entries[i];
    if (e.slot != Slot::Leased) return;
    e.slot = Slot::Pending;
    pending.push_front(i);
    ++counters.reissued;
    event("task_reissued",
          "task " + std::to_string(tasks[i].id) + " (attempt " + std::to_string(e.attempt) + ") " + why);
  }

  // `id` by value: callers pass the worker id held by by_routing, which the erase below frees
  // (a use-after-free on every Goodbye, found by fuzz/farm_server_fuzz.cpp under ASan).
  void drop_worker(std::string id, const std::string& why) {
    auto it = workers.find(id);
    if (it == workers.end()) return;
    for (auto i : it->second.leased) requeue(i, "of worker " + id + " (" + why + ")");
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
    if (const auto newer = isee::field_newer_than(spec.sim, h.minor()))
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
      for (auto i : w.leased) requeue(i, "of reconnected worker " + h.worker_id());
      w.leased.clear();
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
    const auto it = by_task.find(r.task_id());
    if (it == by_task.end()) {
      ++counters.stale;
      return;
    }
    const std::size_t i = it->second;
    Entry& e = entries[i];
    if (w) w->leased.erase(i);
    if (e.slot == Slot::Done) {
      ++counters.duplicates;
      return;
    }
    hinton::EvalResult res;
    try {
      res = hinton::wire::decode(r);
    } catch (const std::exception& ex) {
      ++counters.malformed;
      event("bad_result", worker_id + ": " + ex.what());
      if (e.slot == Slot::Leased && e.worker == worker_id) requeue(i, "after a bad result");
      return;
    }
    if (res.status == hinton::EvalStatus::Aborted || res.status == hinton::EvalStatus::Error) {
      if (res.status == hinton::EvalStatus::Error && ++e.failures >= options.max_attempts)
        throw std::runtime_error("task " + std::to_string(tasks[i].id) + " failed " + std::to_string(e.failures) +
                                 " times, last on worker " + worker_id + ": " + res.error);
      if (e.slot == Slot::Leased && e.worker == worker_id)
        requeue(i, std::string("after status ") + std::string(hinton::eval_status_name(res.status)) + ": " + res.error);
      return;
    }
    e.slot = Slot::Done;
    e.result = std::move(res);
    e.result_worker = worker_id;
    ++done;
    if (w) ++w->results;
    ++counters.results;
  }

  // Where a message came from, for the operator's view: ZeroMQ knows it for TCP peers only.
  static std::string peer_address(const zmq::message_t& payload) {
    const char* address = zmq_msg_gets(payload.handle(), "Peer-Address");  // null: not a TCP peer
    return address && *address ? address : "local";
  }

  void handle(const std::string& routing, const zmq::message_t& payload) {
    fpb::WorkerMessage m;
    if (!m.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
      ++counters.malformed;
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
    zmq::pollitem_t item{router.handle(), 0, ZMQ_POLLIN, 0};
    try {
      if (zmq::poll(&item, 1, wait) == 0) return;
    } catch (const zmq::error_t& e) {
      if (e.num() == EINTR) return;  // a signal (Ctrl-C): the caller checks its stop flag
      throw;
    }
    for (int n = 0; n < 10000; ++n) {
      std::vector<zmq::message_t> frames;
      if (!zmq::recv_multipart(router, std::back_inserter(frames), zmq::recv_flags::dontwait)) return;
      on_message(frames);
    }
  }

  // One received message: the routing id, then exactly one payload frame.
  void on_message(const std::vector<zmq::message_t>& frames) {
    if (frames.size() != 2) {
      ++counters.malformed;
      if (!frames.empty()) send_error(frames[0].to_string(), fpb::MALFORMED, "expected one payload frame");
      return;
    }
    handle(frames[0].to_string(), frames[1]);
  }

  void load(std::span<const EvalTask> generation) {
    tasks.assign(generation.begin(), generation.end());
    entries.assign(tasks.size(), Entry{});
    wire_tasks.assign(tasks.size(), std::string{});
    by_task.clear();
    pending.clear();
    done = 0;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      fpb::ServerMessage m;
      hinton::wire::encode(to_hinton_task(tasks[i], spec), *m.mutable_task());
      m.mutable_task()->set_generation(tasks[i].generation);
      wire_tasks[i] = m.SerializeAsString();
      by_task[tasks[i].id] = i;
      pending.push_back(i);
    }
  }

  // Deals pending tasks out one at a time in turn, so every worker gets its share of a
  // generation (and its simulator batches stay full) instead of the first one taking all.
  void dispatch() {
    if (paused) return;
    bool gave = true;
    while (!pending.empty() && gave) {
      gave = false;
      for (auto& [id, w] : workers) {
        if (pending.empty()) break;
        if (w.leased.size() >= w.capacity) continue;
        const std::size_t i = pending.front();
        pending.pop_front();
        Entry& e = entries[i];
        if (e.slot != Slot::Pending) {
          gave = true;
          continue;
        }
        // Protobuf merges concatenated messages, so the attempt and lease are appended to the
        // task serialised once per generation instead of re-encoding the network every time.
        fpb::ServerMessage lease;
        lease.mutable_task()->set_attempt(++e.attempt);
        lease.mutable_task()->set_lease_ms(static_cast<std::uint32_t>(options.lease.count()));
        if (!send_bytes(w, wire_tasks[i] + lease.SerializeAsString())) {
          pending.push_front(i);
          continue;
        }
        e.slot = Slot::Leased;
        e.worker = id;
        e.deadline = Clock::now() + options.lease;
        w.leased.insert(i);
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
      ++counters.worker_deaths;
      drop_worker(id, "silent for " + std::to_string((options.heartbeat * options.liveness).count()) + " ms");
    }
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (entries[i].slot == Slot::Leased && now > entries[i].deadline) {
        auto w = workers.find(entries[i].worker);
        if (w != workers.end()) w->second.leased.erase(i);
        requeue(i, "lease expired");
      }
  }
};

FarmEvaluator::FarmEvaluator(FarmOptions options, hinton::EvalSpec spec, bool sum_trials, std::size_t trials)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = std::move(options);
  s.spec = std::move(spec);
  s.sum_trials = sum_trials;
  s.trials = trials;
  s.router.set(zmq::sockopt::linger, 0);
  s.router.set(zmq::sockopt::router_mandatory, 1);
  s.router.set(zmq::sockopt::maxmsgsize, s.options.max_message_bytes);
  s.router.set(zmq::sockopt::heartbeat_ivl, 1000);
  s.router.set(zmq::sockopt::heartbeat_timeout, 3000);
  isee::curve::check_message_limit(s.options.max_message_bytes, s.options.security.enabled(),
                                   "the farm's message limit");
  if (s.options.security.enabled())
    s.guard = std::make_unique<isee::curve::CurveGuard>(s.context, s.router, s.options.security, "farm");
  s.router.bind(s.options.bind);
  s.endpoint = s.router.get(zmq::sockopt::last_endpoint);
}

FarmEvaluator::~FarmEvaluator() = default;

const std::string& FarmEvaluator::endpoint() const { return impl_->endpoint; }
void FarmEvaluator::set_spec(hinton::EvalSpec spec) { impl_->spec = std::move(spec); }
void FarmEvaluator::set_paused(bool paused) { impl_->paused = paused; }
bool FarmEvaluator::paused() const { return impl_->paused; }
const FarmCounters& FarmEvaluator::counters() const { return impl_->counters; }

std::vector<WorkerInfo> FarmEvaluator::workers() const {
  std::vector<WorkerInfo> out;
  const auto now = Clock::now();
  for (const auto& [id, w] : impl_->workers)
    out.push_back(WorkerInfo{id, w.host, w.capacity, w.leased.size(),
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

std::vector<EvalResult> FarmEvaluator::evaluate(std::span<const EvalTask> tasks) {
  Impl& s = *impl_;
  s.load(tasks);
  auto last_house = Clock::now();
  while (s.done < tasks.size()) {
    if (cancelled_ && cancelled_()) {
      for (auto& [id, w] : s.workers) w.leased.clear();
      throw EvaluationCancelled();
    }
    s.dispatch();
    s.receive(std::chrono::milliseconds(10));
    if (Clock::now() - last_house > std::chrono::milliseconds(100)) {
      s.housekeeping();
      last_house = Clock::now();
    }
  }
  for (auto& [id, w] : s.workers) w.leased.clear();
  std::vector<EvalResult> out;
  out.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i)
    out.push_back(to_evosun_result(tasks[i], s.entries[i].result, s.sum_trials, s.trials));
  return out;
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

std::size_t FarmEvaluator::done_offline() const { return impl_->done; }

std::vector<TaskRecord> FarmEvaluator::records(const std::vector<Population>& populations) const {
  std::vector<TaskRecord> out;
  for (std::size_t i = 0; i < impl_->tasks.size(); ++i)
    out.push_back(
        evaluation_record(impl_->tasks[i], impl_->entries[i].result, populations, impl_->entries[i].result_worker));
  return out;
}

}  // namespace evosun
