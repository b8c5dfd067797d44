#pragma once
// Steal time: on a virtual machine, the CPU time the hypervisor gave other guests while this one
// had work to run (the eighth number of /proc/stat's "cpu" line). Benchmarks print it beside their
// ratios: a figure measured while the host was busy is slower by an amount that drifts from
// minute to minute, and is not comparable with one from a quiet host.
#include <cstdint>
#include <optional>
#include <string>

namespace isee {

struct CpuTimes {
  std::uint64_t total = 0;  // all states of all cores, in the kernel's ticks
  std::uint64_t steal = 0;
};

// The "cpu" line of a /proc/stat text; nullopt if the text has none or it does not parse.
std::optional<CpuTimes> parse_cpu_times(const std::string& proc_stat);

// This machine's, now; nullopt where /proc/stat cannot be read (not Linux).
std::optional<CpuTimes> read_cpu_times();

// Steal's share of all CPU time between two readings, 0 … 1; nullopt if either is missing or no
// time passed.
std::optional<double> steal_share(const std::optional<CpuTimes>& before, const std::optional<CpuTimes>& after);

// "12.3 % host steal" or "host steal n/a", for benchmark lines.
std::string describe_steal(const std::optional<double>& share);

// Above this share of steal a benchmark's ratios are not comparable with a quiet host's.
inline constexpr double kBusyHostSteal = 0.05;

// A benchmark's closing line: the steal during it and what that means for its ratios, e.g.
// "0.4 % host steal during this benchmark (at most 5 %: a quiet host)".
std::string steal_verdict(const std::optional<double>& share);

}  // namespace isee
