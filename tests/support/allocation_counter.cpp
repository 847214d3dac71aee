#include "allocation_counter.hpp"

#include <cerrno>
#include <cstdlib>

// glibc's own entry points, which the wrappers below forward to.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);
}

namespace {

// Initial-exec TLS lives in the executable's static block, so reading it never allocates.
__attribute__((tls_model("initial-exec"))) thread_local std::size_t g_allocations = 0;

}  // namespace

extern "C" {

void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}

void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}

void* realloc(void* ptr, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(ptr, size);
}

void* memalign(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++g_allocations;
  void* ptr = __libc_memalign(alignment, size);
  if (ptr == nullptr) {
    return ENOMEM;
  }
  *out = ptr;
  return 0;
}

void free(void* ptr) {
  __libc_free(ptr);
}

}  // extern "C"

namespace servowalk::testing {

AllocationCounter::AllocationCounter() : start_(g_allocations) {}
std::size_t AllocationCounter::count() const {
  return g_allocations - start_;
}

}  // namespace servowalk::testing
