// SPDX-License-Identifier: MIT
// REQ-FILE: DET-1
// DET-1: compute_zone allocates no memory. This executable replaces every global operator new and
// delete and the C allocation functions (malloc, calloc, realloc, free, aligned_alloc,
// posix_memalign, memalign, valloc, pvalloc) by counting wrappers around glibc's own allocator
// (__libc_*), so any heap use inside the counted window is seen, whichever API it goes through.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "sams/pipeline.hpp"
#include "scenes/demo_vehicle.hpp"
#include "test_util.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);
}

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
std::atomic<long> g_deallocations{0};

void count_allocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void count_deallocation(void* p) {
  if (p != nullptr && g_counting.load(std::memory_order_relaxed)) {
    g_deallocations.fetch_add(1, std::memory_order_relaxed);
  }
}

void* checked(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

/// The allocations and the release behind every replaced C++ operator, counted.
void* counted_new(std::size_t size) {
  count_allocation();
  return __libc_malloc(size == 0 ? 1 : size);
}
void* counted_aligned_new(std::size_t size, std::align_val_t al) {
  count_allocation();
  return __libc_memalign(static_cast<std::size_t>(al), size == 0 ? 1 : size);
}
void counted_delete(void* p) noexcept {
  count_deallocation(p);
  __libc_free(p);
}

}  // namespace

// ----- C allocation API -----------------------------------------------------------------------------
extern "C" {
void* malloc(std::size_t size) noexcept {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count_allocation();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept {
  count_deallocation(p);
  __libc_free(p);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_allocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_allocation();
  return __libc_memalign(alignment, size);
}
void* valloc(std::size_t size) noexcept {
  count_allocation();
  return __libc_valloc(size);
}
void* pvalloc(std::size_t size) noexcept {
  count_allocation();
  return __libc_pvalloc(size);
}
}

// ----- C++ allocation API -----------------------------------------------------------------------------
// Every form the language lets a program replace, each one line over the counted helpers above.
// clang-format off
void* operator new(std::size_t size) { return checked(counted_new(size)); }
void* operator new[](std::size_t size) { return checked(counted_new(size)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_new(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_new(size); }
void* operator new(std::size_t size, std::align_val_t al) { return checked(counted_aligned_new(size, al)); }
void* operator new[](std::size_t size, std::align_val_t al) { return checked(counted_aligned_new(size, al)); }
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_new(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_new(size, al);
}
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { counted_delete(p); }
// clang-format on

namespace sams::test {
namespace {

/// Counts allocations and deallocations between construction and stop(). No gtest macro may run
/// inside the window (they allocate).
class CountingWindow {
 public:
  CountingWindow() {
    g_allocations = 0;
    g_deallocations = 0;
    g_counting = true;
  }
  void stop() { g_counting = false; }
  ~CountingWindow() { g_counting = false; }
  [[nodiscard]] long allocations() const { return g_allocations.load(); }
  [[nodiscard]] long deallocations() const { return g_deallocations.load(); }
};

TEST(NoAllocation, TheCounterSeesNewAndMalloc) {
  // Without this the main test could pass because the counter is broken.
  void* volatile sink = nullptr;
  CountingWindow window;
  sink = ::operator new(24);
  ::operator delete(sink);
  sink = std::malloc(24);
  std::free(sink);
  int* volatile array = new int[3];
  delete[] array;
  window.stop();
  EXPECT_EQ(window.allocations(), 3);
  EXPECT_EQ(window.deallocations(), 3);
}

TEST(NoAllocation, ComputeZoneAllocatesNothing) {
  // Everything the cycle needs is prepared first: the vehicle, the buffers, the boxes.
  const scenes::DemoVehicle demo;
  auto vehicle = std::make_unique<Vehicle>();
  ASSERT_EQ(prepare_vehicle(demo.config(), vehicle.get()), Status::safe);
  OwnedBuffers buf(*vehicle);
  const ZoneBuffers buffers = buf.buffers();
  const VelocityBox boxes[] = {scenes::demo_velocity_box(),
                               {1.96f, 2.04f, -0.04f, 0.04f},
                               {-0.02f, 0.02f, 0.9f, 1.1f},
                               {-1.0f, -0.9f, -0.1f, 0.1f},
                               {0.0f, 0.0f, 0.0f, 0.0f},
                               {100.0f, 100.0f, 0.0f, 0.0f},  // rejected: the error path too
                               {std::nanf(""), 1.0f, 0.0f, 0.0f}};
  constexpr std::size_t kBoxes = sizeof boxes / sizeof boxes[0];
  Zone zones[kBoxes];
  Status statuses[kBoxes];
  Diagnostic diagnostics[kBoxes];

  CountingWindow window;
  for (std::size_t i = 0; i < kBoxes; ++i) {
    statuses[i] = compute_zone(*vehicle, boxes[i], buffers, &zones[i], &diagnostics[i]);
  }
  window.stop();

  EXPECT_EQ(window.allocations(), 0);
  EXPECT_EQ(window.deallocations(), 0);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(statuses[i], Status::safe) << i;
  EXPECT_EQ(statuses[5], Status::speed_out_of_range);
  EXPECT_EQ(statuses[6], Status::value_not_finite);
}

TEST(NoAllocation, StepFunctionsAllocateNothing) {
  // The steps one by one, as a caller without the pipeline would use them.
  const scenes::DemoVehicle demo;
  auto vehicle = std::make_unique<Vehicle>();
  ASSERT_EQ(prepare_vehicle(demo.config(), vehicle.get()), Status::safe);
  OwnedBuffers buf(*vehicle);
  BrakingBox box{};
  BufferRadius radius{};
  std::int32_t count = 0;
  std::int32_t hull_count = 0;
  Status st[4];

  CountingWindow window;
  st[0] = braking_model_interval(*vehicle, scenes::demo_velocity_box(), &box);
  st[1] = safety_zone_interval(*vehicle, box, std::span(buf.points), &count, &radius);
  st[2] = convex_hull<float>(std::span<const Vec2>(buf.points.data(), static_cast<std::size_t>(count)),
                             std::span(buf.scratch), std::span(buf.hull), &hull_count);
  st[3] = sampling(vehicle->scanner,
                   std::span<const Vec2>(buf.hull.data(), static_cast<std::size_t>(hull_count)), radius.q,
                   std::span(buf.sampling), std::span(buf.scan));
  window.stop();

  EXPECT_EQ(window.allocations(), 0);
  EXPECT_EQ(window.deallocations(), 0);
  for (Status s : st) EXPECT_EQ(s, Status::safe);
}

}  // namespace
}  // namespace sams::test
