#pragma once
// Graphviz DOT of a network in the thesis' conventions (Fig. 2.2): INPUT neurons red, HIDDEN blue,
// OUTPUT green (filled circles labelled "<id>\n<name>"); excitatory synapses (w > 0) red,
// inhibitory (w < 0) blue, w == 0 gray, each labelled with its weight (%.3g); self-loops drawn;
// neurons with a module tag grouped in one cluster per module.
#include <filesystem>
#include <string>

#include "hinton/core/net_spec.hpp"

namespace hinton {

std::string net_to_dot(const NetSpec& spec);

// Renders DOT text to an SVG file with Graphviz (`dot -Tsvg`, found in PATH). Throws
// isee::InputError if `dot` is not installed, fails, or the file cannot be written.
void render_svg(const std::string& dot, const std::filesystem::path& svg_path);
// The same drawing as SVG text (through a temporary file), for pages that inline it.
std::string dot_to_svg(const std::string& dot);

}  // namespace hinton
