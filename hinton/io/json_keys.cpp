#include "hinton/io/json_keys.hpp"

#include <set>

namespace hinton {
namespace {

struct Frame {
  bool is_object = false;
  std::string path;            // where this container sits, e.g. "neurons[2]"
  std::set<std::string> keys;  // objects: keys seen so far
  std::string key;             // objects: key of the value being read
  bool expect_key = true;      // objects: next string is a key
  std::size_t index = 0;       // arrays: index of the value being read
};

// Path of the value about to be read inside `frame`.
std::string child_path(const Frame& frame) {
  if (frame.is_object) return frame.path.empty() ? frame.key : frame.path + "." + frame.key;
  return frame.path + "[" + std::to_string(frame.index) + "]";
}

// Reads the JSON string starting at json[i] == '"'; returns its raw content, leaves i on the
// closing quote. Escapes are kept as written: equal keys are spelt equally in practice.
std::string read_string(std::string_view json, std::size_t& i) {
  std::string text;
  for (++i; i < json.size() && json[i] != '"'; ++i) {
    if (json[i] == '\\' && i + 1 < json.size()) text.push_back(json[i++]);
    text.push_back(json[i]);
  }
  return text;
}

}  // namespace

std::vector<std::string> duplicate_key_errors(std::string_view json) {
  std::vector<std::string> errors;
  std::vector<Frame> stack;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (c == '{' || c == '[') {
      Frame frame;
      frame.is_object = c == '{';
      frame.path = stack.empty() ? std::string() : child_path(stack.back());
      stack.push_back(std::move(frame));
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',') {
      if (stack.empty()) continue;
      if (stack.back().is_object)
        stack.back().expect_key = true;
      else
        ++stack.back().index;
    } else if (c == '"') {
      std::string text = read_string(json, i);
      if (stack.empty() || !stack.back().is_object || !stack.back().expect_key) continue;
      Frame& object = stack.back();
      object.expect_key = false;
      if (!object.keys.insert(text).second) {
        errors.push_back((object.path.empty() ? std::string("top level") : object.path) + ": duplicate key '" + text +
                         "'");
      }
      object.key = std::move(text);
    }
  }
  return errors;
}

}  // namespace hinton
