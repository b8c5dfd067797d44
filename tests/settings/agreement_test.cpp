// Inline and farm accept and refuse exactly the same episode settings, with the same message:
// for every field, a value just inside its range passes every reader and a value just outside
// (or not finite) is refused by every reader naming the field the same way: the experiment YAML
// loader, the in-process evaluator, the farm's EvalSpec codec, the sim protocol's Reset codec and
// the simulator itself.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include "common/input_error.hpp"
#include "evosun/config/experiment.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "proto/settings_codec.hpp"
#include "yars/core/episode.hpp"
#include "yars/load/robot_loader.hpp"
#include "yars/wire/codec.hpp"

namespace {

using isee::EpisodeSettings;

struct Case {
  std::string field;                          // protocol name
  std::string yaml;                           // the setting as lines of the evaluation section
  std::function<void(EpisodeSettings&)> set;  // the same setting on the struct
};

const std::string kBase = R"(robot: aibo
seed: 1
evaluation:
  steps: 50
  fitness:
    - {kind: signed_square_sum, channel: x, weight: 1}
)";
const std::string kTail = R"(populations:
  - name: legs
    start: networks/leg-empty.json
blueprint:
  - {population: legs, instance: rf, substitutions: {leg: rf}}
)";

// Every reader's verdict: "" = accepted, else its error text.
struct Verdicts {
  std::string yaml, inline_eval, farm, sim_wire, simulator;
};

