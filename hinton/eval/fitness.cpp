#include "hinton/eval/fitness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace hinton {
namespace {

constexpr std::array<std::pair<TermKind, std::string_view>, 7> kNames{{
    {TermKind::Sum, "sum"},
    {TermKind::SumOfSquares, "sum_of_squares"},
    {TermKind::SignedSquareSum, "signed_square_sum"},
    {TermKind::Final, "final"},
    {TermKind::Mean, "mean"},
    {TermKind::DirectionChanges, "direction_changes"},
    {TermKind::CourseSpeed, "course_speed"},
}};

std::vector<std::size_t> matches(std::string_view pattern, const std::vector<std::string>& names) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!names[i].empty() && glob_match(pattern, names[i])) out.push_back(i);
  return out;
}

}  // namespace

std::string_view term_kind_name(TermKind kind) {
  for (auto [k, n] : kNames)
    if (k == kind) return n;
  return "?";
}

std::optional<TermKind> term_kind_from_name(std::string_view name) {
  for (auto [k, n] : kNames)
    if (n == name) return k;
  return std::nullopt;
}

std::string term_label(const FitnessTerm& term) {
  if (!term.name.empty()) return term.name;
  return std::string(term_kind_name(term.kind)) + "(" + term.channel + ")";
}

bool glob_match(std::string_view p, std::string_view t) {
  // Iterative '*' matcher with backtracking to the last star: linear in practice.
  std::size_t pi = 0, ti = 0, star = std::string_view::npos, mark = 0;
  while (ti < t.size()) {
    if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      mark = ti;
    } else if (pi < p.size() && p[pi] == t[ti]) {
      ++pi;
      ++ti;
    } else if (star != std::string_view::npos) {
      pi = star + 1;
      ti = ++mark;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

std::vector<BoundTerm> bind_terms(std::span<const FitnessTerm> terms, const ChannelSet& channels) {
  std::vector<BoundTerm> out;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const auto& term = terms[i];
    if (!std::isfinite(term.weight) || !std::isfinite(term.deadband) || term.deadband < 0 ||
        !std::isfinite(term.free_hz) || term.free_hz < 0)
      throw std::invalid_argument("fitness term #" + std::to_string(i) + " '" + term_label(term) +
                                  "': weight, deadband and free_hz must be finite, deadband and free_hz >= 0");
    BoundTerm b{term, ChannelSource::Observable, matches(term.channel, channels.observables)};
    if (b.channels.empty()) b = {term, ChannelSource::Motor, matches(term.channel, channels.motors)};
    if (b.channels.empty()) b = {term, ChannelSource::Sensor, matches(term.channel, channels.sensors)};
    if (b.channels.empty()) b = {term, ChannelSource::Neuron, matches(term.channel, channels.neurons)};
    if (b.channels.empty())
      throw std::invalid_argument(
          "fitness term #" + std::to_string(i) + " '" + term_label(term) + "': channel '" + term.channel +
          "' matches no observable, motor or sensor of the simulator and no neuron of the controller");
    if (term.kind == TermKind::CourseSpeed) {
      const std::string what = "fitness term #" + std::to_string(i) + " '" + term_label(term) + "': ";
      if (b.channels.size() != 1)
        throw std::invalid_argument(what + "course_speed reads one channel, '" + term.channel + "' matches " +
                                    std::to_string(b.channels.size()));
      if (!(term.distance > 0)) throw std::invalid_argument(what + "course_speed needs a distance > 0");
      if (!(channels.tick_s > 0)) throw std::invalid_argument(what + "course_speed needs the control period");
    }
    if (term.free_hz > 0 && !(channels.tick_s > 0))
      throw std::invalid_argument("fitness term #" + std::to_string(i) + " '" + term_label(term) +
                                  "': free_hz needs the control period");
    b.tick_s = channels.tick_s;
    out.push_back(std::move(b));
  }
  return out;
}

TrialFitness::TrialFitness(const std::vector<BoundTerm>& terms) : terms_(&terms), acc_(terms.size()) {
  for (std::size_t i = 0; i < terms.size(); ++i) {
    acc_[i].prev.assign(terms[i].channels.size(), 0.0);
    acc_[i].prev_sign.assign(terms[i].channels.size(), 0);
    acc_[i].changes.assign(terms[i].channels.size(), 0);
  }
}

void TrialFitness::add_tick(std::span<const double> observables, std::span<const double> motors,
                            std::span<const double> sensors, std::span<const double> neurons) {
  for (std::size_t i = 0; i < acc_.size(); ++i) {
    const BoundTerm& b = (*terms_)[i];
    const std::span<const double> src = b.source == ChannelSource::Observable ? observables
                                        : b.source == ChannelSource::Motor    ? motors
                                        : b.source == ChannelSource::Sensor   ? sensors
                                                                              : neurons;
    Acc& a = acc_[i];
    double tick_value = 0.0;
    for (std::size_t c = 0; c < b.channels.size(); ++c) {
      const double v = src[b.channels[c]];
      switch (b.term.kind) {
        case TermKind::Sum:
        case TermKind::Final:
        case TermKind::Mean: tick_value += v; break;
        case TermKind::SumOfSquares: tick_value += v * v; break;
        case TermKind::SignedSquareSum: tick_value += v * std::abs(v); break;
        case TermKind::CourseSpeed: {
          // As isee::analysis::measure_course, on the ticks after the flying start.
          if (ticks_ == 0) {
            a.start = v;
          } else if (!a.course_time) {
            const double progress = v - a.start;
            if (progress >= b.term.distance) {
              const double frac =
                  progress > a.progress ? (b.term.distance - a.progress) / (progress - a.progress) : 1.0;
              a.course_time = (static_cast<double>(ticks_ - 1) + frac) * b.tick_s;
            }
            a.progress = progress;
          }
          break;
        }
        case TermKind::DirectionChanges: {
          // Hysteresis: the reference moves only when the value left the deadband around it, so
          // slow movements count and sensor-noise jitter does not.
          if (ticks_ == 0) {
            a.prev[c] = v;
          } else if (const double d = v - a.prev[c];
                     std::abs(d) > b.term.deadband || (b.term.deadband == 0 && d != 0)) {
            const int sign = d > 0 ? 1 : -1;
            if (a.prev_sign[c] != 0 && sign != a.prev_sign[c]) ++a.changes[c];
            a.prev_sign[c] = sign;
            a.prev[c] = v;
          }
          break;
        }
      }
    }
    a.sum += tick_value;
    a.last = tick_value;
  }
  ++ticks_;
}

std::vector<double> TrialFitness::term_values() const {
  std::vector<double> out(acc_.size());
  for (std::size_t i = 0; i < acc_.size(); ++i) {
    const auto& t = (*terms_)[i].term;
    const Acc& a = acc_[i];
    double v = 0.0;
    switch (t.kind) {
      case TermKind::Sum:
      case TermKind::SumOfSquares:
      case TermKind::SignedSquareSum: v = a.sum; break;
      case TermKind::Final: v = ticks_ > 0 ? a.last : 0.0; break;
      case TermKind::Mean: v = ticks_ > 0 ? a.sum / static_cast<double>(ticks_) : 0.0; break;
      case TermKind::DirectionChanges: {
        // A rhythm of f Hz changes direction 2 f times a second; free_hz's share of that is free.
        const double free = 2.0 * t.free_hz * static_cast<double>(ticks_) * (*terms_)[i].tick_s;
        for (const std::uint64_t n : a.changes) v += std::max(0.0, static_cast<double>(n) - free);
        break;
      }
      case TermKind::CourseSpeed: {
        const double walked = static_cast<double>(ticks_ > 0 ? ticks_ - 1 : 0) * (*terms_)[i].tick_s;
        v = a.course_time ? 100.0 * t.distance / *a.course_time : walked > 0 ? 100.0 * a.progress / walked : 0.0;
        break;
      }
    }
    out[i] = t.weight * v;
  }
  return out;
}

double TrialFitness::total() const {
  double s = 0.0;
  for (double v : term_values()) s += v;
  return s;
}

}  // namespace hinton
