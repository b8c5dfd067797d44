#include "hinton/wire/farm_worker.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <thread>
#include <zmq.hpp>

#include "common/transport.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "hinton/wire/server_frame.hpp"

namespace hinton::wire {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

struct FarmWorker::Impl {
  WorkerOptions options;
  SimPort& port;
  std::string robot;  // read once: the evaluation thread owns the port
  zmq::context_t context{1};
  std::unique_ptr<zmq::socket_t> socket;
  Clock::time_point last_heard;
  Clock::time_point last_sent;
  ServerView view;
  std::mutex inbox;                  // `view`'s queue and cancels, in_progress, outbox: both threads
  std::atomic<std::size_t> busy{0};  // tasks in progress (Heartbeat.busy)
  std::uint64_t evaluations = 0;     // names each evaluation's wake-up endpoint
  std::uint64_t answered = 0;        // results sent
  std::uint64_t errors = 0;

  Impl(WorkerOptions o, SimPort& p) : options(std::move(o)), port(p), robot(p.layout().robot) {
    view.heartbeat = options.heartbeat;
    view.liveness = options.liveness;
  }

  void connect() {
    // Results still queued on the old connection get one heartbeat to leave: if the link comes
    // back (a healed partition) the server judges them instead of evaluating the tasks again.
    if (socket) socket->set(zmq::sockopt::linger, static_cast<int>(view.heartbeat.count()));
    socket = std::make_unique<zmq::socket_t>(isee::transport::connect_client(
        context, zmq::socket_type::dealer, options.server, options.max_message_bytes, options.security));
    fpb::WorkerMessage m;
    *m.mutable_hello() = make_farm_hello(options.worker_id, options.capacity, robot);
    send(m);
    view.welcomed = false;
    view.hello_needed = false;
    last_heard = Clock::now();
  }

  // The server declared this worker dead but the connection survived (a healed partition): say
  // Hello again on it.
  void rejoin_if_needed() {
    if (!view.hello_needed) return;
    fpb::WorkerMessage m;
    *m.mutable_hello() = make_farm_hello(options.worker_id, options.capacity, robot);
    send(m);
    view.hello_needed = false;
    spdlog::info("the server did not know this connection any more; hello again");
  }

  void send(const fpb::WorkerMessage& m) {
    socket->send(zmq::buffer(m.SerializeAsString()), zmq::send_flags::dontwait);
    last_sent = Clock::now();
  }

  // Applies every message waiting on the socket, as one step for the evaluation's feed: a Task and
  // its Cancel that came together never reach it apart.
  void receive_waiting() {
    std::lock_guard lock(inbox);
    for (;;) {
      zmq::message_t msg;
      if (!socket->recv(msg, zmq::recv_flags::dontwait)) return;
      last_heard = Clock::now();
      apply_server_frame(std::string_view(static_cast<const char*>(msg.data()), msg.size()), view);
    }
  }

  // Waits up to `wait` for the server, then applies what came.
  void receive(std::chrono::milliseconds wait) {
    if (isee::transport::wait_readable(*socket, wait)) receive_waiting();
  }

  // The connection's upkeep, also while an evaluation runs: a heartbeat when one is due, a Hello
  // again when the server asked for one.
  void keep_alive() {
    rejoin_if_needed();
    if (Clock::now() - last_sent < view.heartbeat) return;
    fpb::WorkerMessage m;
    m.mutable_heartbeat()->set_busy(static_cast<std::uint32_t>(busy.load()));
    send(m);
  }

  bool server_silent() const { return Clock::now() - last_heard > view.heartbeat * view.liveness; }

  // Tasks handed to the running evaluation and not answered yet: their attempts, to echo.
  std::map<std::uint64_t, std::uint32_t> in_progress;
  std::deque<EvalResult> outbox;  // answered by the evaluation, not sent yet

  // The evaluation's feed (its thread): every task leased meanwhile joins it, every Cancel of a
  // task it holds stops that task. A task that does not decode is answered ERROR here.
  void feed(TaskFeed& f) {
    std::lock_guard lock(inbox);
    while (!view.queue.empty()) {
      fpb::Task t = std::move(view.queue.front());
      view.queue.pop_front();
      in_progress[t.task_id()] = t.attempt();
      try {
        f.tasks.push_back(decode(t));
      } catch (const std::exception& e) {
        EvalResult bad;
        bad.task_id = t.task_id();
        bad.status = EvalStatus::Error;
        bad.error = std::string("bad task: ") + e.what();
        outbox.push_back(std::move(bad));
        ++errors;
      }
    }
    for (auto id : view.cancelled)
      if (in_progress.erase(id) > 0) f.cancelled.push_back(id);
    view.cancelled.clear();
    busy = in_progress.size();
  }

  // Sends what the evaluation has answered (this thread), each echoing its task's attempt.
  void send_answered() {
    std::deque<EvalResult> ready;
    {
      std::lock_guard lock(inbox);
      ready.swap(outbox);
    }
    for (const auto& r : ready) {
      std::uint32_t attempt = 0;
      {
        std::lock_guard lock(inbox);
        const auto it = in_progress.find(r.task_id);
        if (it == in_progress.end()) continue;  // cancelled meanwhile
        attempt = it->second;
        in_progress.erase(it);
        busy = in_progress.size();
      }
      fpb::WorkerMessage m;
      encode(r, *m.mutable_result());
      m.mutable_result()->set_attempt(attempt);
      send(m);
      ++answered;
    }
  }

