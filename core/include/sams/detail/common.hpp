// SPDX-License-Identifier: MIT
// Helpers shared by the step implementations: diagnostics and number-type plumbing.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "sams/scalar.hpp"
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

// For float and double the checks read the bits: an ordered comparison or a conversion of a
// signalling NaN raises FE_INVALID (a trap in the OVF-1 harness), and isfinite may compile to one.
inline bool is_finite(const float& x) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 0x7f800000u) != 0x7f800000u;
}

inline bool is_finite(const double& x) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 0x7ff0000000000000ull) != 0x7ff0000000000000ull;
}

/// A float value for a diagnostic; NaN and inf are rebuilt rather than converted, for the
/// same reason.
inline double to_double(const float& x) {
  if (is_finite(x)) {
    return static_cast<double>(x);
  }
  std::uint32_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  if ((bits & 0x007fffffu) != 0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return (bits & 0x80000000u) != 0 ? -std::numeric_limits<double>::infinity()
                                   : std::numeric_limits<double>::infinity();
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

/// x rounded to S towards +inf (up) or -inf (down); the identity when S is already Wide.
template <class S>
S round_toward(const WideOf<S>& x, bool up) {
  if constexpr (std::is_same_v<S, WideOf<S>>) {
    (void)up;
    return x;
  } else {
    S r = static_cast<S>(x);
    const WideOf<S> back = static_cast<WideOf<S>>(r);
    if (up ? back < x : back > x) {
      r = std::nextafter(r, up ? std::numeric_limits<S>::infinity() : -std::numeric_limits<S>::infinity());
    }
    return r;
  }
}

template <class S>
S round_down(const WideOf<S>& x) {
  return round_toward<S>(x, false);
}

template <class S>
S round_up(const WideOf<S>& x) {
  return round_toward<S>(x, true);
}

}  // namespace sams::detail
