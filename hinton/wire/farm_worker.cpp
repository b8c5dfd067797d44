#include "hinton/wire/farm_worker.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <exception>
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
  std::size_t busy = 0;
  std::uint64_t evaluations = 0;  // names each evaluation's wake-up endpoint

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

  // Applies every message waiting on the socket.
  void receive_waiting() {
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
    m.mutable_heartbeat()->set_busy(static_cast<std::uint32_t>(busy));
    send(m);
  }

  bool server_silent() const { return Clock::now() - last_heard > view.heartbeat * view.liveness; }

  // Evaluates `tasks` on a thread of its own while this thread serves the connection, so the
  // server hears from this worker however long the batch takes, and tasks leased meanwhile are
  // queued. `stop` is asked here only; the evaluation sees an atomic flag. Rethrows what the
  // evaluation threw (a failed simulator), and a FarmRefused of the server once the evaluation
  // has stopped.
  std::vector<EvalResult> evaluate_serving(const std::vector<EvalTask>& tasks, const std::function<bool()>& stop) {
    const std::string wake = "inproc://evaluation-done-" + std::to_string(++evaluations);
    zmq::socket_t done(context, zmq::socket_type::pair);
    done.bind(wake);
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
      try {
        results = evaluate(tasks, port, opt);
      } catch (...) {
        failure = std::current_exception();
      }
      signal.send(zmq::str_buffer("done"), zmq::send_flags::none);
    });
    // Whatever this thread meets while the evaluation runs (a refusal for good, a socket error) is
    // kept until the evaluation has stopped: the thread must be joined before anything leaves.
    std::exception_ptr socket_failure;
    for (bool finished = false; !finished;) {
      zmq::pollitem_t items[] = {{socket->handle(), 0, ZMQ_POLLIN, 0}, {done.handle(), 0, ZMQ_POLLIN, 0}};
      try {
        isee::transport::poll(items, std::min(view.heartbeat, std::chrono::milliseconds(100)));
        if (!socket_failure) {
          if (items[0].revents & ZMQ_POLLIN) receive_waiting();
          keep_alive();
        }
        if (!stopping.load() && stop()) stopping.store(true);
      } catch (...) {
        if (!socket_failure) socket_failure = std::current_exception();
        stopping.store(true);
      }
      finished = (items[1].revents & ZMQ_POLLIN) != 0;
    }
    evaluation.join();
    if (socket_failure) std::rethrow_exception(socket_failure);
    if (failure) std::rethrow_exception(failure);
    return results;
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
  while (!stop()) {
    w.receive(std::min(w.view.heartbeat, std::chrono::milliseconds(100)));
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

    // Evaluate everything leased so far as one batch.
    std::vector<fpb::Task> batch;
    while (!w.view.queue.empty() && batch.size() < w.options.capacity) {
      batch.push_back(std::move(w.view.queue.front()));
      w.view.queue.pop_front();
    }
    // Tests wait for this line (tests/partition: a cut while the worker evaluates).
    spdlog::debug("evaluating {} task(s) of generation {}", batch.size(), batch.front().generation());
    std::vector<EvalTask> tasks;
    std::vector<std::size_t> index;  // tasks[k] is batch[index[k]]
    std::vector<EvalResult> results(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      try {
        tasks.push_back(decode(batch[i]));
        index.push_back(i);
      } catch (const std::exception& e) {
        results[i].task_id = batch[i].task_id();
        results[i].status = EvalStatus::Error;
        results[i].error = std::string("bad task: ") + e.what();
        ++stats_.errors;
      }
    }
    w.busy = batch.size();
    std::vector<EvalResult> evaluated;
    // One Result per leased task, echoing its attempt (bad tasks were answered ERROR above).
    auto send_results = [&] {
      for (std::size_t k = 0; k < tasks.size(); ++k) results[index[k]] = evaluated[k];
      for (std::size_t i = 0; i < batch.size(); ++i) {
        fpb::WorkerMessage m;
        encode(results[i], *m.mutable_result());
        m.mutable_result()->set_attempt(batch[i].attempt());
        w.send(m);
      }
    };
    try {
      evaluated = w.evaluate_serving(tasks, stop);
    } catch (const FarmRefused&) {
      throw;
    } catch (const std::exception& e) {  // the simulator connection failed: report, let the server reissue
      spdlog::error("evaluation failed: {}", e.what());
      evaluated.assign(tasks.size(), EvalResult{});
      for (std::size_t k = 0; k < tasks.size(); ++k) {
        evaluated[k].task_id = tasks[k].task_id;
        evaluated[k].status = EvalStatus::Aborted;
        evaluated[k].error = e.what();
      }
      ++stats_.errors;
      send_results();
      throw;  // the caller (hinton worker) restarts with a fresh simulator connection
    }
    send_results();
    stats_.tasks += batch.size();
    w.busy = 0;
  }
  fpb::WorkerMessage bye;
  bye.mutable_goodbye()->set_reason("stopped");
  w.send(bye);
}

}  // namespace hinton::wire
