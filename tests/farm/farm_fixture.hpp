#pragma once
// A small farm in one process: a FarmEvaluator and FarmWorker threads over FakeSim, plus an
// Evolution of a one-population experiment on the fake point robot.
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include "evosun/run/inline_evaluator.hpp"
#include "evosun/run/run_loop.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "hinton/wire/farm_worker.hpp"
#include "tests/eval/fake_sim.hpp"

namespace farmtest {

inline evosun::EvolutionConfig point_config() {
  evosun::EvolutionConfig c;
  evosun::PopulationSetup p;
  p.name = "point";
  p.params = evosun::default_ens3_params();
  p.params.target_size = 12;
  p.params.cost_neuron = 0;
  p.params.cost_synapse = 0;
  hinton::NetSpec empty;
  empty.neurons.push_back({0, hinton::Role::Input, 0.0, "x.sense", ""});
  empty.neurons.push_back({1, hinton::Role::Output, 0.0, "v.cmd", ""});
  p.start.push_back(empty);
  c.populations.push_back(p);
  c.trials = 2;
  return c;
}

inline hinton::EvalSpec point_spec() {
  hinton::EvalSpec s;
  s.steps = 20;
  return s;
}

inline evosun::FarmOptions fast_options() {
  evosun::FarmOptions o;
  o.robot = "point";
  o.run_id = "test";
  o.heartbeat = std::chrono::milliseconds(100);
  o.liveness = 3;
  return o;
}

// A FarmWorker on its own thread with its own FakeSim.
class WorkerThread {
 public:
  WorkerThread(const std::string& server, const std::string& id, unsigned capacity = 8) {
    hinton::wire::WorkerOptions o;
    o.server = server;
    o.worker_id = id;
    o.capacity = capacity;
    o.heartbeat = std::chrono::milliseconds(100);
    thread_ = std::thread([this, o] {
      evaltest::FakeSim sim;
      hinton::wire::FarmWorker worker(o, sim);
      worker.run([this] { return stop_.load(); });
    });
  }
  ~WorkerThread() {
    stop_.store(true);
    thread_.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace farmtest
