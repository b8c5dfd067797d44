#include "tests/deploy/daemon_cli.hpp"

#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "tests/deploy/deploy_model.hpp"

namespace deploytest {
namespace {

// Programs and whether their first argument is a subcommand.
const std::map<std::string, bool> kPrograms = {{"evosun", false}, {"hinton", true}, {"yars", true}, {"isee", true}};

std::string program_path(const std::string& name) { return (bin_dir() / name).string(); }

}  // namespace

std::set<std::string> options_in_help(const std::string& help) {
  // Option lines start with the names: "  -h,--help  ..." or "  --bind TEXT=...".
  static const std::regex kOptionLine(R"(^\s+(-[A-Za-z0-9],)?(--[A-Za-z0-9][A-Za-z0-9-]*))");
  std::set<std::string> names;
  std::istringstream in(help);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, kOptionLine)) names.insert(m[2].str());
  return names;
}

std::set<std::string> subcommands_in_help(const std::string& help) {
  static const std::regex kSubcommandLine(R"(^  ([a-z][a-z0-9-]*)(\s|$))");
  std::set<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool listing = false;
  std::smatch m;
  while (std::getline(in, line)) {
    if (line == "Subcommands:")
      listing = true;
    else if (listing && std::regex_search(line, m, kSubcommandLine))
      names.insert(m[1].str());
    else if (listing && !line.empty() && line[0] != ' ')
      listing = false;
  }
  return names;
}

std::vector<std::string> command_line_problems(const std::vector<std::string>& argv) {
  if (argv.empty()) return {"empty command line"};
  const auto program = kPrograms.find(argv[0]);
  if (program == kPrograms.end()) return {"'" + argv[0] + "' is not one of the isee programs"};
  std::vector<std::string> head = {program_path(argv[0])};
  std::size_t first_option = 1;
  if (program->second) {
    if (argv.size() < 2) return {argv[0] + " needs a subcommand"};
    // CLI11 takes an unknown subcommand for an extra argument, which --help lets through.
    const auto top = sh(quote(program_path(argv[0])) + " --help");
    if (!subcommands_in_help(top.out).count(argv[1])) return {argv[0] + " has no subcommand '" + argv[1] + "'"};
    head.push_back(argv[1]);
    first_option = 2;
  }
  std::vector<std::string> help_argv = head;
  help_argv.push_back("--help");
  const auto help = sh(quote_all(help_argv));
  if (help.code != 0)
    return {"`" + quote_all(help_argv) + "` exited with " + std::to_string(help.code) + ": " + help.err};
  const auto known = options_in_help(help.out);
  std::vector<std::string> problems;
  for (std::size_t i = first_option; i < argv.size(); ++i) {
    if (argv[i].rfind("--", 0) != 0) continue;
    const auto name = argv[i].substr(0, argv[i].find('='));
    if (!known.count(name))
      problems.push_back(argv[0] + (program->second ? " " + argv[1] : "") + " has no option " + name);
  }
  std::vector<std::string> checked = head;
  checked.insert(checked.end(), argv.begin() + static_cast<long>(first_option), argv.end());
  checked.push_back("--help");
  const auto parse = sh(quote_all(checked));
  if (parse.code != 0) problems.push_back("`" + quote_all(checked) + "` refused: " + parse.err);
  return problems;
}

Outcome run_entrypoint(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  const auto fake_bin = dir / "fake-bin";
  std::filesystem::create_directories(fake_bin);
  write_text(fake_bin / "evosun", "#!/bin/sh\nfor a; do printf '%s\\n' \"$a\"; done\n");
  std::filesystem::permissions(fake_bin / "evosun", std::filesystem::perms::owner_all);
  std::vector<std::string> argv = {(deploy_dir() / "isee-evosun").string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return sh("cd " + quote(dir.string()) + " && PATH=" + quote(fake_bin.string()) + ":\"$PATH\" " + quote_all(argv));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::vector<std::vector<std::string>> program_command_lines(const std::vector<std::string>& argv,
                                                            const std::filesystem::path& scratch) {
  if (argv.empty() || argv[0] != "isee-evosun") return {argv};
  std::vector<std::string> args(argv.begin() + 1, argv.end());
  const auto run_dir = scratch / "run";
  bool moved = false;
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--run-dir") {
      args[i + 1] = run_dir.string();
      moved = true;
    }
  if (!moved) throw std::runtime_error("isee-evosun without --run-dir DIR: " + quote_all(argv));
  std::vector<std::vector<std::string>> lines;
  for (const bool resumed : {false, true}) {
    if (resumed) {
      std::filesystem::create_directories(run_dir);
      write_text(run_dir / "run.db", "");
    }
    const auto o = run_entrypoint(args, scratch);
    if (o.code != 0) throw std::runtime_error("isee-evosun " + quote_all(args) + " failed: " + o.err);
    auto evosun = lines_of(o.out);
    evosun.insert(evosun.begin(), "evosun");
    lines.push_back(std::move(evosun));
  }
  std::filesystem::remove_all(run_dir);
  return lines;
}

}  // namespace deploytest
