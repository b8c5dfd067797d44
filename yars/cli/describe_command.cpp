#include "yars/cli/describe_command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>

#include "yars/load/robot_loader.hpp"

namespace yars {
namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

// Shortest text that reads back as the same double; null for an unbounded range (JSON has no
// infinity).
std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

std::string fixed(double v, int width, int precision) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%*.*f", width, precision, v);
  return buf;
}

// A range end for the table: -1, 0.5, inf.
std::string short_number(double v, int width) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%*g", width, v);
  return buf;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string description_json(const RobotDescription& d) {
  std::string out = "{\"robot\": " + json_string(d.robot) + ", \"mass_kg\": " + number(d.mass_kg) +
                    ", \"control_period_s\": " + number(d.control_period_s) + ",\n \"motors\": [";
  for (std::size_t i = 0; i < d.motors.size(); ++i)
    out += std::string(i ? ",\n  " : "\n  ") + "{\"name\": " + json_string(d.motors[i].name) +
           ", \"min_rad\": " + number(d.motors[i].min_rad) + ", \"max_rad\": " + number(d.motors[i].max_rad) + "}";
  out += "],\n \"sensors\": [";
  for (std::size_t i = 0; i < d.sensors.size(); ++i)
    out += std::string(i ? ",\n  " : "\n  ") + "{\"name\": " + json_string(d.sensors[i].name) +
           ", \"min\": " + number(d.sensors[i].min) + ", \"max\": " + number(d.sensors[i].max) +
           ", \"unit\": " + json_string(d.sensors[i].unit) + "}";
  out += "],\n \"observables\": [";
  for (std::size_t i = 0; i < d.observables.size(); ++i)
    out += std::string(i ? ",\n  " : "\n  ") + "{\"name\": " + json_string(d.observables[i].name) +
           ", \"unit\": " + json_string(d.observables[i].unit) + "}";
  return out + "]}\n";
}

std::string description_table(const RobotDescription& d) {
  std::string out = "robot " + d.robot + ", mass " + fixed(d.mass_kg, 0, 3) + " kg, control period " +
                    fixed(d.control_period_s * 1000.0, 0, 1) + " ms\n\nmotors (command -1 .. 1 -> angle):\n";
  for (const auto& m : d.motors)
    out += "  " + pad(m.name, 14) +
           (m.min_rad == 0.0 && m.max_rad == 0.0 ? std::string("    (not a joint)")
                                                 : fixed(m.min_rad, 8, 4) + " .. " + fixed(m.max_rad, 7, 4) + " rad") +
           "\n";
  out += "\nsensors:\n";
  for (const auto& s : d.sensors)
    out += "  " + pad(s.name, 14) + short_number(s.min, 5) + " .. " + short_number(s.max, 0) + "\n";
  out += "\nobservables:\n";
  for (const auto& o : d.observables) out += "  " + pad(o.name, 14) + o.unit + "\n";
  return out;
}

void add_describe_command(isee::Program& program) {
  struct Args {
    std::string robot = "aibo";
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = program.add_command("describe", "Print a robot's sensors, motors and observables", [args] {
    const auto model = load_robot(args->robot);
    const RobotDescription d = describe(*model);
    const std::string text = args->json ? description_json(d) : description_table(d);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return isee::kExitOk;
  });
  cmd->add_option("--robot", args->robot,
                  "Robot name (aibo, aibo-nopaws, arm, single-pole, double-pole) or path to a .urdf/.yaml file")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON instead of a table");
}

}  // namespace yars
