#include "yars/load/side_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "common/app.hpp"

namespace yars {
namespace {

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : file_(path.empty() ? std::string("side file") : path.string()) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw isee::InputError(file_ + ": " + (key.empty() ? "" : "'" + key + "' ") + what);
  }

  // Rejects keys of a map that are not in `known`.
  void only(const YAML::Node& map, const std::string& where, std::initializer_list<const char*> known) const {
    if (!map.IsMap()) fail(where, "must be a mapping");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      bool ok = false;
      std::string list;
      for (const char* n : known) {
        ok = ok || k == n;
        list += (list.empty() ? "" : ", ") + std::string(n);
      }
      if (!ok) fail(where.empty() ? k : where + "." + k, "is not a known key (known: " + list + ")");
    }
  }

  template <typename T>
  void get(const YAML::Node& map, const char* key, const std::string& where, T& out) const {
    const YAML::Node n = map[key];
    if (!n) return;
    const std::string name = where.empty() ? key : where + "." + key;
    try {
      out = n.as<T>();
    } catch (const YAML::Exception&) {
      fail(name, "has the wrong type (line " + std::to_string(n.Mark().line + 1) + ")");
    }
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(out)) fail(name, "is not finite");
  }

  std::vector<std::string> strings(const YAML::Node& map, const char* key, const std::string& where) const {
    std::vector<std::string> out;
    const YAML::Node n = map[key];
    if (!n) return out;
    if (!n.IsSequence()) fail(where.empty() ? key : where + "." + key, "must be a list");
    for (const auto& item : n) out.push_back(item.as<std::string>());
    return out;
  }

  void positive(double v, const std::string& name) const {
    if (!(v > 0.0)) fail(name, "must be > 0");
  }

 private:
  std::string file_;
};

SideFile parse_side_file_unchecked(const std::string& text, const std::filesystem::path& path) {
  Reader r(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    r.fail("", "is not valid YAML: " + std::string(e.what()));
  }
  SideFile s;
  s.path = path;
  if (root.IsNull()) return s;
  r.only(root, "",
         {"robot", "urdf", "control_period_s", "physics", "motors", "servo", "sensors", "contact", "fall",
          "capsule_links", "exclude_links"});
  RobotModel& d = s.defaults;
  if (root["robot"]) s.robot = root["robot"].as<std::string>();
  if (root["urdf"]) s.urdf = root["urdf"].as<std::string>();
  r.get(root, "control_period_s", "", d.control_period_s);
  r.positive(d.control_period_s, "control_period_s");
  if (root["motors"]) s.motors = r.strings(root, "motors", "");
  s.capsule_links = r.strings(root, "capsule_links", "");
  s.exclude_links = r.strings(root, "exclude_links", "");

  if (const YAML::Node n = root["physics"]) {
    r.only(n, "physics", {"substeps", "gravity", "erp", "cfm", "start_clearance_m"});
    r.get(n, "substeps", "physics", d.substeps);
    r.get(n, "gravity", "physics", d.gravity);
    r.get(n, "erp", "physics", d.erp);
    r.get(n, "cfm", "physics", d.cfm);
    r.get(n, "start_clearance_m", "physics", d.start_clearance_m);
    if (d.substeps < 1 || d.substeps > 1000) r.fail("physics.substeps", "must be in [1, 1000]");
    if (!(d.erp > 0.0 && d.erp <= 1.0)) r.fail("physics.erp", "must be in (0, 1]");
    if (d.cfm < 0.0) r.fail("physics.cfm", "must be >= 0");
  }
  if (const YAML::Node n = root["servo"]) {
    r.only(n, "servo", {"kp", "kd", "stop_margin_rad"});
    r.get(n, "kp", "servo", d.servo.kp);
    r.get(n, "kd", "servo", d.servo.kd);
    r.get(n, "stop_margin_rad", "servo", s.stop_margin_rad);
    r.positive(d.servo.kp, "servo.kp");
    r.positive(d.servo.kd, "servo.kd");
    if (s.stop_margin_rad < 0.0) r.fail("servo.stop_margin_rad", "must be >= 0");
  }
  if (const YAML::Node n = root["sensors"]) {
    r.only(n, "sensors", {"noise_sigma"});
    r.get(n, "noise_sigma", "sensors", d.sensor_noise);
    if (d.sensor_noise < 0.0) r.fail("sensors.noise_sigma", "must be >= 0");
  }
  if (const YAML::Node n = root["contact"]) {
    r.only(n, "contact", {"enabled", "threshold_n", "mu", "kp", "kd", "max_contacts", "sensors"});
    r.get(n, "enabled", "contact", d.contact_sensors_enabled);
    r.get(n, "threshold_n", "contact", d.contact.threshold_n);
    r.get(n, "mu", "contact", d.contact.mu);
    r.get(n, "kp", "contact", d.contact.kp);
    r.get(n, "kd", "contact", d.contact.kd);
    r.get(n, "max_contacts", "contact", d.contact.max_contacts);
    if (d.contact.threshold_n < 0.0) r.fail("contact.threshold_n", "must be >= 0");
    if (d.contact.mu < 0.0) r.fail("contact.mu", "must be >= 0");
    r.positive(d.contact.kp, "contact.kp");
    if (d.contact.kd < 0.0) r.fail("contact.kd", "must be >= 0");
    if (d.contact.max_contacts < 1 || d.contact.max_contacts > 64) r.fail("contact.max_contacts", "must be in [1, 64]");
    if (const YAML::Node list = n["sensors"]) {
      if (!list.IsSequence()) r.fail("contact.sensors", "must be a list");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string where = "contact.sensors[" + std::to_string(i) + "]";
        r.only(list[i], where, {"name", "link"});
        ContactSensor c;
        r.get(list[i], "name", where, c.name);
        r.get(list[i], "link", where, c.link);
        if (c.name.empty() || c.link.empty()) r.fail(where, "needs a name and a link");
        s.contact_sensors.push_back(c);
      }
    }
  }
  if (const YAML::Node n = root["fall"]) {
    r.only(n, "fall", {"min_height_m", "max_tilt_rad"});
    r.get(n, "min_height_m", "fall", d.fall.min_height_m);
    r.get(n, "max_tilt_rad", "fall", d.fall.max_tilt_rad);
    r.positive(d.fall.max_tilt_rad, "fall.max_tilt_rad");
  }
  return s;
}

}  // namespace

SideFile parse_side_file(const std::string& text, const std::filesystem::path& path) {
  try {
    return parse_side_file_unchecked(text, path);
  } catch (const YAML::Exception& e) {  // e.g. a list where a scalar belongs
    throw isee::InputError((path.empty() ? std::string("side file") : path.string()) + ": " + e.what());
  }
}

SideFile read_side_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw isee::InputError(path.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_side_file(text.str(), path);
}

}  // namespace yars
