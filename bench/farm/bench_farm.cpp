// The farm's overheads, measured side by side in one run:
//  1. dispatch rate: tasks/s through the ledger with trivial workers that answer at once
//     (goal >= 20k tasks/s);
//  2. evaluations/s of the demo's first generation on the Aibo: the farm (2 hinton workers, each
//     driving its own yars server over TCP) divided by the same tasks evaluated in process on the
//     same number of threads (goal >= 0.9). Workers and simulators run as threads of this process
//     here; `isee run` runs them as processes.
//  3. worker scaling: the farm's evaluations/s with 2 workers over 1, and per core (2 workers on 2
//     cores over 1 worker confined to 1 core; goal >= 1.8), and the effect of the workers' capacity;
//  4. cost per evaluation as the population grows (20 / 50 / 200 offspring per leg population,
//     whole generations: ENS3 variation and selection included) and as the network grows (20 /
//     100 / 500 hidden and output neurons, in process): it should grow no faster than the physics
//     and the network step.
// Ratios are medians of three back-to-back pairs: these machines are shared and their speed drifts.
// The last line gives the host's steal time meanwhile (common/host_steal.hpp).
// Usage: bench_farm [tasks-for-dispatch]
#include <sched.h>
#include <sys/resource.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <zmq.hpp>

#include "common/host_steal.hpp"
#include "common/paths.hpp"
#include "common/rng.hpp"
#include "evosun/config/experiment.hpp"
#include "evosun/core/evolution.hpp"
#include "evosun/run/inline_evaluator.hpp"
#include "evosun/run/run_loop.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "hinton/sim/remote_sim_port.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "hinton/wire/farm_worker.hpp"
#include "isee/launch/local_workers.hpp"
#include "yars/load/robot_loader.hpp"
#include "yars/wire/sim_server.hpp"

using Clock = std::chrono::steady_clock;
namespace fpb = isee::farm::v1;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// CPU seconds this process has used so far, all threads.
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

// While alive, this thread and every thread it creates run on the first `cores` CPUs only (0: no
// limit); the farm's threads, ZeroMQ's I/O threads included, inherit it.
class CoreLimit {
 public:
  explicit CoreLimit(unsigned cores) {
    if (cores == 0) return;
    sched_getaffinity(0, sizeof(saved_), &saved_);
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int c = 0, n = 0; c < CPU_SETSIZE && n < static_cast<int>(cores); ++c)
      if (CPU_ISSET(c, &saved_)) {
        CPU_SET(c, &set);
        ++n;
      }
    active_ = sched_setaffinity(0, sizeof(set), &set) == 0;
  }
  ~CoreLimit() {
    if (active_) sched_setaffinity(0, sizeof(saved_), &saved_);
  }
  CoreLimit(const CoreLimit&) = delete;
  CoreLimit& operator=(const CoreLimit&) = delete;

 private:
  cpu_set_t saved_{};
  bool active_ = false;
};

// A worker that answers every task at once with fitness 0.
void trivial_worker(const std::string& endpoint, const std::string& id, std::atomic<bool>& stop) {
  zmq::context_t ctx;
  zmq::socket_t s(ctx, zmq::socket_type::dealer);
  s.set(zmq::sockopt::linger, 0);
  s.connect(endpoint);
  fpb::WorkerMessage hello;
  *hello.mutable_hello() = hinton::wire::make_farm_hello(id, 512, "aibo");
  s.send(zmq::buffer(hello.SerializeAsString()), zmq::send_flags::none);
  fpb::WorkerMessage result;
  result.mutable_result()->set_status(fpb::OK);
  fpb::ServerMessage msg;  // reused, as a worker does: parsing into it keeps its allocations
  while (!stop.load()) {
    zmq::pollitem_t item{s.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(20)) == 0) continue;
    zmq::message_t m;
    while (s.recv(m, zmq::recv_flags::dontwait)) {
      if (!msg.ParseFromArray(m.data(), static_cast<int>(m.size())) || !msg.has_task()) continue;
      result.mutable_result()->set_task_id(msg.task().task_id());
      result.mutable_result()->set_attempt(msg.task().attempt());
      s.send(zmq::buffer(result.SerializeAsString()), zmq::send_flags::none);
    }
  }
}

std::vector<evosun::EvalTask> demo_tasks(const evosun::Experiment& e, std::size_t copies) {
  evosun::Evolution evo(e.evolution, e.seed);
  auto one = evo.tasks();
  std::vector<evosun::EvalTask> out;
  for (std::size_t c = 0; c < copies; ++c)
    for (auto t : one) {
      t.id = out.size() + 1;
      out.push_back(t);
    }
  return out;
}

