// farm-load: one evosun farm server against many simulated workers, for a fixed time. Not a
// timed test: a program to run by hand (bench/README.md records a run).
//
//   farm-load [--workers 200] [--seconds 60] [--capacity 4] [--threads 4] [--population 1000]
//
// The server is a child process running what evosun runs per generation: the ENS3 evolution
// (one population of the point robot) and FarmEvaluator::evaluate, the real task ledger behind a
// ZeroMQ ROUTER on loopback TCP. The workers are DEALER sockets multiplexed over a few threads of
// this process; each speaks isee.farm (Hello, heartbeats, one Result per Task) and answers at once
// with a fitness that is a pure function of the task id, so the server can check every result.
// After the time is up the server finishes its generation and reports. Printed: tasks/s, the
// server's peak memory (VmHWM of the child process) and that of the worker process, and the
// lost and duplicated counts, which must be 0 (exit 1 otherwise):
//   lost        tasks of finished generations without an accepted result, plus results whose
//               fitness is not the one the worker computed for that task (a mix-up)
//   duplicated  tasks handed to workers more than once, results the ledger dropped as duplicates
//               or stale, and results the evolution refused as already submitted
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>
#include <zmq.hpp>

#include "evosun/core/evolution.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "hinton/wire/eval_codec.hpp"

namespace fpb = isee::farm::v1;
using Clock = std::chrono::steady_clock;

namespace {

struct Args {
  unsigned workers = 200;
  double seconds = 60;
  unsigned capacity = 4;
  unsigned threads = 4;
  std::size_t population = 1000;
};

// The fitness every worker reports for a task: the server recomputes it to catch mix-ups.
double fitness_of(std::uint64_t task_id) { return static_cast<double>((task_id * 2654435761u) % 100000) / 1000.0; }

long vm_hwm_kib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// What the server child writes back through a pipe at the end.
struct ServerReport {
  std::uint64_t generations = 0, tasks = 0, accepted = 0, wrong_fitness = 0, refused_by_evolution = 0;
  std::uint64_t duplicates = 0, stale = 0, reissued = 0, worker_deaths = 0, malformed = 0;
  long vm_hwm_kib = 0;
  double seconds = 0;
  int error = 0;  // 1: the server failed (message on its stderr)
};

evosun::EvolutionConfig load_config(std::size_t population) {
  evosun::EvolutionConfig c;
  evosun::PopulationSetup p;
  p.name = "point";
  p.params = evosun::default_ens3_params();
  p.params.target_size = population;
  p.params.min_size = 2;
  p.params.max_size = 2 * population;
  hinton::NetSpec start;
  start.neurons.push_back({0, hinton::Role::Input, 0.0, "x.sense", ""});
  start.neurons.push_back({1, hinton::Role::Output, 0.0, "v.cmd", ""});
  p.start.push_back(start);
  c.populations.push_back(p);
  c.trials = 1;
  return c;
}

// The server process: generations until the time is up, then the report.
[[noreturn]] void serve(const Args& a, int report_fd, int endpoint_fd) {
  ServerReport rep;
  try {
    evosun::FarmOptions o;
    o.bind = "tcp://127.0.0.1:*";
    o.robot = "point";
    o.run_id = "farm-load";
    hinton::EvalSpec spec;
    spec.steps = 10;
    evosun::FarmEvaluator farm(o, spec);
    const std::string ep = farm.endpoint() + "\n";
    (void)!::write(endpoint_fd, ep.data(), ep.size());
    ::close(endpoint_fd);
    farm.serve_idle(std::chrono::milliseconds(500));  // let the workers say Hello
    evosun::Evolution evo(load_config(a.population), 1);
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < a.seconds) {
      const auto tasks = evo.tasks();
      const auto results = evosun::credited_results(tasks, farm.evaluate(tasks), {});
      rep.tasks += tasks.size();
      for (std::size_t i = 0; i < results.size(); ++i) {
        if (results[i].task != tasks[i].id || results[i].fitness != fitness_of(tasks[i].id)) ++rep.wrong_fitness;
        if (evo.submit(results[i]))
          ++rep.accepted;
        else
          ++rep.refused_by_evolution;
      }
      if (!evo.generation_complete()) {
        std::fprintf(stderr, "farm-load server: generation %llu incomplete\n",
                     static_cast<unsigned long long>(evo.generation()));
        rep.error = 1;
        break;
      }
      evo.advance();
      ++rep.generations;
    }
    rep.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    farm.serve_idle(std::chrono::milliseconds(300));  // late duplicates, if any, are counted too
    const auto& c = farm.counters();
    rep.duplicates = c.duplicates;
    rep.stale = c.stale;
    rep.reissued = c.reissued;
    rep.worker_deaths = c.worker_deaths;
    rep.malformed = c.malformed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "farm-load server: %s\n", e.what());
    rep.error = 1;
  }
  rep.vm_hwm_kib = vm_hwm_kib();
  (void)!::write(report_fd, &rep, sizeof rep);
  ::_exit(rep.error);
}

