// The farm's overheads, measured side by side in one run:
//  1. dispatch rate: tasks/s through the ledger with trivial workers that answer at once
//     (goal >= 20k tasks/s);
//  2. evaluations/s of the demo's first generation on the Aibo: the farm (2 hinton workers, each
//     driving its own yars server over TCP) divided by the same tasks evaluated in process on the
//     same number of threads (goal >= 0.9). Workers and simulators run as threads of this process
//     here; `isee run` runs them as processes.
// Usage: bench_farm [tasks-for-dispatch]
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <zmq.hpp>

#include "common/paths.hpp"
#include "evosun/config/experiment.hpp"
#include "evosun/core/evolution.hpp"
#include "evosun/run/inline_evaluator.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "hinton/sim/remote_sim_port.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "hinton/wire/farm_worker.hpp"
#include "yars/load/robot_loader.hpp"
#include "yars/wire/sim_server.hpp"

using Clock = std::chrono::steady_clock;
namespace fpb = isee::farm::v1;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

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
  while (!stop.load()) {
    zmq::pollitem_t item{s.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(20)) == 0) continue;
    zmq::message_t m;
    while (s.recv(m, zmq::recv_flags::dontwait)) {
      fpb::ServerMessage msg;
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

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n_dispatch = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 20000;
  const auto experiment = evosun::load_experiment(isee::resolve_data_file("experiments/demo.yaml"));

  // 1. Dispatch rate.
  {
    evosun::FarmOptions o;
    evosun::FarmEvaluator farm(o, experiment.evaluation);
    std::atomic<bool> stop{false};
    std::thread w1(trivial_worker, farm.endpoint(), "t1", std::ref(stop));
    std::thread w2(trivial_worker, farm.endpoint(), "t2", std::ref(stop));
    farm.serve_idle(std::chrono::milliseconds(200));
    const auto tasks = demo_tasks(experiment, n_dispatch / 35 + 1);
    const auto t0 = Clock::now();
    farm.evaluate(tasks);
    const double dt = seconds_since(t0);
    stop.store(true);
    w1.join();
    w2.join();
    std::printf("dispatch: %zu tasks in %.3f s = %.0f tasks/s (goal >= 20000), 2 trivial workers\n", tasks.size(), dt,
                static_cast<double>(tasks.size()) / dt);
  }

  // 2. Farm versus in process on the same number of cores.
  const unsigned threads = 2;
  const auto tasks = demo_tasks(experiment, 2);
  auto model = yars::load_robot(experiment.robot);
  double inline_rate = 0;
  {
    hinton::LocalSimPort port(model, threads);
    evosun::InlineEvaluator inline_eval(port, experiment.evaluation);
    const auto t0 = Clock::now();
    inline_eval.evaluate(tasks);
    inline_rate = static_cast<double>(tasks.size()) / seconds_since(t0);
  }
  double farm_rate = 0;
  {
    std::vector<std::unique_ptr<yars::wire::SimServer>> sims;
    std::vector<std::thread> sim_threads, worker_threads;
    std::atomic<bool> stop{false};
    evosun::FarmOptions o;
    evosun::FarmEvaluator farm(o, experiment.evaluation);
    for (unsigned i = 0; i < threads; ++i) {
      yars::wire::ServerOptions so;
      so.bind = "tcp://127.0.0.1:*";
      sims.push_back(std::make_unique<yars::wire::SimServer>(model, so));
      sim_threads.emplace_back([s = sims.back().get()] { s->run(); });
    }
    for (unsigned i = 0; i < threads; ++i)
      worker_threads.emplace_back([&, i] {
        hinton::RemoteSimPort port(sims[i]->endpoint());
        hinton::wire::WorkerOptions wo;
        wo.server = farm.endpoint();
        wo.worker_id = "bench/" + std::to_string(i);
        wo.capacity = 64;
        hinton::wire::FarmWorker worker(wo, port);
        worker.run([&] { return stop.load(); });
      });
    farm.serve_idle(std::chrono::milliseconds(300));
    const auto t0 = Clock::now();
    farm.evaluate(tasks);
    farm_rate = static_cast<double>(tasks.size()) / seconds_since(t0);
    stop.store(true);
    for (auto& t : worker_threads) t.join();
    for (auto& s : sims) s->stop();
    for (auto& t : sim_threads) t.join();
  }
  std::printf(
      "demo evaluations: in process %.1f eval/s, farm %.1f eval/s, ratio %.3f (goal >= 0.9), %u cores, %zu tasks\n",
      inline_rate, farm_rate, farm_rate / inline_rate, threads, tasks.size());
  return 0;
}