// Evaluations/s of `tasks` on a farm of `workers` hinton workers, each with its own yars server
// over TCP, all threads of this process; `cores` 0 = all. Batches in flight 0: as isee run picks
// them (in lockstep once the workers fill the cores).
double farm_rate(const evosun::Experiment& experiment, const std::shared_ptr<const yars::RobotModel>& model,
                 const std::vector<evosun::EvalTask>& tasks, unsigned workers, unsigned cores = 0,
                 double* cores_busy = nullptr, unsigned capacity = hinton::wire::kDefaultCapacity,
                 std::size_t in_flight = 0) {
  if (in_flight == 0)
    in_flight = isee::launch::local_in_flight(workers, cores > 0 ? cores : isee::launch::usable_cores());
  const CoreLimit limit(cores);
  std::vector<std::unique_ptr<yars::wire::SimServer>> sims;
  std::vector<std::thread> sim_threads, worker_threads;
  std::atomic<bool> stop{false};
  evosun::FarmOptions o;
  o.min_workers = workers;
  evosun::FarmEvaluator farm(o, experiment.evaluation);
  for (unsigned i = 0; i < workers; ++i) {
    yars::wire::ServerOptions so;
    so.bind = "tcp://127.0.0.1:*";
    sims.push_back(std::make_unique<yars::wire::SimServer>(model, so));
    sim_threads.emplace_back([s = sims.back().get()] { s->run(); });
  }
  for (unsigned i = 0; i < workers; ++i)
    worker_threads.emplace_back([&, i] {
      hinton::RemoteSimPort port(sims[i]->endpoint());
      hinton::wire::WorkerOptions wo;
      wo.server = farm.endpoint();
      wo.worker_id = "bench/" + std::to_string(i);
      wo.capacity = capacity;
      wo.in_flight = in_flight;
      hinton::wire::FarmWorker worker(wo, port);
      worker.run([&] { return stop.load(); });
    });
  farm.evaluate(std::vector<evosun::EvalTask>{});  // waits for the workers to join
  const auto t0 = Clock::now();
  const double cpu0 = process_cpu_s();
  farm.evaluate(tasks);
  const double wall = seconds_since(t0);
  if (cores_busy) *cores_busy = (process_cpu_s() - cpu0) / wall;
  const double rate = static_cast<double>(tasks.size()) / wall;
  stop.store(true);
  for (auto& t : worker_threads) t.join();
  for (auto& s : sims) s->stop();
  for (auto& t : sim_threads) t.join();
  return rate;
}

double inline_rate(const evosun::Experiment& experiment, const std::shared_ptr<const yars::RobotModel>& model,
                   const std::vector<evosun::EvalTask>& tasks, unsigned threads) {
  hinton::LocalSimPort port(model, threads);
  evosun::InlineEvaluator inline_eval(port, experiment.evaluation);
  const auto t0 = Clock::now();
  inline_eval.evaluate(tasks);
  return static_cast<double>(tasks.size()) / seconds_since(t0);
}

// The median of `pairs` ratios a()/b(), each pair measured back to back, in turn a first and b
// first, so that a machine speeding up or slowing down during the run favours neither.
double median_ratio(const std::function<double()>& a, const std::function<double()>& b, double* a_rate = nullptr,
                    double* b_rate = nullptr, int pairs = 3) {
  std::vector<double> r, ra, rb;
  for (int k = 0; k < pairs; ++k) {
    if (k % 2 == 0) {
      ra.push_back(a());
      rb.push_back(b());
    } else {
      rb.push_back(b());
      ra.push_back(a());
    }
    r.push_back(ra.back() / rb.back());
  }
  if (a_rate) *a_rate = median(ra);
  if (b_rate) *b_rate = median(rb);
  return median(r);
}

