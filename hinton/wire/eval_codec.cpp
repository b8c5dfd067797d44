#include "hinton/wire/eval_codec.hpp"

#include <cmath>
#include <stdexcept>

#include "hinton/io/net_proto.hpp"

namespace hinton::wire {
namespace {

namespace spb = isee::sim::v1;

fpb::FitnessTerm::Kind to_wire(TermKind k) {
  switch (k) {
    case TermKind::Sum: return fpb::FitnessTerm::SUM;
    case TermKind::SumOfSquares: return fpb::FitnessTerm::SUM_OF_SQUARES;
    case TermKind::SignedSquareSum: return fpb::FitnessTerm::SIGNED_SQUARE_SUM;
    case TermKind::Final: return fpb::FitnessTerm::FINAL;
    case TermKind::Mean: return fpb::FitnessTerm::MEAN;
    case TermKind::DirectionChanges: return fpb::FitnessTerm::DIRECTION_CHANGES;
  }
  return fpb::FitnessTerm::KIND_UNSPECIFIED;
}

TermKind from_wire(fpb::FitnessTerm::Kind k, int index) {
  switch (k) {
    case fpb::FitnessTerm::SUM: return TermKind::Sum;
    case fpb::FitnessTerm::SUM_OF_SQUARES: return TermKind::SumOfSquares;
    case fpb::FitnessTerm::SIGNED_SQUARE_SUM: return TermKind::SignedSquareSum;
    case fpb::FitnessTerm::FINAL: return TermKind::Final;
    case fpb::FitnessTerm::MEAN: return TermKind::Mean;
    case fpb::FitnessTerm::DIRECTION_CHANGES: return TermKind::DirectionChanges;
    default: throw std::invalid_argument("spec.terms[" + std::to_string(index) + "].kind is unknown");
  }
}

double finite(double v, const char* field) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(field) + " is not finite");
  return v;
}

}  // namespace

void encode(const SimSettings& sim, spb::Environment& env, spb::Randomization& rand) {
  env.set_terrain(sim.terrain == SimSettings::Terrain::Barriers ? spb::Environment::BARRIERS : spb::Environment::FLAT);
  if (sim.barrier_height_m) env.set_barrier_height_m(*sim.barrier_height_m);
  if (sim.barrier_depth_m) env.set_barrier_depth_m(*sim.barrier_depth_m);
  if (sim.barrier_spacing_m) env.set_barrier_spacing_m(*sim.barrier_spacing_m);
  if (sim.barrier_count) env.set_barrier_count(*sim.barrier_count);
  if (sim.barrier_first_x_m) env.set_barrier_first_x_m(*sim.barrier_first_x_m);
  rand.set_body_mass(sim.rand_body_mass);
  rand.set_motor_strength(sim.rand_motor_strength);
  rand.set_ground_friction(sim.rand_ground_friction);
  rand.set_start_position_m(sim.rand_start_position_m);
  rand.set_start_yaw_rad(sim.rand_start_yaw_rad);
  rand.set_start_joint_rad(sim.rand_start_joint_rad);
}

void encode(const EvalSpec& s, fpb::EvalSpec& out) {
  out.set_steps(s.steps);
  out.set_warmup_steps(s.warmup_steps);
  out.set_trials(static_cast<std::uint32_t>(s.trial_seeds.size()));
  out.set_combine(s.combine == Combine::Sum ? fpb::EvalSpec::SUM : fpb::EvalSpec::MEAN);
  for (auto seed : s.trial_seeds) out.add_trial_seeds(seed);
  for (const auto& t : s.terms) {
    auto* w = out.add_terms();
    w->set_kind(to_wire(t.kind));
    w->set_channel(t.channel);
    w->set_weight(t.weight);
    w->set_name(t.name);
    w->set_deadband(t.deadband);
  }
  const auto& sim = s.sim;
  encode(sim, *out.mutable_environment(), *out.mutable_randomization());
  if (sim.sensor_noise) out.set_sensor_noise(*sim.sensor_noise);
  if (sim.contact_sensors) out.set_contact_sensors(*sim.contact_sensors);
  if (sim.substeps) out.set_substeps(*sim.substeps);
  if (sim.fall_min_height_m) out.set_fall_min_height_m(*sim.fall_min_height_m);
  if (sim.fall_max_tilt_rad) out.set_fall_max_tilt_rad(*sim.fall_max_tilt_rad);
  out.set_net_updates_per_tick(s.net_updates_per_tick);
}

