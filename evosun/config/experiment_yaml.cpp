// YAML -> Experiment. The schema is documented in docs/experiments.md; the key lists below are
// the schema (unknown keys are errors), and defaults come from the structs' initialisers.
#include <fstream>
#include <set>
#include <sstream>

#include "common/paths.hpp"
#include "evosun/config/experiment.hpp"
#include "evosun/config/yaml_reader.hpp"
#include "hinton/io/net_json.hpp"

namespace evosun {
namespace {

using yaml::Reader;

void read_fitness(const Reader& r, const YAML::Node& list, const std::string& path,
                  std::vector<hinton::FitnessTerm>& out) {
  if (!list.IsSequence()) r.fail(list, path, "must be a list of terms");
  out.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto n = list[i];
    const std::string p = path + "[" + std::to_string(i) + "]";
    r.expect_map(n, p, {"kind", "channel", "weight", "name", "deadband", "distance", "free_hz"});
    hinton::FitnessTerm t;
    const auto kind = r.optional<std::string>(n, p, "kind");
    if (!kind) r.fail(n, p, "needs a 'kind'");
    const auto k = hinton::term_kind_from_name(*kind);
    if (!k)
      r.fail(n["kind"], p + ".kind",
             "'" + *kind +
                 "' is not one of sum, sum_of_squares, signed_square_sum, final, mean, direction_changes, "
                 "course_speed");
    t.kind = *k;
    const auto channel = r.optional<std::string>(n, p, "channel");
    if (!channel || channel->empty()) r.fail(n, p, "needs a 'channel'");
    t.channel = *channel;
    r.read(n, p, "weight", t.weight);
    r.read(n, p, "name", t.name);
    r.read(n, p, "deadband", t.deadband, 0.0, 1e6);
    r.read(n, p, "distance", t.distance, 0.0, 1e6);
    r.read(n, p, "free_hz", t.free_hz, 0.0, 1e3);
    if (t.free_hz > 0 && t.kind != hinton::TermKind::DirectionChanges)
      r.fail(n["free_hz"], p + ".free_hz", "applies to direction_changes only");
    if (t.kind == hinton::TermKind::CourseSpeed && !(t.distance > 0))
      r.fail(n, p, "course_speed needs a 'distance' > 0 (metres)");
    out.push_back(std::move(t));
  }
}

void read_environment(const Reader& r, const YAML::Node& n, const std::string& p, hinton::SimSettings& s) {
  r.expect_map(
      n, p,
      {"terrain", "barrier_height_m", "barrier_depth_m", "barrier_spacing_m", "barrier_count", "barrier_first_x_m"});
  if (auto t = r.optional<std::string>(n, p, "terrain")) {
    if (*t == "flat")
      s.terrain = hinton::SimSettings::Terrain::Flat;
    else if (*t == "barriers")
      s.terrain = hinton::SimSettings::Terrain::Barriers;
    else
      r.fail(n["terrain"], p + ".terrain", "'" + *t + "' is not flat or barriers");
  }
  // Values are judged together with the rest of the settings (check_settings).
  if (auto v = r.optional<double>(n, p, "barrier_height_m")) s.barrier_height_m = *v;
  if (auto v = r.optional<double>(n, p, "barrier_depth_m")) s.barrier_depth_m = *v;
  if (auto v = r.optional<double>(n, p, "barrier_spacing_m")) s.barrier_spacing_m = *v;
  if (auto v = r.optional<double>(n, p, "barrier_first_x_m")) s.barrier_first_x_m = *v;
  if (auto v = r.optional<std::uint32_t>(n, p, "barrier_count")) s.barrier_count = *v;
}

void read_randomization(const Reader& r, const YAML::Node& n, const std::string& p, hinton::SimSettings& s) {
  r.expect_map(
      n, p, {"body_mass", "motor_strength", "ground_friction", "start_position_m", "start_yaw_rad", "start_joint_rad"});
  r.read(n, p, "body_mass", s.rand_body_mass);
  r.read(n, p, "motor_strength", s.rand_motor_strength);
  r.read(n, p, "ground_friction", s.rand_ground_friction);
  r.read(n, p, "start_position_m", s.rand_start_position_m);
  r.read(n, p, "start_yaw_rad", s.rand_start_yaw_rad);
  r.read(n, p, "start_joint_rad", s.rand_start_joint_rad);
}

// Fixed scales of the robot and its floor, the same in every episode (isee.sim/farm 1.4;
// motor_speed isee.sim 1.5, isee.farm 1.7).
void read_scale(const Reader& r, const YAML::Node& n, const std::string& p, hinton::SimSettings& s) {
  r.expect_map(n, p, {"body_mass", "motor_strength", "ground_friction", "motor_speed"});
  if (auto v = r.optional<double>(n, p, "body_mass")) s.scale_body_mass = *v;
  if (auto v = r.optional<double>(n, p, "motor_strength")) s.scale_motor_strength = *v;
  if (auto v = r.optional<double>(n, p, "ground_friction")) s.scale_ground_friction = *v;
  if (auto v = r.optional<double>(n, p, "motor_speed")) s.scale_motor_speed = *v;
}

// When an episode counts as fallen (and ends): a walking posture an experiment demands.
void read_fall(const Reader& r, const YAML::Node& n, const std::string& p, hinton::SimSettings& s) {
  r.expect_map(n, p, {"min_height_m", "max_tilt_rad"});
  if (auto v = r.optional<double>(n, p, "min_height_m")) s.fall_min_height_m = *v;
  if (auto v = r.optional<double>(n, p, "max_tilt_rad")) s.fall_max_tilt_rad = *v;
}

// The one validation of episode settings (common/episode_settings.hpp), reported at the YAML key
// the value came from, so an experiment runs in process exactly when it runs on the farm.
void check_settings(const Reader& r, const YAML::Node& n, const std::string& p, const hinton::SimSettings& s) {
  const auto problems = isee::settings_problems(s);
  if (problems.empty()) return;
  const auto& problem = problems.front();
  std::string section, key = problem.field;
  if (const auto dot = key.find('.'); dot != std::string::npos) {
    section = key.substr(0, dot);
    key = key.substr(dot + 1);
  } else if (key.rfind("fall_", 0) == 0) {
    section = "fall";
    key = key.substr(5);
  }
  const YAML::Node node = section.empty() ? n[key] : n[section][key];
  r.fail(node ? node : n, Reader::join(section.empty() ? p : p + "." + section, key), problem.message);
}

void read_evaluation(const Reader& r, const YAML::Node& n, Experiment& e) {
  const std::string p = "evaluation";
  r.expect_map(
      n, p,
      {"steps", "warmup_steps", "trials", "seeding", "combine", "net_updates_per_tick", "fitness", "environment",
       "randomization", "sensor_noise", "contact_sensors", "substeps", "fall", "gravity_scale", "scale"});
  auto& s = e.evaluation;
  r.read(n, p, "steps", s.steps, 1u, 10'000'000u);
  r.read(n, p, "warmup_steps", s.warmup_steps, 0u, 10'000'000u);
  if (s.warmup_steps >= s.steps) r.fail(n, p, "warmup_steps must be below steps");
  std::size_t trials = e.evolution.trials;
  r.read(n, p, "trials", trials, std::size_t{1}, std::size_t{1000});
  e.evolution.trials = trials;
  if (auto v = r.optional<std::string>(n, p, "seeding")) {
    const auto seeding = parse_seeding(*v);
    if (!seeding) r.fail(n["seeding"], p + ".seeding", "'" + *v + "' is not shared or per_group");
    e.evolution.seeding = *seeding;
  }
  if (auto v = r.optional<std::string>(n, p, "combine")) {
    if (*v != "mean" && *v != "sum") r.fail(n["combine"], p + ".combine", "'" + *v + "' is not mean or sum");
    s.combine = *v == "sum" ? hinton::Combine::Sum : hinton::Combine::Mean;
  }
  r.read(n, p, "net_updates_per_tick", s.net_updates_per_tick, 1u, 100u);
  if (n["fitness"]) read_fitness(r, n["fitness"], p + ".fitness", s.terms);
  if (n["environment"]) read_environment(r, n["environment"], p + ".environment", s.sim);
  if (n["randomization"]) read_randomization(r, n["randomization"], p + ".randomization", s.sim);
  if (n["fall"]) read_fall(r, n["fall"], p + ".fall", s.sim);
  if (n["scale"]) read_scale(r, n["scale"], p + ".scale", s.sim);
  if (auto v = r.optional<double>(n, p, "sensor_noise")) s.sim.sensor_noise = *v;
  if (auto v = r.optional<bool>(n, p, "contact_sensors")) s.sim.contact_sensors = *v;
  if (auto v = r.optional<std::uint32_t>(n, p, "substeps")) s.sim.substeps = *v;
  if (auto v = r.optional<double>(n, p, "gravity_scale")) s.sim.gravity_scale = *v;
  check_settings(r, n, p, s.sim);
}

std::vector<std::string> string_list(const Reader& r, const YAML::Node& n, const std::string& p) {
  if (!n.IsSequence()) r.fail(n, p, "must be a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(r.scalar<std::string>(n[i], p + "[" + std::to_string(i) + "]"));
  return out;
}

Genome empty_network(const Reader& r, const YAML::Node& n, const std::string& p) {
  r.expect_map(n, p, {"inputs", "outputs"});
  Genome g;
  std::uint32_t id = 0;
  if (n["inputs"])
    for (auto& name : string_list(r, n["inputs"], p + ".inputs"))
      g.neurons.push_back({id++, hinton::Role::Input, 0.0, name, ""});
  if (!n["outputs"]) r.fail(n, p, "needs 'outputs'");
  for (auto& name : string_list(r, n["outputs"], p + ".outputs"))
    g.neurons.push_back({id++, hinton::Role::Output, 0.0, name, ""});
  return g;
}

Genome load_start(const Reader& r, const YAML::Node& node, const std::string& p, const std::filesystem::path& base) {
  const auto file = r.scalar<std::string>(node, p);
  std::filesystem::path path(file);
  if (path.is_relative() && std::filesystem::exists(base / path)) path = base / path;
  try {
    return hinton::load_net_file(isee::resolve_data_file(path));
  } catch (const std::exception& e) {
    r.fail(node, p, e.what());
  }
}

void read_population(const Reader& r, const YAML::Node& n, const std::string& p, const std::filesystem::path& base,
                     bool load_networks, PopulationSetup& pop) {
  r.expect_map(n, p, {"name", "start", "empty", "params"});
  const auto name = r.optional<std::string>(n, p, "name");
  if (!name || name->empty()) r.fail(n, p, "needs a 'name'");
  pop.name = *name;
  pop.params = default_ens3_params();
  if (n["start"] && n["empty"]) r.fail(n, p, "give 'start' or 'empty', not both");
  if (!load_networks) {
    // the checkpoint holds the populations
  } else if (n["start"]) {
    const auto s = n["start"];
    if (s.IsSequence())
      for (std::size_t i = 0; i < s.size(); ++i)
        pop.start.push_back(load_start(r, s[i], p + ".start[" + std::to_string(i) + "]", base));
    else
      pop.start.push_back(load_start(r, s, p + ".start", base));
  } else if (n["empty"]) {
    pop.start.push_back(empty_network(r, n["empty"], p + ".empty"));
  } else {
    r.fail(n, p, "needs 'start' (network files) or 'empty' (input and output channel names)");
  }
  if (const auto params = n["params"]) {
    const std::string pp = p + ".params";
    std::vector<std::string> keys;
    for_each_param(pop.params, [&](const char* key, auto&) { keys.emplace_back(key); });
    r.expect_map(params, pp, keys);
    for_each_param(pop.params, [&](const char* key, auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, Freeze>) {
        if (auto v = r.optional<std::string>(params, pp, key)) {
          const auto f = parse_freeze(*v);
          if (!f) r.fail(params[key], pp + "." + key, "'" + *v + "' is not none, structure, full or ports");
          field = *f;
        }
      } else if constexpr (std::is_same_v<T, PortWiring>) {
        if (auto v = r.optional<std::string>(params, pp, key)) {
          const auto w = parse_port_wiring(*v);
          if (!w) r.fail(params[key], pp + "." + key, "'" + *v + "' is not open or interneuron");
          field = *w;
        }
      } else if constexpr (std::is_same_v<T, Algorithm>) {
        if (auto v = r.optional<std::string>(params, pp, key)) {
          const auto a = parse_algorithm(*v);
          if (!a) r.fail(params[key], pp + "." + key, "'" + *v + "' is not ens3 or cmaes");
          field = *a;
        }
      } else {
        r.read(params, pp, key, field);
      }
    });
    const auto errors = validation_errors(pop.params);
    if (!errors.empty()) r.fail(params, pp, errors.front());
  }
}

void read_blueprint(const Reader& r, const YAML::Node& n, const std::vector<PopulationSetup>& pops, Blueprint& bp) {
  std::set<std::string> instances;
  if (!n.IsSequence()) r.fail(n, "blueprint", "must be a list of instances");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = "blueprint[" + std::to_string(i) + "]";
    r.expect_map(n[i], p, {"population", "instance", "substitutions"});
    Instance inst;
    r.read(n[i], p, "population", inst.population);
    r.read(n[i], p, "instance", inst.name);
    if (inst.population.empty() || inst.name.empty()) r.fail(n[i], p, "needs 'population' and 'instance'");
    std::string names;
    bool known = false;
    for (const auto& pop : pops) {
      known = known || pop.name == inst.population;
      names += (names.empty() ? "" : ", ") + pop.name;
    }
    if (!known)
      r.fail(n[i]["population"], p + ".population",
             "unknown population '" + inst.population + "' (populations: " + names + ")");
    if (!instances.insert(inst.name).second)
      r.fail(n[i]["instance"], p + ".instance", "instance name '" + inst.name + "' is used twice");
    if (const auto subs = n[i]["substitutions"]) {
      if (!subs.IsMap()) r.fail(subs, p + ".substitutions", "must be a mapping of key: value");
      for (const auto& kv : subs) {
        const auto key = r.key_of(kv.first, p + ".substitutions");
        inst.substitutions[key] = r.scalar<std::string>(kv.second, p + ".substitutions." + key);
      }
    }
    bp.instances.push_back(std::move(inst));
  }
}

}  // namespace

