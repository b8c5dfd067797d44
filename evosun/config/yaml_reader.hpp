#pragma once
// Strict reading of YAML maps: every key must be known, every value of the right type and range;
// errors name the file, line, column and the key path ("evaluation.fitness[1].kind").
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "common/app.hpp"

namespace evosun::yaml {

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& what) const {
    const auto mark = node.Mark();
    std::string where = origin_;
    if (mark.line >= 0) where += ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
    throw isee::InputError(where + ": " + (path.empty() ? "" : "'" + path + "': ") + what);
  }

  // Checks that `node` is a map whose keys are all in `allowed`.
  void expect_map(const YAML::Node& node, const std::string& path, std::initializer_list<const char*> allowed) const {
    std::vector<std::string> keys(allowed.begin(), allowed.end());
    expect_map(node, path, keys);
  }
  void expect_map(const YAML::Node& node, const std::string& path, const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, path, "must be a mapping");
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const auto key = key_of(kv.first, path);
      if (!seen.insert(key).second) fail(kv.first, join(path, key), "repeated key (YAML keys must be unique)");
      bool known = false;
      for (const auto& a : allowed) known = known || a == key;
      if (!known) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, join(path, key), "unknown key (allowed: " + list + ")");
      }
    }
  }

  // A mapping key as text; YAML also allows a list or a mapping as a key, which no file of ours uses.
  std::string key_of(const YAML::Node& key, const std::string& path) const {
    if (!key.IsScalar()) fail(key, path, "a key must be a plain name, not a list or a mapping");
    return key.Scalar();
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  template <class T>
  T scalar(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) fail(node, path, "must be a single value");
    try {
      if constexpr (std::is_same_v<T, bool>) {
        return node.as<bool>();
      } else if constexpr (std::is_integral_v<T>) {
        const auto text = node.Scalar();
        if (!text.empty() && text[0] == '-' && std::is_unsigned_v<T>) fail(node, path, "must not be negative");
        return node.as<T>();
      } else if constexpr (std::is_floating_point_v<T>) {
        const T v = node.as<T>();
        if (!std::isfinite(v)) fail(node, path, "must be a finite number");
        return v;
      } else {
        return node.as<T>();
      }
    } catch (const YAML::Exception&) {
      fail(node, path, std::string("'") + node.Scalar() + "' is not " + type_name<T>());
    }
  }

  template <class T>
  std::optional<T> optional(const YAML::Node& map, const std::string& path, const char* key) const {
    const auto n = map[key];
    if (!n || n.IsNull()) return std::nullopt;
    return scalar<T>(n, join(path, key));
  }

  template <class T>
  void read(const YAML::Node& map, const std::string& path, const char* key, T& out) const {
    if (auto v = optional<T>(map, path, key)) out = *v;
  }

  // Like read() with a range check [lo, hi].
  template <class T>
  void read(const YAML::Node& map, const std::string& path, const char* key, T& out, T lo, T hi) const {
    if (auto v = optional<T>(map, path, key)) {
      if (*v < lo || *v > hi)
        fail(map[key], join(path, key),
             "= " + std::to_string(*v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      out = *v;
    }
  }

  const std::string& origin() const { return origin_; }

 private:
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, bool>)
      return "true or false";
    else if constexpr (std::is_integral_v<T>)
      return "a whole number";
    else if constexpr (std::is_floating_point_v<T>)
      return "a number";
    else
      return "a string";
  }
  std::string origin_;
};

}  // namespace evosun::yaml