// Simulated workers: `ids` DEALER sockets served by one thread.
struct WorkerCounts {
  std::uint64_t tasks = 0, results = 0, errors = 0;
  std::unordered_map<std::uint64_t, unsigned> seen;  // task id -> times handed to this thread
};

void run_workers(zmq::context_t& ctx, const std::string& endpoint, unsigned first, unsigned count, unsigned capacity,
                 std::atomic<bool>& stop, WorkerCounts& out) {
  std::vector<zmq::socket_t> sockets;
  std::vector<Clock::time_point> last_sent(count, Clock::now());
  for (unsigned i = 0; i < count; ++i) {
    sockets.emplace_back(ctx, zmq::socket_type::dealer);
    auto& s = sockets.back();
    s.set(zmq::sockopt::linger, 0);
    s.connect(endpoint);
    fpb::WorkerMessage hello;
    *hello.mutable_hello() = hinton::wire::make_farm_hello("load/" + std::to_string(first + i), capacity, "point");
    s.send(zmq::buffer(hello.SerializeAsString()), zmq::send_flags::none);
  }
  std::vector<zmq::pollitem_t> items;
  for (auto& s : sockets) items.push_back({s.handle(), 0, ZMQ_POLLIN, 0});
  fpb::ServerMessage in;
  fpb::WorkerMessage result, heartbeat;
  heartbeat.mutable_heartbeat();
  const std::string heartbeat_bytes = heartbeat.SerializeAsString();
  while (!stop.load(std::memory_order_relaxed)) {
    zmq::poll(items.data(), items.size(), std::chrono::milliseconds(50));
    const auto now = Clock::now();
    for (unsigned i = 0; i < count; ++i) {
      if (items[i].revents & ZMQ_POLLIN) {
        zmq::message_t m;
        while (sockets[i].recv(m, zmq::recv_flags::dontwait)) {
          if (!in.ParseFromArray(m.data(), static_cast<int>(m.size()))) {
            ++out.errors;
            continue;
          }
          if (in.has_error()) ++out.errors;
          if (!in.has_task()) continue;
          ++out.tasks;
          ++out.seen[in.task().task_id()];
          auto* r = result.mutable_result();
          r->Clear();
          r->set_task_id(in.task().task_id());
          r->set_attempt(in.task().attempt());
          r->set_status(fpb::OK);
          r->set_fitness(fitness_of(in.task().task_id()));
          r->set_ticks(10);
          sockets[i].send(zmq::buffer(result.SerializeAsString()), zmq::send_flags::none);
          ++out.results;
          last_sent[i] = now;
        }
      }
      if (now - last_sent[i] > std::chrono::milliseconds(500)) {  // heartbeat while idle (server: 1000 ms x 3)
        sockets[i].send(zmq::buffer(heartbeat_bytes), zmq::send_flags::dontwait);
        last_sent[i] = now;
      }
    }
  }
  for (auto& s : sockets) {
    fpb::WorkerMessage bye;
    bye.mutable_goodbye()->set_reason("load test over");
    s.send(zmq::buffer(bye.SerializeAsString()), zmq::send_flags::dontwait);
  }
}

