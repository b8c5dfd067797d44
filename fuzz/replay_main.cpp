// Corpus replay for a fuzz target built with the normal compiler (no libFuzzer): runs every file of
// the given corpus directories, then a bounded batch of deterministic mutations of them (bit
// flips, interesting bytes, truncation, insertion, duplication, splicing). ctest runs this for
// every target (label "fuzz"); docs/fuzzing.md has the libFuzzer campaigns.
//
//   <target>-replay [--mutations N] [--seed S] [--save-crash DIR] CORPUS_DIR_OR_FILE...
//
// A crash or broken invariant aborts the process; the signal handler first writes the input that
// caused it to DIR/crash-<target>-<hash> (default: the working directory) and names the file, so
// `<target>-replay FILE` (or the libFuzzer binary with FILE) reproduces it.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

const Bytes* g_current = nullptr;
char g_crash_path[4096] = "crash-input";

// Async-signal-safe: write(2) only.
void on_fatal(int sig) {
  if (g_current) {
    const int fd = ::open(g_crash_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      const auto* p = g_current->data();
      std::size_t left = g_current->size();
      while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n <= 0) break;
        p += n;
        left -= static_cast<std::size_t>(n);
      }
      ::close(fd);
      const char msg[] = "\nreplay: the failing input was written to ";
      (void)!::write(2, msg, sizeof msg - 1);
      (void)!::write(2, g_crash_path, std::strlen(g_crash_path));
      (void)!::write(2, "\n", 1);
    }
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

Bytes read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

std::uint64_t fnv1a(const Bytes& b) {
  std::uint64_t h = 1469598103934665603ull;
  for (auto c : b) h = (h ^ c) * 1099511628211ull;
  return h;
}

constexpr std::uint8_t kInteresting[] = {0x00, 0x01, 0x7f, 0x80, 0xff, 0x08, 0x0a, 0x12, 0x1a, 0x22, 0x2a, 0x10};

// One random edit of the kinds libFuzzer's default mutators make, bounded to `max_len` bytes.
void mutate_once(Bytes& b, const std::vector<Bytes>& corpus, std::mt19937_64& rng, std::size_t max_len) {
  auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  switch (rng() % 8) {
    case 0:  // flip a bit
      if (!b.empty()) b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      break;
    case 1:  // an interesting byte
      if (!b.empty()) b[pick(b.size())] = kInteresting[pick(sizeof kInteresting)];
      break;
    case 2:  // truncate
      b.resize(pick(b.size() + 1));
      break;
    case 3: {  // insert random bytes
      const std::size_t n = 1 + pick(8);
      Bytes ins(n);
      for (auto& c : ins) c = static_cast<std::uint8_t>(rng());
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(pick(b.size() + 1)), ins.begin(), ins.end());
      break;
    }
    case 4: {  // erase a range
      if (b.empty()) break;
      const std::size_t at = pick(b.size());
      const std::size_t n = 1 + pick(std::min<std::size_t>(16, b.size() - at));
      b.erase(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
      break;
    }
    case 5: {  // duplicate a chunk in place
      if (b.empty()) break;
      const std::size_t at = pick(b.size());
      const std::size_t n = 1 + pick(std::min<std::size_t>(64, b.size() - at));
      Bytes chunk(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + n));
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(pick(b.size() + 1)), chunk.begin(), chunk.end());
      break;
    }
    case 6: {  // splice: our head, another input's tail
      const Bytes& other = corpus[pick(corpus.size())];
      const std::size_t cut = pick(b.size() + 1), from = pick(other.size() + 1);
      b.resize(cut);
      b.insert(b.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
      break;
    }
    default: {  // a varint-sized number: lengths and counts in protobuf are varints
      if (b.empty()) break;
      b[pick(b.size())] = static_cast<std::uint8_t>(0x80 | rng());
      break;
    }
  }
  if (b.size() > max_len) b.resize(max_len);
}

int usage(const char* argv0) {
  std::fprintf(stderr, "usage: %s [--mutations N] [--seed S] [--max-len BYTES] [--save-crash DIR] CORPUS...\n", argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  std::size_t mutations = 2000, max_len = 1 << 16;
  std::uint64_t seed = 1;
  std::string crash_dir = ".";
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--mutations")
        mutations = std::stoul(value());
      else if (a == "--seed")
        seed = std::stoull(value());
      else if (a == "--max-len")
        max_len = std::stoul(value());
      else if (a == "--save-crash")
        crash_dir = value();
      else if (a.starts_with("--"))
        return usage(argv[0]);
      else
        inputs.emplace_back(a);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
      return usage(argv[0]);
    }
  }
  if (inputs.empty()) return usage(argv[0]);

  std::vector<Bytes> corpus;
  for (const auto& p : inputs) {
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());  // a fixed order: the mutations depend on it
      for (const auto& f : files) corpus.push_back(read_file(f));
    } else if (fs::is_regular_file(p)) {
      corpus.push_back(read_file(p));
    } else {
      std::fprintf(stderr, "%s: no corpus file or directory %s\n", argv[0], p.c_str());
      return 2;
    }
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "%s: the corpus is empty\n", argv[0]);
    return 2;
  }

  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, on_fatal);
  const std::string target = fs::path(argv[0]).filename().string();
  auto run = [&](const Bytes& input) {
    std::snprintf(g_crash_path, sizeof g_crash_path, "%s/crash-%s-%016llx", crash_dir.c_str(), target.c_str(),
                  static_cast<unsigned long long>(fnv1a(input)));
    g_current = &input;
    LLVMFuzzerTestOneInput(input.data(), input.size());
    g_current = nullptr;
  };
  for (const auto& input : corpus) run(input);

  std::mt19937_64 rng(seed);
  for (std::size_t n = 0; n < mutations; ++n) {
    Bytes b = corpus[rng() % corpus.size()];
    const unsigned edits = 1 + static_cast<unsigned>(rng() % 4);
    for (unsigned k = 0; k < edits; ++k) mutate_once(b, corpus, rng, max_len);
    run(b);
  }
  std::printf("%s: %zu corpus inputs and %zu mutations (seed %llu) ran without a failure\n", target.c_str(),
              corpus.size(), mutations, static_cast<unsigned long long>(seed));
  return 0;
}
