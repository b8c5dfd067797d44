#include "hinton/wire/eval_codec.hpp"

#include <cmath>
#include <stdexcept>

#include "hinton/io/net_proto.hpp"
#include "proto/settings_codec.hpp"

namespace hinton::wire {
namespace {

fpb::FitnessTerm::Kind to_wire(TermKind k) {
  switch (k) {
    case TermKind::Sum: return fpb::FitnessTerm::SUM;
    case TermKind::SumOfSquares: return fpb::FitnessTerm::SUM_OF_SQUARES;
    case TermKind::SignedSquareSum: return fpb::FitnessTerm::SIGNED_SQUARE_SUM;
    case TermKind::Final: return fpb::FitnessTerm::FINAL;
    case TermKind::Mean: return fpb::FitnessTerm::MEAN;
    case TermKind::DirectionChanges: return fpb::FitnessTerm::DIRECTION_CHANGES;
    case TermKind::CourseSpeed: return fpb::FitnessTerm::COURSE_SPEED;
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
    case fpb::FitnessTerm::COURSE_SPEED: return TermKind::CourseSpeed;
    default: throw std::invalid_argument("spec.terms[" + std::to_string(index) + "].kind is unknown");
  }
}

double finite(double v, const char* field) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(field) + " is not finite");
  return v;
}

}  // namespace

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
    w->set_distance(t.distance);
    w->set_free_hz(t.free_hz);
  }
  isee::encode_settings(s.sim, out);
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
                                  t.name(), finite(t.deadband(), "spec.terms.deadband"),
                                  finite(t.distance(), "spec.terms.distance"),
                                  finite(t.free_hz(), "spec.terms.free_hz")});
  }
  if (const auto problems = isee::decode_settings(w, s.sim); !problems.empty())
    throw std::invalid_argument("spec." + problems.front().message);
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

std::optional<std::string> term_newer_than(const EvalSpec& spec, unsigned minor) {
  for (const auto& term : spec.terms) {
    if (minor < 5 && term.channel.rfind('@', 0) == 0)
      return "fitness term '" + term_label(term) + "' reading neuron '" + term.channel + "' (1.5)";
    if (minor < 5 && term.kind == TermKind::CourseSpeed) return "fitness term '" + term_label(term) + "' (1.5)";
    if (minor < 6 && term.free_hz != 0) return "fitness term '" + term_label(term) + "' with free_hz (1.6)";
  }
  return std::nullopt;
}

}  // namespace hinton::wire