// A random network of `size` hidden and output neurons on the Aibo's sensors and motors, about
// five synapses per hidden neuron (an evolved gait has 4). The outputs get no synapse, so every
// network stands the robot still: the physics is the same for every size and the difference in
// cost is the network step alone.
evosun::Genome random_net(const yars::RobotDescription& d, std::size_t size, std::uint64_t seed) {
  isee::Rng rng(seed);
  evosun::Genome n;
  std::uint32_t id = 0;
  for (const auto& c : d.sensors) n.neurons.push_back({id++, hinton::Role::Input, 0.0, c.name, ""});
  const std::uint32_t first = id;
  for (const auto& c : d.motors) n.neurons.push_back({id++, hinton::Role::Output, 0.0, c.name, ""});
  while (n.neurons.size() < d.sensors.size() + size) n.neurons.push_back({id++, hinton::Role::Hidden, 0.0, "", ""});
  for (std::uint32_t t = first + static_cast<std::uint32_t>(d.motors.size()); t < id; ++t)
    for (int k = 0; k < 5; ++k)
      n.synapses.push_back({static_cast<std::uint32_t>(rng.uniform() * id), t, rng.uniform(-0.5, 0.5)});
  std::sort(n.synapses.begin(), n.synapses.end(), [](const auto& a, const auto& b) {
    return std::pair{a.source, a.target} < std::pair{b.source, b.target};
  });
  n.synapses.erase(
      std::unique(n.synapses.begin(), n.synapses.end(),
                  [](const auto& a, const auto& b) { return a.source == b.source && a.target == b.target; }),
      n.synapses.end());
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n_dispatch = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 20000;
  const auto experiment = evosun::load_experiment(isee::resolve_data_file("experiments/demo.yaml"));
  const auto cpu_at_start = isee::read_cpu_times();

  // 1. Dispatch rate, the median of three runs.
  std::vector<double> dispatch;
  std::size_t dispatched = 0;
  for (int round = 0; round < 3; ++round) {
    evosun::FarmOptions o;
    o.min_workers = 2;
    evosun::FarmEvaluator farm(o, experiment.evaluation);
    std::atomic<bool> stop{false};
    std::thread w1(trivial_worker, farm.endpoint(), "t1", std::ref(stop));
    std::thread w2(trivial_worker, farm.endpoint(), "t2", std::ref(stop));
    farm.evaluate(std::vector<evosun::EvalTask>{});  // waits for both to join
    const auto tasks = demo_tasks(experiment, n_dispatch / 35 + 1);
    const auto t0 = Clock::now();
    farm.evaluate(tasks);
    dispatch.push_back(static_cast<double>(tasks.size()) / seconds_since(t0));
    dispatched = tasks.size();
    stop.store(true);
    w1.join();
    w2.join();
  }
  std::sort(dispatch.begin(), dispatch.end());
  std::printf("dispatch: %zu tasks, %.0f tasks/s (median of 3; goal >= 50000), 2 trivial workers\n", dispatched,
              dispatch[1]);

  // 2. Farm versus in process on the same number of cores.
  const unsigned threads = 2;
  const auto tasks = demo_tasks(experiment, 2);
  auto model = yars::load_robot(experiment.robot);
  double in_rate = 0, f_rate = 0;
  const double farm_ratio =
      median_ratio([&] { return farm_rate(experiment, model, tasks, threads); },
                   [&] { return inline_rate(experiment, model, tasks, threads); }, &f_rate, &in_rate);
  std::printf(
      "demo evaluations: in process %.1f eval/s, farm %.1f eval/s, ratio %.3f (goal >= 0.9), %u cores, %zu tasks\n",
      in_rate, f_rate, farm_ratio, threads, tasks.size());

  // 3. Worker scaling. One worker alone is not one core's worth: with batches in flight its yars
  // server steps one batch while its hinton computes the networks of another, so it keeps more
  // than one core busy and 2 workers on 2 cores can never be twice as fast as it. The line "per
  // core" therefore also confines the one worker (server, hinton, yars and ZeroMQ's threads) to
  // one core: twice the cores, twice the workers.
  // Five pairs over twice the tasks of line 2: this machine's speed varies from minute to minute.
  const auto scaling_tasks = demo_tasks(experiment, 4);
  // Workers as isee run starts them unless a lever says otherwise: in lockstep once they fill the
  // cores (in_flight 0: launch::local_in_flight).
  auto rate_busy = [&](unsigned workers, unsigned cores, std::vector<double>& busy,
                       unsigned capacity = hinton::wire::kDefaultCapacity, std::size_t in_flight = 0) {
    double b = 0;
    const double rate = farm_rate(experiment, model, scaling_tasks, workers, cores, &b, capacity, in_flight);
    busy.push_back(b);
    return rate;
  };
  double one = 0, two = 0;
  std::vector<double> one_busy, two_busy;
  const double scaling =
      median_ratio([&] { return rate_busy(2, 0, two_busy); }, [&] { return rate_busy(1, 0, one_busy); }, &two, &one, 5);
  std::printf(
      "worker scaling: 1 worker %.1f eval/s (%.2f cores busy), 2 workers %.1f eval/s (%.2f cores busy), ratio %.3f, "
      "%zu tasks\n",
      one, median(one_busy), two, median(two_busy), scaling, scaling_tasks.size());
  double one_core = 0, two_cores = 0;
  std::vector<double> confined_busy, spread_busy;
  const double per_core = median_ratio([&] { return rate_busy(2, 2, spread_busy); },
                                       [&] { return rate_busy(1, 1, confined_busy); }, &two_cores, &one_core, 5);
  std::printf(
      "worker scaling per core: 1 worker on 1 core %.1f eval/s (%.2f cores busy), 2 workers on 2 cores %.1f eval/s "
      "(%.2f cores busy), ratio %.3f (goal >= 1.8)\n",
      one_core, median(confined_busy), two_cores, median(spread_busy), per_core);
  // The capacity lever: with 140 tasks, workers of capacity 64 leave 12 to start late, as a tail
  // that one worker runs while the other waits; 128 (the default) holds a worker's whole share.
  std::vector<double> small_busy, large_busy;
  double small_rate = 0, large_rate = 0;
  const double lever = median_ratio([&] { return rate_busy(2, 0, large_busy, 128); },
                                    [&] { return rate_busy(2, 0, small_busy, 64); }, &large_rate, &small_rate, 5);
  std::printf(
      "capacity lever, 2 workers: capacity 64 %.1f eval/s (%.2f cores busy), capacity 128 %.1f eval/s (%.2f cores "
      "busy), ratio %.3f\n",
      small_rate, median(small_busy), large_rate, median(large_busy), lever);
  // The in-flight lever: batches in flight overlap a worker's hinton with its yars, which a lone
  // worker needs to keep more than one core busy; with a worker on every core they only split
  // each tick into more, smaller messages (isee run then starts its workers in lockstep).
  for (unsigned workers : {1u, 2u})
    for (std::size_t fewer : {std::size_t{2}, std::size_t{1}}) {
      std::vector<double> fewer_busy, four_busy;
      double fewer_rate = 0, four_rate = 0;
      const double lever =
          median_ratio([&] { return rate_busy(workers, 0, fewer_busy, hinton::wire::kDefaultCapacity, fewer); },
                       [&] { return rate_busy(workers, 0, four_busy, hinton::wire::kDefaultCapacity, 4); }, &fewer_rate,
                       &four_rate, 5);
      std::printf(
          "in-flight lever, %u worker(s): 4 in flight %.1f eval/s (%.2f cores busy), %s %.1f eval/s (%.2f "
          "cores busy), ratio %.3f\n",
          workers, four_rate, median(four_busy), fewer == 1 ? "lockstep" : "2 in flight", fewer_rate,
          median(fewer_busy), lever);
    }

  // 4a. Population size: whole generations (ENS3 included) of 100-tick episodes, in process.
  double per_eval_20 = 0;
  for (unsigned size : {20u, 50u, 200u}) {
    auto e = experiment;
    e.evaluation.steps = 100;
    for (auto& pop : e.evolution.populations)
      if (pop.params.freeze == evosun::Freeze::None) {
        pop.params.target_size = size;
        pop.params.max_size = 4 * size;
      }
    hinton::LocalSimPort port(model, threads);
    evosun::InlineEvaluator eval(port, e.evaluation);
    evosun::Evolution evo(e.evolution, e.seed);
    const auto combining = evosun::trial_combining(e);
    evosun::run_generation(evo, eval, combining);  // grow to the size first
    std::size_t evaluations = 0;
    const auto t0 = Clock::now();
    for (int g = 0; g < 2; ++g) {
      evaluations += evo.tasks().size();
      evosun::run_generation(evo, eval, combining);
    }
    const double per_eval = seconds_since(t0) / static_cast<double>(evaluations);
    if (size == 20) per_eval_20 = per_eval;
    std::printf("population %3u: %zu evaluations in 2 generations, %.2f ms each, x%.2f of population 20\n", size,
                evaluations, 1e3 * per_eval, per_eval / per_eval_20);
  }

  // 4b. Network size: random networks on the Aibo for 200 ticks, in process on one thread; the
  // physics alone is the rate of a network of outputs only.
  const auto description = yars::describe(*model);
  auto net_rate = [&](std::size_t size) {
    std::vector<evosun::EvalTask> net_tasks;
    for (std::uint64_t i = 0; i < 16; ++i) {
      evosun::EvalTask t;
      t.id = i + 1;
      t.seed = i + 1;
      evosun::Genome net = size == 0 ? evosun::Genome{} : random_net(description, size, i + 1);
      if (size == 0)
        for (const auto& c : description.motors)
          net.neurons.push_back(
              {static_cast<std::uint32_t>(net.neurons.size()), hinton::Role::Output, 0.0, c.name, ""});
      t.network = net;
      net_tasks.push_back(t);
    }
    auto e = experiment;
    e.evaluation.steps = 200;
    return inline_rate(e, model, net_tasks, 1) * 200.0;  // ticks/s
  };
  for (std::size_t size : {std::size_t{20}, std::size_t{100}, std::size_t{500}}) {
    double rate = 0, physics = 0;
    const double ratio = median_ratio([&] { return net_rate(size); }, [&] { return net_rate(0); }, &rate, &physics);
    std::printf("network %3zu neurons: %.0f ticks/s, %.3f of the physics alone (%.0f ticks/s)\n", size, rate, ratio,
                physics);
  }
  std::printf("%s\n", isee::steal_verdict(isee::steal_share(cpu_at_start, isee::read_cpu_times())).c_str());
  return 0;
}
