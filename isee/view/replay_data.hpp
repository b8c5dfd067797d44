#pragma once
// The data of a replay page, format "isee.replay" version 1 (docs/viewing.md): the robot's bodies
// and shapes, the barriers, every tick's body poses (base64 of little-endian float64 positions and
// float32 quaternions), paw contacts, the charts' series and the network drawing with every
// neuron's output. Pure: the SVG drawing is made by the caller.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"
#include "isee/view/recording.hpp"

namespace isee::view {

struct ReplayOptions {
  std::string title;
  std::vector<std::uint32_t> chart_neurons;  // neurons plotted under the scene; empty = the outputs
  std::string network_svg;                   // Graphviz drawing of the network (net_to_dot); empty = none
};

// Throws isee::InputError for a chart neuron the network does not have.
nlohmann::json replay_data(const Recording& recording, const hinton::NetSpec& net, const ReplayOptions& options);

// Standard base64 (RFC 4648, with padding).
std::string base64(const void* data, std::size_t size);

}  // namespace isee::view
