// Network files (docs/protocols/network.md) as hinton, evosun and isee load them:
// hinton::net_from_json on arbitrary text. Invariants: it returns a network or throws
// isee::InputError (NetworkError) and nothing else; an accepted network writes back to JSON that
// reads back to the same network, whose text is again the same (a fixed point).
#include "common/app.hpp"
#include "fuzz/fuzz_support.hpp"
#include "hinton/io/net_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = isee::fuzz::quiet();
  (void)quiet;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hinton::NetSpec spec;
  try {
    spec = hinton::net_from_json(text, "fuzz.json");
  } catch (const isee::InputError&) {
    return 0;  // refused, naming the problem
  }
  const std::string json = hinton::net_to_json(spec);
  hinton::NetSpec again;
  try {
    again = hinton::net_from_json(json, "rewritten.json");
  } catch (const isee::InputError& e) {
    isee::fuzz::fail("an accepted network's own JSON reads back", __FILE__, __LINE__, e.what());
  }
  FUZZ_CHECK(hinton::net_to_json(again) == json, "write, read, write is a fixed point");
  return 0;
}
