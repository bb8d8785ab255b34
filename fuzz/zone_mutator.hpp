// SPDX-License-Identifier: MIT
// Structure-aware mutation of the zone record (fuzz_input.hpp): most mutations pick one float
// field and step it by a few ulp, flip its sign, or swap in a special value or a domain limit;
// the rest are libFuzzer's own byte mutations. Include it in exactly one target file.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>

#include "fuzz/fuzz_input.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace sams::fuzz {

inline float special_value(unsigned pick) {
  static const float kValues[] = {
      0.0f, -0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
      -std::numeric_limits<float>::infinity(), FLT_MAX, -FLT_MAX, FLT_MIN, std::numeric_limits<float>::denorm_min(),
      1.0f, -1.0f, 100.0f, -100.0f, 30.0f, -30.0f, 20.0f, -20.0f, 1000.0f, 10.0f, 1e-6f, 1.0f,
      3.14159265f, -3.14159265f, 1.57079633f, 45.0f, 0.5f, 2.5f, 1.25f, 1e-3f, 4096.0f};
  return kValues[pick % (sizeof kValues / sizeof kValues[0])];
}

inline std::size_t mutate_zone(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed) {
  if (max_size < Layout::kRecordSize) {
    return LLVMFuzzerMutate(data, size, max_size);
  }
  if (size < Layout::kRecordSize) {
    std::memset(data + size, 0, Layout::kRecordSize - size);
    size = Layout::kRecordSize;
  }
  std::uint32_t state = seed * 2654435761u + 12345u;
  const auto next = [&state]() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  };
  const unsigned kind = next() % 8;
  if (kind >= 6) {
    return LLVMFuzzerMutate(data, size, max_size);
  }
  if (kind == 5) {  // one of the small integers: n, m, L, flags, sectors
    const std::size_t offsets[] = {Layout::kShapeCount, Layout::kTableCount, Layout::kArcSegments, Layout::kFlags,
                                   Layout::kSectors};
    const std::size_t at = offsets[next() % 5];
    data[at] = static_cast<std::uint8_t>(data[at] + static_cast<int>(next() % 5) - 2);
    return size;
  }
  // A float field: 4-byte aligned slot after the header, before the sector count.
  const std::size_t slots = (Layout::kSectors - Layout::kShape) / 4;
  const std::size_t at = Layout::kShape + 4 * (next() % slots);
  float f;
  std::memcpy(&f, data + at, 4);
  switch (kind) {
    case 0:
    case 1: {  // +-k ulp
      const int steps = 1 + static_cast<int>(next() % 4);
      const float towards = (next() & 1) ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
      for (int i = 0; i < steps && std::isfinite(f); ++i) f = std::nextafter(f, towards);
      break;
    }
    case 2:
      f = -f;
      break;
    case 3:
      f = special_value(next());
      break;
    default: {  // scale by a power of two, or a relative nudge
      f = (next() & 1) ? std::ldexp(f, static_cast<int>(next() % 9) - 4) : f * (1.0f + 0.01f * (static_cast<float>(next() % 21) - 10.0f));
      break;
    }
  }
  std::memcpy(data + at, &f, 4);
  return size;
}

}  // namespace sams::fuzz

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  return sams::fuzz::mutate_zone(data, size, max_size, seed);
}
