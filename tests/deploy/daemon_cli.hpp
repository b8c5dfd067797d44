#pragma once
// Checks the command lines of the deployment files against the built programs themselves.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tests/deploy/shell.hpp"

namespace deploytest {

// Long options ("--bind") that a CLI11 --help text lists.
std::set<std::string> options_in_help(const std::string& help);
// Subcommands listed under "Subcommands:" in a CLI11 --help text.
std::set<std::string> subcommands_in_help(const std::string& help);

// What is wrong with argv as a command line of a built program (ISEE_BIN_DIR): an unknown program
// or subcommand, an option its --help does not list, or a value its parser refuses (checked by
// running the same command line with --help added: CLI11 parses and validates every option before
// it prints help, but lets unknown options through then, hence the listing). Empty when fine.
std::vector<std::string> command_line_problems(const std::vector<std::string>& argv);

// Runs deploy/isee-evosun with `args` in `dir`, with a stand-in evosun first on PATH that prints
// its arguments one per line.
Outcome run_entrypoint(const std::vector<std::string>& args, const std::filesystem::path& dir);
std::vector<std::string> lines_of(const std::string& text);

// The program command lines a container runs: for the isee-evosun entrypoint the two evosun
// command lines it execs, for a new run and for a resumed one (with its run directory moved into
// `scratch`, where the resumed case gets a run.db); any other argv as it is.
std::vector<std::vector<std::string>> program_command_lines(const std::vector<std::string>& argv,
                                                            const std::filesystem::path& scratch);

}  // namespace deploytest