  // Evaluates the leased tasks on a thread of its own while this thread serves the connection:
  // tasks leased meanwhile join the running episodes (continuous batching, so this worker never
  // waits for a batch's slowest episode while tasks are queued), each result leaves as soon as its
  // task is done, and the server hears from this worker however long it takes. Returns when
  // nothing runs and nothing is queued. `stop` is asked here only; the evaluation sees an atomic
  // flag. Rethrows what the evaluation threw (a failed simulator, after answering what it held
  // ABORTED), and a FarmRefused of the server once the evaluation has stopped.
  void evaluate_serving(const std::function<bool()>& stop) {
    const std::string wake = "inproc://evaluation-" + std::to_string(++evaluations);
    zmq::socket_t signals(context, zmq::socket_type::pair);
    signals.bind(wake);
    std::atomic<bool> stopping{false};
    std::vector<EvalResult> results;
    std::exception_ptr failure;
    std::thread evaluation([&] {
      zmq::socket_t signal(context, zmq::socket_type::pair);
      signal.connect(wake);
      EvaluateOptions opt;
      opt.max_concurrent_episodes = options.max_concurrent_episodes;
      opt.in_flight = options.in_flight;
      opt.clock = [] { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); };
      opt.cancelled = [&] { return stopping.load(std::memory_order_relaxed); };
      opt.feed = [&](TaskFeed& f) { feed(f); };
      opt.on_result = [&](const EvalResult& r) {
        {
          std::lock_guard lock(inbox);
          outbox.push_back(r);
        }
        (void)signal.send(zmq::str_buffer("result"), zmq::send_flags::dontwait);  // one pending wakes enough
      };
      try {
        results = evaluate({}, port, opt);
      } catch (...) {
        failure = std::current_exception();
      }
      signal.send(zmq::str_buffer("done"), zmq::send_flags::none);
    });
    // Whatever this thread meets while the evaluation runs (a refusal for good, a socket error) is
    // kept until the evaluation has stopped: the thread must be joined before anything leaves.
    std::exception_ptr socket_failure;
    for (bool finished = false; !finished;) {
      zmq::pollitem_t items[] = {{socket->handle(), 0, ZMQ_POLLIN, 0}, {signals.handle(), 0, ZMQ_POLLIN, 0}};
      try {
        isee::transport::poll(items, std::min(view.heartbeat, std::chrono::milliseconds(100)));
        for (zmq::message_t m; signals.recv(m, zmq::recv_flags::dontwait);)
          finished = finished || m.to_string() == "done";
        if (!socket_failure) {
          if (items[0].revents & ZMQ_POLLIN) receive_waiting();
          send_answered();
          keep_alive();
        }
        if (!stopping.load() && stop()) stopping.store(true);
      } catch (...) {
        if (!socket_failure) socket_failure = std::current_exception();
        stopping.store(true);
      }
    }
    evaluation.join();
    if (socket_failure) std::rethrow_exception(socket_failure);
    // What the evaluation did not report as done (stopped: ABORTED) is answered from its results.
    {
      std::lock_guard lock(inbox);
      for (auto& r : results)
        if (in_progress.count(r.task_id) > 0) outbox.push_back(std::move(r));
    }
    if (failure) {  // the simulator connection failed: what is left is answered ABORTED
      std::string why = "the evaluation failed";
      try {
        std::rethrow_exception(failure);
      } catch (const std::exception& e) {
        why = e.what();
      } catch (...) {}
      spdlog::error("evaluation failed: {}", why);
      ++errors;
      {
        std::lock_guard lock(inbox);
        for (const auto& [id, attempt] : in_progress) {
          EvalResult r;
          r.task_id = id;
          r.status = EvalStatus::Aborted;
          r.error = why;
          outbox.push_back(std::move(r));
        }
      }
      send_answered();
      std::rethrow_exception(failure);  // the caller (hinton worker) restarts with a fresh simulator connection
    }
    send_answered();
  }
};

FarmWorker::FarmWorker(WorkerOptions options, SimPort& port) : impl_(std::make_unique<Impl>(std::move(options), port)) {
  isee::curve::check_message_limit(impl_->options.max_message_bytes, impl_->options.security.enabled(),
                                   "the worker's message limit");
}
FarmWorker::~FarmWorker() = default;

void FarmWorker::run(const std::function<bool()>& stop) {
  Impl& w = *impl_;
  auto backoff = w.options.heartbeat;
  w.connect();
  auto tally = [&] {
    stats_.tasks = w.answered;
    stats_.errors = w.errors;
  };
  while (!stop()) {
    w.receive(std::min(w.view.heartbeat, std::chrono::milliseconds(100)));
    w.view.cancelled.clear();  // nothing runs: a Cancel of a task not queued is ignored
    if (w.server_silent()) {
      spdlog::warn("server {} silent for {} ms; reconnecting in {} ms", w.options.server,
                   (w.view.heartbeat * w.view.liveness).count(), backoff.count());
      w.view.queue.clear();  // the server reissues them
      const auto until = Clock::now() + backoff;
      while (Clock::now() < until && !stop()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      backoff = std::min(backoff * 2, w.options.max_backoff);
      ++stats_.reconnects;
      w.connect();
      continue;
    }
    if (w.view.welcomed) backoff = w.options.heartbeat;
    w.keep_alive();
    if (w.view.queue.empty()) continue;
    // Tests wait for this line (tests/partition: a cut while the worker evaluates).
    spdlog::debug("evaluating {} task(s) of generation {}", w.view.queue.size(), w.view.queue.front().generation());
    try {
      w.evaluate_serving(stop);
    } catch (...) {
      tally();
      throw;
    }
    tally();
    // Beside "evaluating", this shows how long a worker waits between generations.
    spdlog::debug("idle after {} task(s) in all", w.answered);
  }
  fpb::WorkerMessage bye;
  bye.mutable_goodbye()->set_reason("stopped");
  w.send(bye);
}

}  // namespace hinton::wire
