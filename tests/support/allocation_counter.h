// allocation_counter.h: counts the heap allocations a thread makes while
// t_counting is set. Every allocation of the process (C++ new and Rust's
// allocator both end in malloc) goes through the definitions below, so a
// test program includes this header in one file only. Under a sanitizer,
// which brings its own malloc, nothing is counted
// (FDCC_COUNTS_ALLOCATIONS is 0): skip the check there.
#pragma once

#include <atomic>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FDCC_COUNTS_ALLOCATIONS 0
#else
#define FDCC_COUNTS_ALLOCATIONS 1
#endif

namespace {
thread_local bool t_counting = false;
std::atomic<long> g_allocations{0};
}  // namespace

#if FDCC_COUNTS_ALLOCATIONS
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void* malloc(size_t n) {
  if (t_counting) ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  if (t_counting) ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  if (t_counting) ++g_allocations;
  return __libc_realloc(p, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) {
  if (t_counting) ++g_allocations;
  *out = __libc_memalign(alignment, n);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
void* aligned_alloc(size_t alignment, size_t n) {
  if (t_counting) ++g_allocations;
  return __libc_memalign(alignment, n);
}
}
#endif
