# What every executable shares (common/): here the host's steal time that benchmarks print.
isee_add_test(test_common LABELS common TIMEOUT 60 SOURCES host_steal_test.cpp LIBS isee_common)
