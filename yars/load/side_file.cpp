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

// `cart_pole:` (docs/robot.md): the parameters of cart_pole.hpp, the defaults those of the
// double pole of the literature.
void read_cart_pole(const Reader& r, const YAML::Node& n, SideFile& s) {
  r.only(n, "cart_pole",
         {"poles", "cart_mass_kg", "pole_mass_kg", "pole_length_m", "force_n", "cart_friction", "pole_friction",
          "track_half_m", "start_angle_rad", "sensor_scale"});
  CartPole p;
  r.get(n, "poles", "cart_pole", p.poles);
  if (p.poles != 1 && p.poles != 2) r.fail("cart_pole.poles", "must be 1 or 2");
  r.get(n, "cart_mass_kg", "cart_pole", p.cart_mass_kg);
  r.positive(p.cart_mass_kg, "cart_pole.cart_mass_kg");
  for (const char* key : {"pole_mass_kg", "pole_length_m"}) {
    const YAML::Node list = n[key];
    if (!list) continue;
    const std::string name = std::string("cart_pole.") + key;
    if (!list.IsSequence() || list.size() != static_cast<std::size_t>(p.poles))
      r.fail(name, "must be a list of " + std::to_string(p.poles) + " number(s), one per pole");
    auto& out = std::string(key) == "pole_mass_kg" ? p.pole_mass_kg : p.pole_length_m;
    for (std::size_t i = 0; i < list.size(); ++i) {
      double v = 0;
      try {
        v = list[i].as<double>();
      } catch (const YAML::Exception&) {
        r.fail(name + "[" + std::to_string(i) + "]", "is not a number");
      }
      r.positive(v, name + "[" + std::to_string(i) + "]");
      if (!std::isfinite(v)) r.fail(name + "[" + std::to_string(i) + "]", "is not finite");
      out[i] = v;
    }
  }
  r.get(n, "force_n", "cart_pole", p.force_n);
  r.get(n, "cart_friction", "cart_pole", p.cart_friction);
  r.get(n, "pole_friction", "cart_pole", p.pole_friction);
  r.get(n, "track_half_m", "cart_pole", p.track_half_m);
  r.get(n, "start_angle_rad", "cart_pole", p.start_angle_rad);
  if (p.force_n < 0.0) r.fail("cart_pole.force_n", "must be >= 0");
  if (p.cart_friction < 0.0) r.fail("cart_pole.cart_friction", "must be >= 0");
  if (p.pole_friction < 0.0) r.fail("cart_pole.pole_friction", "must be >= 0");
  r.positive(p.track_half_m, "cart_pole.track_half_m");
  if (const YAML::Node sc = n["sensor_scale"]) {
    r.only(sc, "cart_pole.sensor_scale", {"x_m", "v_m_s", "angle_rad", "omega_rad_s"});
    r.get(sc, "x_m", "cart_pole.sensor_scale", p.scale_x_m);
    r.get(sc, "v_m_s", "cart_pole.sensor_scale", p.scale_v_m_s);
    r.get(sc, "angle_rad", "cart_pole.sensor_scale", p.scale_angle_rad);
    r.get(sc, "omega_rad_s", "cart_pole.sensor_scale", p.scale_omega_rad_s);
    r.positive(p.scale_x_m, "cart_pole.sensor_scale.x_m");
    r.positive(p.scale_v_m_s, "cart_pole.sensor_scale.v_m_s");
    r.positive(p.scale_angle_rad, "cart_pole.sensor_scale.angle_rad");
    r.positive(p.scale_omega_rad_s, "cart_pole.sensor_scale.omega_rad_s");
  }
  s.cart_pole = p;
}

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
          "capsule_links", "exclude_links", "cart_pole"});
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
  if (const YAML::Node n = root["cart_pole"]) {
    r.only(root, "",
           {"robot", "control_period_s", "physics", "sensors", "fall", "cart_pole"});  // no URDF, motors, contacts
    read_cart_pole(r, n, s);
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
