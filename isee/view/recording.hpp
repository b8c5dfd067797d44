#pragma once
// A replay recording: one episode of a controller on a robot, every tick's body poses (what a 3-D
// view needs) next to the closed loop's trace (observables, motor commands, neuron outputs). Made
// in process with the same task as `hinton eval --seed N` / `isee speed`, so the replay shows the
// very episode those commands measure.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"
#include "hinton/eval/evaluate.hpp"
#include "yars/core/episode.hpp"
#include "yars/core/robot_model.hpp"

namespace isee::view {

struct Recording {
  std::shared_ptr<const yars::RobotModel> model;
  std::vector<yars::StaticBox> barriers;
  hinton::SimLayout layout;
  std::string env;  // flat | barriers
  std::uint64_t seed = 0;
  std::string status;  // ok | fell (hinton::eval_status_name)
  // Per recorded tick k (observation step k, t = k * control period), k = 0 is the start pose.
  std::vector<double> t;
  std::vector<std::vector<yars::BodyPose>> poses;   // [tick][body]
  std::vector<std::vector<double>> observables;     // [tick][layout.observables]
  std::vector<std::vector<double>> motors;          // [tick][layout.motors]: the commands that led to it
  std::vector<std::uint32_t> neuron_ids;            // ascending
  std::vector<std::vector<double>> neuron_outputs;  // [tick][neuron_ids]
};

// Runs `task` (one trial) on `model` in process and records it. Throws isee::InputError when the
// network cannot run on the robot (the evaluator's message).
Recording record_episode(std::shared_ptr<const yars::RobotModel> model, const hinton::EvalTask& task,
                         const std::string& env);

}  // namespace isee::view
