// SPDX-License-Identifier: MIT
// What the algorithm needs to know about its number type (CGAL style: written once over Scalar).
#pragma once

#include <cmath>
#include <limits>

namespace sams {

/// Traits of a scalar type S. `Wide` is the type of the two ill-conditioned parts, the orientation
/// predicate of the hull and the radial extent of step 3*: near a grazing ray the extent amplifies
/// rounding by up to rho / q ~ 3000, which float cannot absorb within NUM-1, while double can.
/// Steps 1* and 2* run in S itself.
template <class S>
struct ScalarTraits {
  using Wide = S;
  static S epsilon() { return std::numeric_limits<S>::epsilon(); }
  static S pi() {
    using std::acos;
    return acos(S(-1));
  }
};

template <>
struct ScalarTraits<float> {
  using Wide = double;
  static constexpr float epsilon() { return std::numeric_limits<float>::epsilon(); }
  /// The float nearest pi (3.14159274, above pi): a configuration that writes pi must be accepted.
  static constexpr float pi() { return 3.14159265358979323846f; }
};

template <>
struct ScalarTraits<double> {
  using Wide = double;
  static constexpr double epsilon() { return std::numeric_limits<double>::epsilon(); }
  static constexpr double pi() { return 3.14159265358979323846; }
};

template <class S>
using WideOf = typename ScalarTraits<S>::Wide;

/// Whether Wide (double) arithmetic is software on this target: an Arm FPU without double
/// (__ARM_FP lacks bit 3: Cortex-M4F). Only there do the hull's predicates and step 3* decide in
/// float first (with a double FPU, x86-64 and Cortex-M7, the float filters are extra work), does
/// the prepared scanner keep its rays rounded to float as well, and is sqrt computed in integers
/// (detail/soft_wide.hpp). Every output is the same bit for bit either way (target/, ctest -L
/// target, compares them).
#if defined(__ARM_FP) && !(__ARM_FP & 8)
inline constexpr bool kWideInSoftware = true;
#else
inline constexpr bool kWideInSoftware = false;
#endif

/// Whether the compiler has 4-lane float vector instructions at the production flags (x86-64's
/// SSE2, Arm's NEON), so that a fixed loop over 8 floats is two vector steps. Only the hull's
/// prefilter asks (akl_toussaint_filter): it keeps the same points either way.
#if defined(__SSE2__) || defined(__ARM_NEON)
inline constexpr bool kFloatVectors = true;
#else
inline constexpr bool kFloatVectors = false;
#endif

/// x moved up (widen_up) or down (widen_down) by k units of S's epsilon relative to |x|: the
/// outward rounding that makes a computed bound an enclosure. Zero stays zero.
template <class S>
S widen_up(const S& x, int k) {
  using std::abs;
  return x + abs(x) * (S(k) * ScalarTraits<S>::epsilon());
}

template <class S>
S widen_down(const S& x, int k) {
  using std::abs;
  return x - abs(x) * (S(k) * ScalarTraits<S>::epsilon());
}

}  // namespace sams
