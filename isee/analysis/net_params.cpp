#include "isee/analysis/net_params.hpp"

#include <sstream>
#include <stdexcept>

namespace isee::analysis {
namespace {

std::uint32_t id_of(const std::string& s, const std::string& part) {
  try {
    std::size_t used = 0;
    const auto v = std::stoul(s, &used);
    if (used != s.size()) throw std::invalid_argument("");
    return static_cast<std::uint32_t>(v);
  } catch (const std::exception&) {
    throw std::invalid_argument("'" + part + "': '" + s + "' is not a neuron id");
  }
}

}  // namespace

std::vector<ParamRef> parse_params(const std::string& text, const hinton::NetSpec& net) {
  std::vector<ParamRef> out;
  std::stringstream all(text);
  std::string part;
  while (std::getline(all, part, '+')) {
    ParamRef r;
    std::string body = part;
    if (!body.empty() && body.front() == '-') {
      r.sign = -1.0;
      body.erase(0, 1);
    }
    std::vector<std::string> f;
    std::stringstream one(body);
    std::string x;
    while (std::getline(one, x, ':')) f.push_back(x);
    if (f.size() == 2 && f[0] == "b") {
      r.is_bias = true;
      r.a = id_of(f[1], part);
      bool found = false;
      for (const auto& n : net.neurons) found = found || n.id == r.a;
      if (!found) throw std::invalid_argument("'" + part + "': the network has no neuron " + f[1]);
    } else if (f.size() == 3 && f[0] == "w") {
      r.a = id_of(f[1], part);
      r.b = id_of(f[2], part);
      bool found = false;
      for (const auto& s : net.synapses) found = found || (s.source == r.a && s.target == r.b);
      if (!found) throw std::invalid_argument("'" + part + "': the network has no synapse " + f[1] + " -> " + f[2]);
    } else {
      throw std::invalid_argument("'" + part + "' is neither b:ID nor w:SRC:TGT (optionally with a leading -)");
    }
    out.push_back(r);
  }
  if (out.empty()) throw std::invalid_argument("no parameter given");
  return out;
}

double value_of(const hinton::NetSpec& net, const std::vector<ParamRef>& refs) {
  const auto& r = refs.at(0);
  if (r.is_bias) {
    for (const auto& n : net.neurons)
      if (n.id == r.a) return n.bias * r.sign;
  } else {
    for (const auto& s : net.synapses)
      if (s.source == r.a && s.target == r.b) return s.weight * r.sign;
  }
  throw std::invalid_argument("the network has no such parameter");
}

hinton::NetSpec with_value(const hinton::NetSpec& net, const std::vector<ParamRef>& refs, double value) {
  auto out = net;
  for (const auto& r : refs) {
    if (r.is_bias) {
      for (auto& n : out.neurons)
        if (n.id == r.a) n.bias = r.sign * value;
    } else {
      for (auto& s : out.synapses)
        if (s.source == r.a && s.target == r.b) s.weight = r.sign * value;
    }
  }
  return out;
}

}  // namespace isee::analysis