Verdicts judge(const Case& c) {
  Verdicts v;
  try {
    (void)evosun::parse_experiment(kBase + c.yaml + kTail, "test.yaml", ISEE_SOURCE_DIR "/experiments", false);
  } catch (const isee::InputError& e) {
    v.yaml = e.what();
  }
  EpisodeSettings s;
  c.set(s);
  hinton::EvalSpec spec;
  spec.steps = 50;
  spec.sim = s;
  for (const auto& e : hinton::validation_errors(spec)) v.inline_eval += e;
  isee::farm::v1::EvalSpec wire_spec;
  hinton::wire::encode(spec, wire_spec);
  try {
    (void)hinton::wire::decode(wire_spec);
  } catch (const std::invalid_argument& e) {
    v.farm = e.what();
  }
  isee::sim::v1::Reset reset;
  isee::encode_settings(s, reset);
  yars::EpisodeSpec episode;
  if (auto e = yars::wire::from_wire(reset, episode)) v.sim_wire = e->text;
  try {
    static const auto model = yars::load_robot("aibo");
    yars::Episode run(model, yars::episode_spec(s, 1, 10));
  } catch (const std::invalid_argument& e) {
    v.simulator = e.what();
  }
  return v;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// (field, YAML key path, setter for a value) per settings field.
struct Field {
  std::string field;
  std::function<std::string(double)> yaml;
  std::function<void(EpisodeSettings&, double)> set;
  double good, bad;  // at the edge of the range, and just beyond it
};

std::string num(double v) {
  if (std::isnan(v)) return ".nan";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::vector<Field> fields() {
  auto env = [](const char* key) {
    return [key](double v) { return std::string("  environment: {terrain: barriers, ") + key + ": " + num(v) + "}\n"; };
  };
  auto rnd = [](const char* key) {
    return [key](double v) { return std::string("  randomization: {") + key + ": " + num(v) + "}\n"; };
  };
  auto barriers = [](EpisodeSettings& s) { s.terrain = EpisodeSettings::Terrain::Barriers; };
  return {
      {"environment.barrier_height_m", env("barrier_height_m"),
       [=](auto& s, double v) {
         barriers(s);
         s.barrier_height_m = v;
       },
       1.0, 1.0001},
      {"environment.barrier_depth_m", env("barrier_depth_m"),
       [=](auto& s, double v) {
         barriers(s);
         s.barrier_depth_m = v;
       },
       10.0, -0.01},
      {"environment.barrier_spacing_m", env("barrier_spacing_m"),
       [=](auto& s, double v) {
         barriers(s);
         s.barrier_spacing_m = v;
       },
       100.0, 0.0},
      {"environment.barrier_first_x_m", env("barrier_first_x_m"),
       [=](auto& s, double v) {
         barriers(s);
         s.barrier_first_x_m = v;
       },
       -1000.0, 1000.5},
      {"environment.barrier_count", env("barrier_count"),
       [=](auto& s, double v) {
         barriers(s);
         s.barrier_count = static_cast<std::uint32_t>(v);
       },
       1000, 1001},
      {"randomization.body_mass", rnd("body_mass"), [](auto& s, double v) { s.rand_body_mass = v; }, 0.9, 0.95},
      {"randomization.motor_strength", rnd("motor_strength"), [](auto& s, double v) { s.rand_motor_strength = v; }, 0.9,
       -0.1},
      {"randomization.ground_friction", rnd("ground_friction"), [](auto& s, double v) { s.rand_ground_friction = v; },
       0.0, 0.91},
      {"randomization.start_position_m", rnd("start_position_m"),
       [](auto& s, double v) { s.rand_start_position_m = v; }, 10.0, 10.5},
      {"randomization.start_yaw_rad", rnd("start_yaw_rad"), [](auto& s, double v) { s.rand_start_yaw_rad = v; },
       3.14159, 3.2},
      {"randomization.start_joint_rad", rnd("start_joint_rad"), [](auto& s, double v) { s.rand_start_joint_rad = v; },
       1.0, 1.5},
      {"sensor_noise", [](double v) { return "  sensor_noise: " + num(v) + "\n"; },
       [](auto& s, double v) { s.sensor_noise = v; }, 1.0, 1.01},
      {"substeps", [](double v) { return "  substeps: " + num(v) + "\n"; },
       [](auto& s, double v) { s.substeps = static_cast<std::uint32_t>(v); }, 1000, 1001},
      {"fall_min_height_m", [](double v) { return "  fall: {min_height_m: " + num(v) + "}\n"; },
       [](auto& s, double v) { s.fall_min_height_m = v; }, 10.0, 10.5},
      {"fall_max_tilt_rad", [](double v) { return "  fall: {max_tilt_rad: " + num(v) + "}\n"; },
       [](auto& s, double v) { s.fall_max_tilt_rad = v; }, 3.14159, 0.0},
      {"gravity_scale", [](double v) { return "  gravity_scale: " + num(v) + "\n"; },
       [](auto& s, double v) { s.gravity_scale = v; }, 10.0, 10.5},
      {"scale.body_mass", [](double v) { return "  scale: {body_mass: " + num(v) + "}\n"; },
       [](auto& s, double v) { s.scale_body_mass = v; }, 10.0, 0.0},
      {"scale.motor_strength", [](double v) { return "  scale: {motor_strength: " + num(v) + "}\n"; },
       [](auto& s, double v) { s.scale_motor_strength = v; }, 0.0, 10.5},
      {"scale.ground_friction", [](double v) { return "  scale: {ground_friction: " + num(v) + "}\n"; },
       [](auto& s, double v) { s.scale_ground_friction = v; }, 10.0, -0.5},
      {"scale.motor_speed", [](double v) { return "  scale: {motor_speed: " + num(v) + "}\n"; },
       [](auto& s, double v) { s.scale_motor_speed = v; }, 10.0, 0.0},
  };
}

}  // namespace

TEST_CASE("episode settings: every reader accepts a value at the edge of its range", "[settings]") {
  for (const auto& f : fields()) {
    INFO(f.field << " = " << num(f.good));
    const auto v = judge({f.field, f.yaml(f.good), [&](EpisodeSettings& s) { f.set(s, f.good); }});
    CHECK(v.yaml == "");
    CHECK(v.inline_eval == "");
    CHECK(v.farm == "");
    CHECK(v.sim_wire == "");
    CHECK(v.simulator == "");
  }
}

TEST_CASE("episode settings: every reader refuses a value beyond its range, naming it with the same message",
          "[settings]") {
  for (const auto& f : fields()) {
    INFO(f.field << " = " << num(f.bad));
    EpisodeSettings s;
    f.set(s, f.bad);
    const auto problems = isee::settings_problems(s);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].field == f.field);
    const auto& message = problems[0].message;
    CHECK_THAT(message, Catch::StartsWith(f.field + " = ") && Catch::Contains("is outside"));
    const auto v = judge({f.field, f.yaml(f.bad), [&](EpisodeSettings& x) { f.set(x, f.bad); }});
    CHECK_THAT(v.yaml, Catch::Contains(message));
    CHECK_THAT(v.inline_eval, Catch::Contains(message));
    CHECK_THAT(v.farm, Catch::Contains(message));
    CHECK(v.sim_wire == message);
    CHECK_THAT(v.simulator, Catch::Contains(message));
  }
}

TEST_CASE("episode settings: a value that is not finite is refused by every reader", "[settings]") {
  for (const auto& f : fields()) {
    if (f.field == "environment.barrier_count" || f.field == "substeps") continue;  // whole numbers
    INFO(f.field);
    EpisodeSettings s;
    f.set(s, kNaN);
    const auto problems = isee::settings_problems(s);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].non_finite);
    CHECK(problems[0].message == f.field + " is not finite");
    const auto v = judge({f.field, f.yaml(kNaN), [&](EpisodeSettings& x) { f.set(x, kNaN); }});
    // The YAML reader refuses every non-finite number where it reads it ("must be a finite
    // number"), before the settings exist: same refusal, named by its key.
    const auto key = f.field.substr(f.field.rfind('.') + 1);
    CHECK_THAT(v.yaml, Catch::Contains(key.rfind("fall_", 0) == 0 ? key.substr(5) : key) && Catch::Contains("finite"));
    CHECK_THAT(v.inline_eval, Catch::Contains(problems[0].message));
    CHECK_THAT(v.farm, Catch::Contains(problems[0].message));
    CHECK(v.sim_wire == problems[0].message);
    CHECK_THAT(v.simulator, Catch::Contains(problems[0].message));
  }
}

