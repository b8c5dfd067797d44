#pragma once
// Reads deploy/Dockerfile far enough for the consistency checks: its instructions per stage, with
// continuation lines joined and comments dropped.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace deploytest {

struct Instruction {
  std::string keyword;            // upper case: FROM, COPY, RUN, ENV, EXPOSE, ...
  std::vector<std::string> args;  // split at white space (enough for this file: no quoted spaces)
};

struct Stage {
  std::string name;  // "AS name", or empty
  std::vector<Instruction> instructions;
};

struct Copy {
  std::string from;                  // --from=STAGE, or empty for the build context
  std::vector<std::string> sources;  // as written
  std::string destination;
};

class Dockerfile {
 public:
  static Dockerfile load(const std::filesystem::path& path);
  const std::vector<Stage>& stages() const { return stages_; }
  const Stage& last_stage() const { return stages_.back(); }
  std::vector<Copy> copies(const Stage& stage) const;
  std::set<int> exposed_ports() const;                     // EXPOSE of the last stage
  std::vector<std::string> env(const Stage& stage) const;  // "NAME=VALUE" words of ENV

 private:
  std::vector<Stage> stages_;
};

}  // namespace deploytest