Experiment parse_experiment(const std::string& text, const std::string& origin, const std::filesystem::path& base,
                            bool load_networks) {
  Reader r(origin);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw isee::InputError(origin + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                           ": malformed YAML: " + e.msg);
  }
  r.expect_map(root, "", {"robot", "seed", "workers", "budget", "pairing", "evaluation", "populations", "blueprint"});
  Experiment e;
  r.read(root, "", "robot", e.robot);
  r.read(root, "", "seed", e.seed);
  r.read(root, "", "workers", e.workers, 1u, 1024u);
  if (const auto b = root["budget"]) {
    r.expect_map(b, "budget", {"generations", "evaluations", "time_s", "fitness"});
    e.budget.generations = r.optional<std::uint64_t>(b, "budget", "generations");
    e.budget.evaluations = r.optional<std::uint64_t>(b, "budget", "evaluations");
    e.budget.time_s = r.optional<double>(b, "budget", "time_s");
    if (e.budget.time_s && *e.budget.time_s <= 0) r.fail(b["time_s"], "budget.time_s", "must be positive");
    e.budget.fitness = r.optional<double>(b, "budget", "fitness");
  }
  if (auto v = r.optional<std::string>(root, "", "pairing")) {
    const auto pairing = parse_pairing(*v);
    if (!pairing) r.fail(root["pairing"], "pairing", "'" + *v + "' is not best, alternating or index");
    e.evolution.pairing = *pairing;
  }
  if (const auto ev = root["evaluation"]) read_evaluation(r, ev, e);
  const auto pops = root["populations"];
  if (!pops || !pops.IsSequence() || pops.size() == 0) r.fail(root, "populations", "needs a list of populations");
  for (std::size_t i = 0; i < pops.size(); ++i) {
    PopulationSetup pop;
    read_population(r, pops[i], "populations[" + std::to_string(i) + "]", base, load_networks, pop);
    e.evolution.populations.push_back(std::move(pop));
  }
  if (const auto bp = root["blueprint"]) read_blueprint(r, bp, e.evolution.populations, e.evolution.blueprint);
  if (const auto errors = load_networks ? config_errors(e.evolution) : std::vector<std::string>{}; !errors.empty()) {
    std::string msg = origin + ": the experiment is inconsistent:";
    for (const auto& m : errors) msg += "\n  " + m;
    throw isee::InputError(msg);
  }
  if (const auto errors = hinton::validation_errors(e.evaluation); !errors.empty())
    throw isee::InputError(origin + ": evaluation: " + errors.front());
  return e;
}

Experiment load_experiment(const std::filesystem::path& path) {
  const auto resolved = isee::resolve_data_file(path);
  std::ifstream in(resolved);
  if (!in) throw isee::InputError("cannot read experiment file '" + resolved.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_experiment(ss.str(), resolved.string(), resolved.parent_path());
}

}  // namespace evosun
