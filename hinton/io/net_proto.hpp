#pragma once
// Conversion between NetSpec (hinton core) and isee.net.v1.Network (proto/network.proto), the one
// place where the network schema meets the core types; used for files and for the wire.
#include <string>

#include "hinton/core/net_spec.hpp"
#include "proto/network.pb.h"

namespace hinton {

namespace pb = isee::net::v1;

// Lossless: every field of the spec is copied (doubles bit for bit, -0.0 included).
pb::Network to_proto(const NetSpec& spec);

// Converts and validates (validation_errors plus what only the message can get wrong: a role that
// is ROLE_UNSPECIFIED or not in the enum). Throws NetworkError naming `source` and every problem.
NetSpec to_spec(const pb::Network& message, const std::string& source = "network message");

}  // namespace hinton
