#pragma once
// Network files: the protobuf JSON mapping of isee.net.v1.Network (docs/protocols/network.md).
// Field names as in the .proto (snake_case), every field printed (defaults too) so a file shows the
// whole network, roles as "INPUT"/"HIDDEN"/"OUTPUT", doubles written so that they read back bit
// for bit (including -0.0).
#include <filesystem>
#include <string>
#include <string_view>

#include "hinton/core/net_spec.hpp"

namespace hinton {

// The file text of `spec` (ends with a newline).
std::string net_to_json(const NetSpec& spec);

// Parses and validates network JSON. Throws NetworkError (an isee::InputError) naming `source`
// and every problem: malformed JSON (with protobuf's message), unknown or repeated keys, wrong
// types, a role that is missing or unknown, non-finite numbers ("NaN", "Infinity"), every
// validation_errors().
NetSpec net_from_json(std::string_view json, const std::string& source);

// File versions of the above; errors name the file. Missing or unreadable files throw
// isee::InputError too.
NetSpec load_net_file(const std::filesystem::path& path);
void save_net_file(const NetSpec& spec, const std::filesystem::path& path);

}  // namespace hinton
