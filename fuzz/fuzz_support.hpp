#pragma once
// Shared by the fuzz targets: the frame layout of multi-message inputs and the invariant check.
//
// A target that handles a conversation (several messages on one connection) reads its input as
// frames: a 2-byte little-endian length, then that many bytes (fewer if the input ends first),
// repeated. The corpus generator (fuzz/make_corpus.cpp) writes this layout; any byte string is
// still a valid input, so mutations never need to respect it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <google/protobuf/stubs/logging.h>
#include <spdlog/spdlog.h>

namespace isee::fuzz {

// Daemons log what they refuse; a campaign of millions of inputs must not. Call once per target:
//   static const bool quiet = isee::fuzz::quiet();
inline bool quiet() {
  spdlog::set_level(spdlog::level::off);
  google::protobuf::SetLogHandler(nullptr);
  return true;
}

inline std::vector<std::string> split_frames(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> frames;
  std::size_t at = 0;
  while (at < size) {
    std::size_t len = data[at];
    if (at + 1 < size) len |= std::size_t{data[at + 1]} << 8;
    at += 2;
    if (at > size) at = size;
    if (len > size - at) len = size - at;
    frames.emplace_back(reinterpret_cast<const char*>(data + at), len);
    at += len;
  }
  return frames;
}

inline std::string join_frames(const std::vector<std::string>& frames) {
  std::string out;
  for (const auto& f : frames) {
    const std::size_t len = f.size() > 0xffff ? 0xffff : f.size();
    out += static_cast<char>(len & 0xff);
    out += static_cast<char>(len >> 8);
    out.append(f, 0, len);
  }
  return out;
}

// A broken invariant: print it and abort, so libFuzzer and the replay driver report the input.
[[noreturn]] inline void fail(const char* what, const char* file, int line, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz invariant broken at %s:%d: %s %s\n", file, line, what, detail.c_str());
  std::abort();
}

inline std::string detail(const char* why, const std::string& more = {}) {
  return more.empty() ? std::string("(") + why + ")" : std::string("(") + why + ": " + more + ")";
}

}  // namespace isee::fuzz

// FUZZ_CHECK(condition, "why it must hold" [, std::string detail])
#define FUZZ_CHECK(cond, ...)                                                                      \
  do {                                                                                             \
    if (!(cond)) ::isee::fuzz::fail(#cond, __FILE__, __LINE__, ::isee::fuzz::detail(__VA_ARGS__)); \
  } while (0)
