#pragma once
// Counts heap allocations (malloc, calloc, realloc, operator new) made by the calling thread while
// a CountAllocations is alive; backed by malloc_counter.cpp, which interposes glibc's malloc.
#include <cstddef>

namespace hinton::testing {

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  std::size_t count() const;
};

}  // namespace hinton::testing
