#pragma once

#include <cstddef>

namespace servowalk::testing {

// Counts heap allocations (malloc, calloc, realloc, aligned and memalign forms, and so every
// operator new and every Eigen allocation) made by the current thread while it is alive.
// Linking allocation_counter.cpp wraps glibc's allocator for the whole test binary.
class AllocationCounter {
 public:
  AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  ~AllocationCounter() = default;

  // Number of allocations by this thread since construction.
  [[nodiscard]] std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace servowalk::testing
