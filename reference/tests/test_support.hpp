// SPDX-License-Identifier: MIT
// Helpers shared by the reference tests: the random input range, status tallies, float pi.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "reference/inputs.hpp"
#include "sams/status.hpp"

namespace sams::reference::test {

/// 1,000 random inputs in 10 chunks of 100 (one gtest each, so ctest can spread them).
inline constexpr int kRandomChunks = 10;
inline constexpr int kInputsPerChunk = 100;
inline std::uint64_t random_seed(int chunk, int i) {
  return static_cast<std::uint64_t>(chunk) * kInputsPerChunk + static_cast<std::uint64_t>(i);
}

/// Counts of rejected inputs by status name, printed at the end of a test.
struct Tally {
  int accepted = 0;
  std::map<std::string, int> rejected;
  void add(Status s);
  [[nodiscard]] std::string str() const;
};

/// True when a float fov end is +-pi in float (3.14159274f, above pi).
bool fov_is_float_pi(const Input& in);

}  // namespace sams::reference::test
