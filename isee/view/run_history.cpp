#include "isee/view/run_history.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isee::view {

using json = nlohmann::json;

RunHistory read_history(evosun::RunStore& store) {
  RunHistory h;
  h.record = store.record();
  h.generations = store.generations();
  h.member_fitness = store.member_fitness();
  h.workers = store.workers_per_generation();
  h.event_counts = store.event_counts();
  h.events = store.events(50);
  return h;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

namespace {

// NaN and infinities are not JSON: null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

nlohmann::json history_json(const RunHistory& h) {
  const auto& r = h.record;
  std::uint64_t evaluations = 0;
  double wall = 0;
  for (const auto& g : h.generations) {
    evaluations += g.evaluations;
    wall += g.wall_time_s;
  }
  json budget = json::object();
  if (r.generations) budget["generations"] = *r.generations;
  if (r.evaluations) budget["evaluations"] = *r.evaluations;
  if (r.time_s) budget["time_s"] = *r.time_s;
  std::string state = "in progress or interrupted";
  for (const auto& e : h.events) {
    if (e.kind == "budget_reached")
      state = "finished (budget reached)";
    else if (e.kind == "stopped")
      state = "stopped (resume with isee resume)";
    else if (e.kind == "session_start")
      state = "in progress or interrupted";
  }
  json run = {{"run_id", r.run_id},
              {"experiment_path", r.experiment_path},
              {"seed", r.seed},
              {"workers", r.workers},
              {"command_line", r.command_line},
              {"budget", budget},
              {"generations_done", h.generations.size()},
              {"evaluations", evaluations},
              {"wall_time_s", wall},
              {"state", state}};

  // Populations in the order of the first generation that has them.
  std::vector<std::string> names;
  for (const auto& g : h.generations)
    for (const auto& p : g.populations)
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
  json pops = json::array();
  for (const auto& name : names) {
    json gen = json::array(), best = json::array(), mean = json::array(), best_s = json::array(),
         mean_s = json::array(), q10 = json::array(), q90 = json::array(), size = json::array(), hidden = json::array(),
         synapses = json::array();
    for (const auto& g : h.generations)
      for (const auto& p : g.populations) {
        if (p.name != name) continue;
        gen.push_back(g.index);
        best.push_back(number(p.best));
        mean.push_back(number(p.mean));
        best_s.push_back(number(p.best_system));
        mean_s.push_back(number(p.mean_system));
        std::vector<double> members;
        if (const auto gi = h.member_fitness.find(g.index); gi != h.member_fitness.end())
          if (const auto pi = gi->second.find(name); pi != gi->second.end()) members = pi->second;
        q10.push_back(number(quantile(members, 0.1)));
        q90.push_back(number(quantile(members, 0.9)));
        size.push_back(p.size);
        hidden.push_back(p.best_hidden);
        synapses.push_back(p.best_synapses);
      }
    pops.push_back({{"name", name},
                    {"generation", gen},
                    {"best", best},
                    {"mean", mean},
                    {"best_system", best_s},
                    {"mean_system", mean_s},
                    {"q10", q10},
                    {"q90", q90},
                    {"size", size},
                    {"best_hidden", hidden},
                    {"best_synapses", synapses}});
  }

  json tgen = json::array(), twall = json::array(), rate = json::array(), workers = json::array();
  double t = 0;
  for (const auto& g : h.generations) {
    t += g.wall_time_s;
    tgen.push_back(g.index);
    twall.push_back(number(t));
    rate.push_back(number(g.wall_time_s > 0 ? static_cast<double>(g.evaluations) / g.wall_time_s : NAN));
    const auto w = h.workers.find(g.index);
    workers.push_back(w == h.workers.end() ? 0 : w->second);
  }
  json events = json::array();
  for (const auto& e : h.events)
    events.push_back({{"time", e.time}, {"generation", e.generation}, {"kind", e.kind}, {"text", e.text}});
  return {{"run", run},
          {"experiment_yaml", r.experiment_yaml},
          {"populations", pops},
          {"throughput", {{"generation", tgen}, {"wall_s", twall}, {"evaluations_per_s", rate}, {"workers", workers}}},
          {"ledger", {{"evaluations", evaluations}, {"events", h.event_counts}}},
          {"events", events}};
}

}  // namespace isee::view
