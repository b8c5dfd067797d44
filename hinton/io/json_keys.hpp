#pragma once
// Duplicate object keys in JSON text. protobuf's JSON parser silently keeps the last of
// {"weight": 1, "weight": 2}; a network file with such a typo must be rejected instead.
#include <string>
#include <string_view>
#include <vector>

namespace hinton {

// One message per repeated key, naming its place, e.g. "synapses[3]: duplicate key 'weight'".
// Assumes syntactically valid JSON (run it after the parser accepted the text); never throws.
std::vector<std::string> duplicate_key_errors(std::string_view json);

}  // namespace hinton