EvalSpec decode(const fpb::EvalSpec& w) {
  EvalSpec s;
  s.steps = w.steps();
  s.warmup_steps = w.warmup_steps();
  s.combine = w.combine() == fpb::EvalSpec::SUM ? Combine::Sum : Combine::Mean;
  s.trial_seeds.assign(w.trial_seeds().begin(), w.trial_seeds().end());
  if (w.trials() != 0 && w.trials() != static_cast<std::uint32_t>(w.trial_seeds_size()))
    throw std::invalid_argument("spec.trials = " + std::to_string(w.trials()) + " but " +
                                std::to_string(w.trial_seeds_size()) + " trial seeds");
  for (int i = 0; i < w.terms_size(); ++i) {
    const auto& t = w.terms(i);
    s.terms.push_back(FitnessTerm{from_wire(t.kind(), i), t.channel(), finite(t.weight(), "spec.terms.weight"),
                                  t.name(), finite(t.deadband(), "spec.terms.deadband")});
  }
  auto& sim = s.sim;
  const auto& env = w.environment();
  if (env.terrain() == spb::Environment::BARRIERS)
    sim.terrain = SimSettings::Terrain::Barriers;
  else if (env.terrain() == spb::Environment::FLAT || env.terrain() == spb::Environment::TERRAIN_UNSPECIFIED)
    sim.terrain = SimSettings::Terrain::Flat;
  else
    throw std::invalid_argument("spec.environment.terrain is unknown");
  if (env.has_barrier_height_m()) sim.barrier_height_m = finite(env.barrier_height_m(), "barrier_height_m");
  if (env.has_barrier_depth_m()) sim.barrier_depth_m = finite(env.barrier_depth_m(), "barrier_depth_m");
  if (env.has_barrier_spacing_m()) sim.barrier_spacing_m = finite(env.barrier_spacing_m(), "barrier_spacing_m");
  if (env.has_barrier_count()) sim.barrier_count = env.barrier_count();
  if (env.has_barrier_first_x_m()) sim.barrier_first_x_m = finite(env.barrier_first_x_m(), "barrier_first_x_m");
  const auto& r = w.randomization();
  sim.rand_body_mass = finite(r.body_mass(), "randomization.body_mass");
  sim.rand_motor_strength = finite(r.motor_strength(), "randomization.motor_strength");
  sim.rand_ground_friction = finite(r.ground_friction(), "randomization.ground_friction");
  sim.rand_start_position_m = finite(r.start_position_m(), "randomization.start_position_m");
  sim.rand_start_yaw_rad = finite(r.start_yaw_rad(), "randomization.start_yaw_rad");
  sim.rand_start_joint_rad = finite(r.start_joint_rad(), "randomization.start_joint_rad");
  if (w.has_sensor_noise()) sim.sensor_noise = finite(w.sensor_noise(), "sensor_noise");
  if (w.has_contact_sensors()) sim.contact_sensors = w.contact_sensors();
  if (w.has_substeps()) sim.substeps = w.substeps();
  if (w.has_fall_min_height_m()) sim.fall_min_height_m = finite(w.fall_min_height_m(), "fall_min_height_m");
  if (w.has_fall_max_tilt_rad()) sim.fall_max_tilt_rad = finite(w.fall_max_tilt_rad(), "fall_max_tilt_rad");
  s.net_updates_per_tick = w.net_updates_per_tick() == 0 ? 1 : w.net_updates_per_tick();
  if (auto errors = validation_errors(s); !errors.empty()) throw std::invalid_argument("spec: " + errors.front());
  return s;
}

void encode(const EvalTask& t, fpb::Task& out) {
  out.set_task_id(t.task_id);
  *out.mutable_network() = hinton::to_proto(t.network);
  encode(t.spec, *out.mutable_spec());
}

EvalTask decode(const fpb::Task& w) {
  EvalTask t;
  t.task_id = w.task_id();
  t.network = hinton::to_spec(w.network(), "task " + std::to_string(w.task_id()) + " network");
  t.spec = decode(w.spec());
  return t;
}

void encode(const EvalResult& r, fpb::Result& out) {
  out.set_task_id(r.task_id);
  out.set_fitness(r.fitness);
  for (const auto& t : r.terms) {
    auto* v = out.add_terms();
    v->set_name(t.name);
    v->set_value(t.value);
  }
  switch (r.status) {
    case EvalStatus::Ok: out.set_status(fpb::OK); break;
    case EvalStatus::Fell: out.set_status(fpb::FELL); break;
    case EvalStatus::Aborted: out.set_status(fpb::ABORTED); break;
    case EvalStatus::Error: out.set_status(fpb::ERROR); break;
  }
  out.set_ticks(r.ticks);
  out.set_wall_time_s(r.wall_time_s);
  out.set_text(r.error);
}

EvalResult decode(const fpb::Result& w) {
  EvalResult r;
  r.task_id = w.task_id();
  switch (w.status()) {
    case fpb::OK: r.status = EvalStatus::Ok; break;
    case fpb::FELL: r.status = EvalStatus::Fell; break;
    case fpb::ABORTED: r.status = EvalStatus::Aborted; break;
    case fpb::ERROR: r.status = EvalStatus::Error; break;
    default: throw std::invalid_argument("result.status is unknown");
  }
  if (r.status == EvalStatus::Ok || r.status == EvalStatus::Fell) r.fitness = finite(w.fitness(), "result.fitness");
  for (const auto& t : w.terms()) r.terms.push_back(TermResult{t.name(), t.value()});
  r.ticks = w.ticks();
  r.wall_time_s = w.wall_time_s();
  r.error = w.text();
  return r;
}

fpb::Hello make_farm_hello(const std::string& worker_id, unsigned capacity, const std::string& robot) {
  fpb::Hello h;
  h.set_protocol(kFarmProtocol);
  h.set_major(kFarmMajor);
  h.set_minor(kFarmMinor);
  h.set_worker_id(worker_id);
  h.set_capacity(capacity);
  h.set_robot(robot);
  return h;
}

}  // namespace hinton::wire