TEST_CASE("episode settings: the sim codec round-trips every field", "[settings]") {
  EpisodeSettings s;
  s.terrain = EpisodeSettings::Terrain::Barriers;
  s.barrier_height_m = 0.02;
  s.barrier_depth_m = 0.03;
  s.barrier_spacing_m = 0.4;
  s.barrier_first_x_m = -0.5;
  s.barrier_count = 7;
  s.rand_body_mass = 0.1;
  s.rand_motor_strength = 0.2;
  s.rand_ground_friction = 0.3;
  s.rand_start_position_m = 0.04;
  s.rand_start_yaw_rad = 0.05;
  s.rand_start_joint_rad = 0.06;
  s.sensor_noise = 0.02;
  s.contact_sensors = false;
  s.substeps = 3;
  s.fall_min_height_m = 0.07;
  s.fall_max_tilt_rad = 1.0;
  s.gravity_scale = 0.4;
  s.scale_body_mass = 1.1;
  s.scale_motor_strength = 0.8;
  s.scale_ground_friction = 0.7;
  s.scale_motor_speed = 1.3;
  isee::sim::v1::Reset reset;
  isee::encode_settings(s, reset);
  EpisodeSettings back;
  CHECK(isee::decode_settings(reset, back).empty());
  CHECK(back == s);
  isee::farm::v1::EvalSpec spec;
  isee::encode_settings(s, spec);
  CHECK(isee::decode_settings(spec, back).empty());
  CHECK(back == s);
  CHECK(yars::settings_of(yars::episode_spec(s, 1, 2)) == s);

  // 1.3 writes the one message and, for readers of 1.0-1.2, the same fields flat.
  REQUIRE(reset.has_settings());
  REQUIRE(spec.has_settings());
  CHECK(reset.settings().SerializeAsString() == spec.settings().SerializeAsString());
  isee::sim::v1::Reset flat_only = reset;  // what a 1.2 client sends: the scales (1.4, 1.5) are not flat
  flat_only.clear_settings();
  CHECK(isee::decode_settings(flat_only, back).empty());
  auto v12 = s;
  v12.scale_body_mass = v12.scale_motor_strength = v12.scale_ground_friction = v12.scale_motor_speed = std::nullopt;
  CHECK(back == v12);
  isee::sim::v1::Reset message_only;  // what a client that writes only the message sends
  *message_only.mutable_settings() = reset.settings();
  CHECK(isee::decode_settings(message_only, back).empty());
  CHECK(back == s);
  // A reader of 1.3 takes `settings` when it is there, whatever the flat fields say.
  isee::sim::v1::Reset both = reset;
  both.set_sensor_noise(0.5);
  both.mutable_randomization()->set_body_mass(5.0);  // out of range, but not the settings read
  CHECK(isee::decode_settings(both, back).empty());
  CHECK(back == s);
  // ... and its problems are those of the message.
  both.mutable_settings()->mutable_randomization()->set_body_mass(5.0);
  const auto problems = isee::decode_settings(both, back);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].field == "randomization.body_mass");
}

TEST_CASE("episode settings: a peer too old for a field that is set is named, one that knows them all is not",
          "[settings]") {
  using isee::SettingsProtocol;
  for (const auto protocol : {SettingsProtocol::Sim, SettingsProtocol::Farm}) {
    EpisodeSettings s;
    s.fall_max_tilt_rad = 1.0;  // 1.1, before the rule
    CHECK_FALSE(isee::field_newer_than(s, 0, protocol));
    s.gravity_scale = 1.0;  // set, even to its default: the sender asked for it
    CHECK(isee::field_newer_than(s, 1, protocol) == std::optional<std::string>("gravity_scale (1.2)"));
    CHECK_FALSE(isee::field_newer_than(s, 2, protocol));
    CHECK_FALSE(isee::field_newer_than(s, 7, protocol));
    s.scale_ground_friction = 0.8;
    CHECK(isee::field_newer_than(s, 3, protocol) == std::optional<std::string>("scale (1.4)"));
    CHECK_FALSE(isee::field_newer_than(s, 4, protocol));
  }
  // Since 1.4 the two protocols count their own minors: motor_speed is isee.sim 1.5, isee.farm 1.7
  // (whose 1.5 and 1.6 added fitness terms).
  EpisodeSettings s;
  s.scale_motor_speed = 1.2;
  CHECK(isee::field_newer_than(s, 4, SettingsProtocol::Sim) == std::optional<std::string>("scale.motor_speed (1.5)"));
  CHECK_FALSE(isee::field_newer_than(s, 5, SettingsProtocol::Sim));
  CHECK(isee::field_newer_than(s, 6, SettingsProtocol::Farm) == std::optional<std::string>("scale.motor_speed (1.7)"));
  CHECK_FALSE(isee::field_newer_than(s, 7, SettingsProtocol::Farm));
}