int usage() {
  std::fprintf(stderr, "usage: farm-load [--workers N] [--seconds S] [--capacity C] [--threads T] [--population P]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) return usage();
    const std::string v = argv[++i];
    try {
      if (k == "--workers")
        a.workers = static_cast<unsigned>(std::stoul(v));
      else if (k == "--seconds")
        a.seconds = std::stod(v);
      else if (k == "--capacity")
        a.capacity = static_cast<unsigned>(std::stoul(v));
      else if (k == "--threads")
        a.threads = static_cast<unsigned>(std::stoul(v));
      else if (k == "--population")
        a.population = std::stoul(v);
      else
        return usage();
    } catch (const std::exception&) {
      std::fprintf(stderr, "farm-load: bad value '%s' for %s\n", v.c_str(), k.c_str());
      return usage();
    }
  }
  if (a.workers == 0 || a.threads == 0 || a.capacity == 0 || a.population < 2 || !(a.seconds > 0)) return usage();
  a.threads = std::min(a.threads, a.workers);

  int report[2], endpoint[2];
  if (::pipe(report) != 0 || ::pipe(endpoint) != 0) return std::perror("pipe"), 1;
  const pid_t server = ::fork();
  if (server == 0) {
    ::close(report[0]);
    ::close(endpoint[0]);
    serve(a, report[1], endpoint[1]);
  }
  ::close(report[1]);
  ::close(endpoint[1]);
  std::string ep;
  char c;
  while (::read(endpoint[0], &c, 1) == 1 && c != '\n') ep += c;
  ::close(endpoint[0]);
  if (ep.empty()) {
    std::fprintf(stderr, "farm-load: the server did not start\n");
    return 1;
  }

  zmq::context_t ctx(2);
  std::atomic<bool> stop{false};
  std::vector<WorkerCounts> counts(a.threads);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < a.threads; ++t) {
    const unsigned first = a.workers * t / a.threads, last = a.workers * (t + 1) / a.threads;
    threads.emplace_back(
        [&, t, first, last] { run_workers(ctx, ep, first, last - first, a.capacity, stop, counts[t]); });
  }
  ServerReport rep;
  const bool got = ::read(report[0], &rep, sizeof rep) == static_cast<ssize_t>(sizeof rep);
  stop.store(true);
  for (auto& t : threads) t.join();
  int status = 0;
  ::waitpid(server, &status, 0);
  if (!got || rep.error) {
    std::fprintf(stderr, "farm-load: the server failed\n");
    return 1;
  }

  std::uint64_t handed = 0, handed_twice = 0, answered = 0, worker_errors = 0;
  std::unordered_map<std::uint64_t, unsigned> seen;
  for (auto& w : counts) {
    handed += w.tasks;
    answered += w.results;
    worker_errors += w.errors;
    for (auto [id, n] : w.seen) seen[id] += n;
  }
  for (auto [id, n] : seen) handed_twice += n - 1;
  const std::uint64_t lost = (rep.tasks - rep.accepted) + rep.wrong_fitness;
  const std::uint64_t duplicated = handed_twice + rep.duplicates + rep.stale + rep.refused_by_evolution;

  std::printf("farm-load: %u workers (%u threads, capacity %u), population %zu, %.1f s\n", a.workers, a.threads,
              a.capacity, a.population, rep.seconds);
  std::printf("generations      %llu\n", static_cast<unsigned long long>(rep.generations));
  std::printf("tasks            %llu (%llu handed out, %llu answered)\n", static_cast<unsigned long long>(rep.tasks),
              static_cast<unsigned long long>(handed), static_cast<unsigned long long>(answered));
  std::printf("tasks/s          %.0f\n", static_cast<double>(rep.accepted) / rep.seconds);
  std::printf("server VmHWM     %.1f MiB (the evosun child process)\n", static_cast<double>(rep.vm_hwm_kib) / 1024);
  std::printf("workers VmHWM    %.1f MiB (this process: all simulated workers)\n",
              static_cast<double>(vm_hwm_kib()) / 1024);
  std::printf("reissued         %llu, worker deaths %llu, malformed %llu, worker-side errors %llu\n",
              static_cast<unsigned long long>(rep.reissued), static_cast<unsigned long long>(rep.worker_deaths),
              static_cast<unsigned long long>(rep.malformed), static_cast<unsigned long long>(worker_errors));
  std::printf("lost             %llu\n", static_cast<unsigned long long>(lost));
  std::printf("duplicated       %llu\n", static_cast<unsigned long long>(duplicated));
  return lost == 0 && duplicated == 0 && rep.generations > 0 ? 0 : 1;
}
