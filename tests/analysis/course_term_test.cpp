// The course_speed fitness term (what isee tune scores, in process and on farm workers) measures
// what isee speed measures from the trajectory (isee::analysis::measure_course).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "hinton/eval/evaluate.hpp"
#include "hinton/eval/gait_settings.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/analysis/speed.hpp"
#include "yars/load/robot_loader.hpp"

TEST_CASE("course_speed on the evolved gait equals the course measured from its trajectory", "[analysis][course]") {
  const auto net = hinton::load_net_file(std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json");
  const auto gait = hinton::read_gait_settings(net);  // the conditions the file was made for, as isee speed
  hinton::LocalSimPort port(yars::load_robot("aibo"), 1);
  const double dt = port.layout().control_period_s;
  const double flying = 3.0, distance = 1.0;
  const auto first = static_cast<std::uint32_t>(std::ceil(flying / dt - 1e-9));  // the first tick at t >= 3 s
  std::vector<hinton::EvalTask> tasks;
  for (std::uint64_t seed : {1, 2, 3}) {
    hinton::EvalTask t;
    t.task_id = seed;
    t.network = net;
    t.spec.steps = first + 1000;
    t.spec.warmup_steps = first - 1;
    t.spec.trial_seeds = {seed};
    t.spec.sim.rand_body_mass = 0.1;  // a different walk per seed
    hinton::apply_gait_settings(gait, t.spec.sim);
    if (gait.net_updates_per_tick) t.spec.net_updates_per_tick = *gait.net_updates_per_tick;
    t.spec.terms = {{hinton::TermKind::CourseSpeed, "x", 1.0, "", 0.0, distance}};
    tasks.push_back(t);
  }
  const std::size_t ix = hinton::observable_index(port.layout().observables, "x"),
                    iy = hinton::observable_index(port.layout().observables, "y"),
                    iyaw = hinton::observable_index(port.layout().observables, "yaw");
  std::map<std::uint64_t, std::vector<isee::analysis::Pose>> paths;
  hinton::EvaluateOptions opt;
  opt.trace = [&](const hinton::TraceTick& tick) {
    const auto& v = tick.observation.observables;
    paths[tick.task_id].push_back({tick.observation.t, v[ix], v[iy], v[iyaw]});
  };
  const auto results = hinton::evaluate(tasks, port, opt);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    INFO("seed " << tasks[i].task_id << " status " << hinton::eval_status_name(results[i].status));
    REQUIRE(results[i].status == hinton::EvalStatus::Ok);
    const auto course = isee::analysis::measure_course(paths[tasks[i].task_id], {flying, distance});
    REQUIRE(course.reached);
    CHECK(course.speed_cm_s > 30);  // it walks
    CHECK(results[i].terms.at(0).value == Approx(course.speed_cm_s).epsilon(1e-9));
  }
}
