// SPDX-License-Identifier: MIT
// Helpers shared by the step implementations: diagnostics and number-type plumbing.
#pragma once

#include <cmath>
#include <cstdint>

#include "sams/status.hpp"

namespace sams::detail {

template <class S>
double to_double(const S& x) {
  return static_cast<double>(x);
}

template <class S>
bool is_finite(const S& x) {
  using std::isfinite;
  return isfinite(x);
}

/// Records where an input failed and returns its status (so a check reads `return reject(...)`).
inline Status reject(Diagnostic* diagnostic, Status status, const char* field, std::int32_t index,
                     const char* member, double value, double limit) noexcept {
  if (diagnostic != nullptr) {
    *diagnostic = Diagnostic{status, field, index, member, value, limit};
  }
  return status;
}

inline Status accept(Diagnostic* diagnostic) noexcept {
  if (diagnostic != nullptr) {
    *diagnostic = Diagnostic{};
  }
  return Status::safe;
}

template <class S>
const S& max_of(const S& a, const S& b) {
  return a < b ? b : a;
}

template <class S>
const S& min_of(const S& a, const S& b) {
  return b < a ? b : a;
}

}  // namespace sams::detail
