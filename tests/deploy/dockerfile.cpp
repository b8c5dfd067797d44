#include "tests/deploy/dockerfile.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include "tests/deploy/shell.hpp"

namespace deploytest {

Dockerfile Dockerfile::load(const std::filesystem::path& path) {
  std::istringstream in(read_text(path));
  std::vector<std::string> logical;
  std::string line, pending;
  while (std::getline(in, line)) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    if (!line.empty() && line.back() == '\\') {
      pending += line.substr(0, line.size() - 1) + " ";
      continue;
    }
    logical.push_back(pending + line);
    pending.clear();
  }
  if (!pending.empty()) logical.push_back(pending);
  Dockerfile d;
  for (const auto& text : logical) {
    std::istringstream words(text);
    Instruction ins;
    words >> ins.keyword;
    std::transform(ins.keyword.begin(), ins.keyword.end(), ins.keyword.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    for (std::string w; words >> w;) ins.args.push_back(w);
    if (ins.keyword == "FROM") {
      Stage s;
      if (ins.args.size() == 3) s.name = ins.args[2];
      d.stages_.push_back(std::move(s));
    }
    if (d.stages_.empty()) throw std::runtime_error(path.string() + ": " + ins.keyword + " before the first FROM");
    d.stages_.back().instructions.push_back(std::move(ins));
  }
  if (d.stages_.empty()) throw std::runtime_error(path.string() + " has no FROM");
  return d;
}

std::vector<Copy> Dockerfile::copies(const Stage& stage) const {
  std::vector<Copy> all;
  for (const auto& ins : stage.instructions) {
    if (ins.keyword != "COPY") continue;
    Copy c;
    std::vector<std::string> paths;
    for (const auto& a : ins.args) {
      if (a.rfind("--from=", 0) == 0)
        c.from = a.substr(7);
      else if (a.rfind("--", 0) != 0)
        paths.push_back(a);
    }
    if (paths.size() < 2) throw std::runtime_error("COPY needs a source and a destination");
    c.destination = paths.back();
    c.sources.assign(paths.begin(), paths.end() - 1);
    all.push_back(std::move(c));
  }
  return all;
}

std::set<int> Dockerfile::exposed_ports() const {
  std::set<int> ports;
  for (const auto& ins : last_stage().instructions)
    if (ins.keyword == "EXPOSE")
      for (const auto& a : ins.args) ports.insert(std::stoi(a));
  return ports;
}

std::vector<std::string> Dockerfile::env(const Stage& stage) const {
  std::vector<std::string> all;
  for (const auto& ins : stage.instructions)
    if (ins.keyword == "ENV") all.insert(all.end(), ins.args.begin(), ins.args.end());
  return all;
}

}  // namespace deploytest
