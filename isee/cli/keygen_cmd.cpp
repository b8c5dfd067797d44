// `isee keygen --out DIR --name NAME [--name NAME...] [--force]`: CURVE key pairs for the farm's
// daemons and clients (docs/protocols/farm.md, "Security"). Writes DIR/NAME.key (secret, mode
// 0600) and DIR/NAME.pub (public), and prints "NAME PUBLIC-KEY" per pair on stdout.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "common/curve_keys.hpp"
#include "isee/cli/commands.hpp"

namespace isee::cli {

void add_keygen_command(Program& program) {
  struct Args {
    std::string out;
    std::vector<std::string> names;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = program.add_command("keygen", "Write CURVE key pairs (NAME.key secret, NAME.pub public)", [a] {
    // Check every name before writing any, so a refusal leaves nothing half done.
    for (const auto& name : a->names)
      for (const char* ext : {".key", ".pub"})
        if (!a->force && std::filesystem::exists(std::filesystem::path(a->out) / (name + ext)))
          throw InputError("'" + (std::filesystem::path(a->out) / (name + ext)).string() +
                           "' exists; give --force to replace it");
    for (const auto& name : a->names) {
      const auto keys = curve::generate_key_pair();
      curve::write_key_pair(a->out, name, keys, a->force);
      spdlog::info("wrote {0}/{1}.key (secret, mode 0600) and {0}/{1}.pub", a->out, name);
      std::printf("%s %s\n", name.c_str(), keys.public_key.c_str());
    }
    return kExitOk;
  });
  cmd->add_option("--out", a->out, "Directory for the key files (created if missing)")->required();
  cmd->add_option("--name", a->names, "Name of a key pair, e.g. evosun, yars, worker (repeat for several)")->required();
  cmd->add_flag("--force", a->force, "Replace existing key files");
}

}  // namespace isee::cli
