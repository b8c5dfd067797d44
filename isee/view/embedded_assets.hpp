#pragma once
// The files of isee/view/assets, compiled in (embed_assets.cmake writes the definition).
#include <span>
#include <string_view>

namespace isee::view {

struct EmbeddedAsset {
  std::string_view name;  // file name, e.g. "replay.js"
  std::string_view text;
};

std::span<const EmbeddedAsset> embedded_assets();

}  // namespace isee::view
