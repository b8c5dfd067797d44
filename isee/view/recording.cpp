#include "isee/view/recording.hpp"

#include <stdexcept>

#include "common/input_error.hpp"
#include "hinton/sim/local_sim_port.hpp"

namespace isee::view {

Recording record_episode(std::shared_ptr<const yars::RobotModel> model, const hinton::EvalTask& task,
                         const std::string& env) {
  if (task.spec.trial_seeds.size() != 1) throw std::invalid_argument("a replay records exactly one trial");
  Recording rec;
  rec.model = model;
  rec.env = env;
  rec.seed = task.spec.trial_seeds[0];
  hinton::LocalSimPort port(model, 1);
  rec.layout = port.layout();
  rec.barriers = yars::barrier_boxes(yars::episode_spec(task.spec.sim, rec.seed, task.spec.steps).environment);
  // Poses arrive from the port after each reset/step, the trace right after from the evaluator;
  // both carry the observation's step, which indexes the tick.
  port.set_observer([&](std::uint64_t, const yars::Episode& episode) {
    const auto step = episode.observation().step;
    if (rec.poses.size() <= step) rec.poses.resize(step + 1);
    rec.poses[step] = episode.body_poses();
  });
  hinton::EvaluateOptions options;
  options.trace = [&](const hinton::TraceTick& tick) {
    const auto step = tick.observation.step;
    if (rec.t.size() <= step) {
      rec.t.resize(step + 1);
      rec.observables.resize(step + 1);
      rec.motors.resize(step + 1);
      rec.neuron_outputs.resize(step + 1);
    }
    rec.t[step] = tick.observation.t;
    rec.observables[step] = tick.observation.observables;
    rec.motors[step].assign(tick.motors.begin(), tick.motors.end());
    rec.neuron_outputs[step].assign(tick.neuron_outputs.begin(), tick.neuron_outputs.end());
    if (rec.neuron_ids.empty()) rec.neuron_ids.assign(tick.neuron_ids.begin(), tick.neuron_ids.end());
  };
  const std::vector<hinton::EvalTask> tasks{task};
  const auto result = hinton::evaluate(tasks, port, options).at(0);
  if (result.status == hinton::EvalStatus::Error) throw InputError(result.error);
  rec.status = std::string(hinton::eval_status_name(result.status));
  // The last step's pose exists only if the episode produced its observation (always, unless it
  // erred); keep the two series the same length.
  const std::size_t n = std::min(rec.t.size(), rec.poses.size());
  rec.t.resize(n);
  rec.poses.resize(n);
  rec.observables.resize(n);
  rec.motors.resize(n);
  rec.neuron_outputs.resize(n);
  return rec;
}

}  // namespace isee::view
