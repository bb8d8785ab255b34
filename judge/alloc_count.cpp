// SPDX-License-Identifier: MIT
// DET-1 for `sams replay` and properties_det1: the global operator new of the executable counts
// its calls (per thread), so that they can assert that prepare_vehicle + compute_zone allocate
// nothing. The counting costs one increment per allocation and changes nothing else.
#include <cstdlib>
#include <new>

#include "judge/alloc_count.hpp"

namespace {
thread_local long g_allocations = 0;
}  // namespace

long sams::judge::allocation_count() noexcept { return g_allocations; }

// The replaced global allocation functions are the allocation counter (DET-1): they must call
// malloc and free themselves, and hand out raw memory as the standard signatures require.
// NOLINTBEGIN(cppcoreguidelines-no-malloc,cppcoreguidelines-owning-memory): the allocator itself
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t& /*tag*/) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t /*size*/) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t /*size*/) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t& /*tag*/) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t& /*tag*/) noexcept { std::free(p); }
// NOLINTEND(cppcoreguidelines-no-malloc,cppcoreguidelines-owning-memory)
