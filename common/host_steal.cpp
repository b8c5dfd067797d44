#include "common/host_steal.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace isee {

std::optional<CpuTimes> parse_cpu_times(const std::string& proc_stat) {
  std::istringstream in(proc_stat);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string name;
    if (!(fields >> name) || name != "cpu") continue;
    // user nice system idle iowait irq softirq steal [guest guest_nice]: guest time is already
    // counted in user and nice, so the total is the first eight.
    CpuTimes t;
    std::uint64_t v = 0;
    int n = 0;
    for (; n < 8 && (fields >> v); ++n) {
      t.total += v;
      if (n == 7) t.steal = v;
    }
    if (n < 4) return std::nullopt;  // kernels before 2.6.11 have no steal: it reads as 0
    return t;
  }
  return std::nullopt;
}

std::optional<CpuTimes> read_cpu_times() {
  std::ifstream f("/proc/stat");
  if (!f) return std::nullopt;
  std::string first;
  std::getline(f, first);
  return parse_cpu_times(first);
}

std::optional<double> steal_share(const std::optional<CpuTimes>& before, const std::optional<CpuTimes>& after) {
  if (!before || !after || after->total <= before->total || after->steal < before->steal) return std::nullopt;
  return static_cast<double>(after->steal - before->steal) / static_cast<double>(after->total - before->total);
}

std::string describe_steal(const std::optional<double>& share) {
  if (!share) return "host steal n/a";
  char text[48];
  std::snprintf(text, sizeof text, "%.1f %% host steal", 100.0 * *share);
  return text;
}

std::string steal_verdict(const std::optional<double>& share) {
  const std::string head = describe_steal(share) + " during this benchmark";
  if (!share) return head + " (unknown here: compare its ratios with care)";
  return head + (*share > kBusyHostSteal ? " (above 5 %: the host was busy, its ratios scatter)"
                                         : " (at most 5 %: a quiet host)");
}

}  // namespace isee
