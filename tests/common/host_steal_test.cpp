// The host's steal time (common/host_steal.hpp): read off /proc/stat's "cpu" line, as a share of
// all CPU time between two readings; what cannot be read is "n/a", never a made-up 0.
#include <catch2/catch.hpp>

#include "common/host_steal.hpp"

using isee::CpuTimes;

TEST_CASE("the cpu line of /proc/stat gives the total of its first eight fields and the steal", "[common]") {
  // A real line of a 2-vCPU KVM guest (guest and guest_nice last, already counted in user and nice).
  const auto t = isee::parse_cpu_times(
      "cpu  632073 156578 83289 148484 1125 0 878 100118 7 3\ncpu0 316000 78000 41000 74000 500 0 400 50000 0 0\n");
  REQUIRE(t);
  CHECK(t->total == 632073u + 156578 + 83289 + 148484 + 1125 + 0 + 878 + 100118);
  CHECK(t->steal == 100118u);
}

TEST_CASE("a kernel without the steal field reads as no steal, a text without a cpu line as nothing", "[common]") {
  const auto old = isee::parse_cpu_times("cpu 10 20 30 40\n");
  REQUIRE(old);
  CHECK(old->total == 100u);
  CHECK(old->steal == 0u);
  CHECK_FALSE(isee::parse_cpu_times(""));
  CHECK_FALSE(isee::parse_cpu_times("cpu0 1 2 3 4 5 6 7 8\nintr 5\n"));  // per-core lines only
  CHECK_FALSE(isee::parse_cpu_times("cpu 1 2 x\n"));                     // too few numbers
}

TEST_CASE("the steal share is the steal's part of all CPU time between two readings", "[common]") {
  const CpuTimes a{1000, 100}, b{1400, 200};
  const auto share = isee::steal_share(a, b);
  REQUIRE(share);
  CHECK(*share == Approx(0.25));
  CHECK(isee::describe_steal(share) == "25.0 % host steal");
  CHECK_FALSE(isee::steal_share(std::nullopt, b));
  CHECK_FALSE(isee::steal_share(a, std::nullopt));
  CHECK_FALSE(isee::steal_share(a, a));  // no time passed
  CHECK_FALSE(isee::steal_share(b, a));  // readings out of order
  CHECK(isee::describe_steal(std::nullopt) == "host steal n/a");
}

TEST_CASE("this machine's reading, where Linux gives one, moves forward", "[common]") {
  const auto a = isee::read_cpu_times();
  if (!a) return;  // not Linux: nothing to read, and nothing claimed
  CHECK(a->steal <= a->total);
  volatile double x = 1;
  for (auto t0 = isee::read_cpu_times(); isee::read_cpu_times()->total == t0->total;) x = x * 1.0000001;
  const auto share = isee::steal_share(a, isee::read_cpu_times());
  REQUIRE(share);
  CHECK((*share >= 0.0 && *share <= 1.0));
}

TEST_CASE("a benchmark's steal verdict says busy only above 5 %", "[common]") {
  using isee::steal_verdict;
  CHECK(steal_verdict(0.0) == "0.0 % host steal during this benchmark (at most 5 %: a quiet host)");
  CHECK(steal_verdict(0.05) == "5.0 % host steal during this benchmark (at most 5 %: a quiet host)");
  CHECK(steal_verdict(0.253) ==
        "25.3 % host steal during this benchmark (above 5 %: the host was busy, its ratios scatter)");
  CHECK(steal_verdict(std::nullopt) ==
        "host steal n/a during this benchmark (unknown here: compare its ratios with care)");
}
