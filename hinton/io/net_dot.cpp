#include "hinton/io/net_dot.hpp"

#include <cstdio>
#include <map>

namespace hinton {
namespace {

constexpr const char* kInputColor = "red";
constexpr const char* kHiddenColor = "blue";
constexpr const char* kOutputColor = "green";
constexpr const char* kExcitatoryColor = "red";
constexpr const char* kInhibitoryColor = "blue";
constexpr const char* kZeroColor = "gray";

const char* fill_color(Role role) {
  switch (role) {
    case Role::Input: return kInputColor;
    case Role::Hidden: return kHiddenColor;
    case Role::Output: return kOutputColor;
  }
  return "white";
}

// Content of a DOT double-quoted string.
std::string dot_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out.push_back('\\');
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out.push_back(c);
  }
  return out + "\"";
}

std::string compact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

std::string node_line(const Neuron& n) {
  // The label is built unescaped and quoted once; "\n" becomes DOT's line break. Appending (not
  // operator+ chains) also avoids GCC 12's false -Wrestrict on short literals.
  std::string label = std::to_string(n.id);
  if (!n.name.empty()) label.append("\n").append(n.name);
  std::string line("n");
  line.append(std::to_string(n.id))
      .append(" [label=")
      .append(dot_string(label))
      .append(", fillcolor=")
      .append(fill_color(n.role))
      .append(", tooltip=")
      .append(dot_string(std::string(role_name(n.role)) + " bias " + compact(n.bias)))
      .append("];\n");
  return line;
}

}  // namespace

std::string net_to_dot(const NetSpec& spec) {
  std::string dot = "digraph " + dot_string(spec.name.empty() ? "network" : spec.name) + " {\n";
  dot += "  rankdir=LR;\n";
  dot += "  node [shape=circle, style=filled, fontcolor=white, fontsize=10];\n";
  dot += "  edge [fontsize=9];\n";

  std::map<std::string, std::vector<const Neuron*>> by_module;
  for (const Neuron& n : spec.neurons) by_module[n.module].push_back(&n);
  int cluster = 0;
  for (const auto& [module, neurons] : by_module) {
    const bool clustered = !module.empty();
    const std::string indent = clustered ? "    " : "  ";
    if (clustered) {
      dot += "  subgraph cluster_" + std::to_string(cluster++) + " {\n";
      dot += "    label=" + dot_string(module) + ";\n    style=rounded;\n";
    }
    for (const Neuron* n : neurons) dot += indent + node_line(*n);
    if (clustered) dot += "  }\n";
  }

  for (const Synapse& s : spec.synapses) {
    const char* color = s.weight > 0 ? kExcitatoryColor : s.weight < 0 ? kInhibitoryColor : kZeroColor;
    dot += "  n" + std::to_string(s.source) + " -> n" + std::to_string(s.target) + " [color=" + color +
           ", fontcolor=" + color + ", label=" + dot_string(compact(s.weight)) + "];\n";
  }
  dot += "}\n";
  return dot;
}

}  // namespace hinton
