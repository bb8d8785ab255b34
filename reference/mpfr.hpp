// SPDX-License-Identifier: MIT
// The high-precision number type of the reference, and its ScalarTraits (the core's customisation
// point). Include this header before any core template is instantiated for an MPFR type.
#pragma once

#include <boost/multiprecision/mpfr.hpp>

#include "sams/scalar.hpp"

namespace sams::reference {

/// Decimal digits of the reference: 30 (101 bits). Chosen by measurement,
/// `sams_reference_probe precision 300` (the core in MPFR with runtime precision on the 8 demo
/// boxes and 300 random inputs, every output against a 100-digit run):
///   digits            16       20       25       30       40       60
///   worst / scale  3.0e-13  3.8e-17  2.8e-22  4.3e-27  5.1e-37  3.3e-57   (d_j: never different)
///   ms per input      3.15     3.26     3.33     3.45     3.88     4.47
/// The reference's own error is ~1000 unit roundoffs (grazing sector rays amplify by rho/q), so
/// 30 digits err by ~4e-27 of the zone's scale: 10^19 below float32's ~6e-8 and 10^15 below the
/// 1e-12 to which the double instantiation is checked against it. 20 digits would still be
/// negligible on these inputs, but 30 is the most that fits two 64-bit limbs (<= 128 bits) and
/// costs only 6 % more than 20, which buys a margin of 10^10 for inputs worse conditioned than the
/// sample; 40 digits need a third limb (+12 % time) and buy nothing measurable.
inline constexpr unsigned kReferenceDigits = 30;

/// A fixed precision keeps its limbs inside the number (allocate_stack): the reference makes and
/// drops millions of temporaries, and a heap allocation for each was a seventh of the zone_diff
/// target's time under ASan (BM-2's oracle, perf). Digits = 0 (a runtime precision) must allocate.
template <unsigned Digits>
inline constexpr boost::multiprecision::mpfr_allocation_type kMpfrAllocation =
    Digits == 0 ? boost::multiprecision::allocate_dynamic : boost::multiprecision::allocate_stack;

template <unsigned Digits>
using MpfrNumber = boost::multiprecision::number<
    boost::multiprecision::mpfr_float_backend<Digits, kMpfrAllocation<Digits>>, boost::multiprecision::et_off>;

/// The reference scalar: expression templates off (NOTES.md), so `auto` is safe.
using Mp = MpfrNumber<kReferenceDigits>;

}  // namespace sams::reference

namespace sams {

/// ScalarTraits for every MPFR number type (fixed digits, or Digits = 0 for runtime precision).
/// - Wide is the type itself: there is nothing wider to escape to, and none is needed.
/// - epsilon() is 2^(1 - precision in bits) of a value built now, so it also follows a runtime
///   precision (Digits = 0), where std::numeric_limits has no fixed answer.
/// - pi() is **the float nearest pi** (3.14159274...), exactly as ScalarTraits<float>::pi(). The core
///   uses pi only for domain limits (fov within [-pi, pi], |alpha| / L < pi / 2) and for the
///   unwrapping tolerance of the sector rays. The reference must accept exactly the inputs the
///   float core accepts (a configuration that writes fov = +-pi in float is in the domain), so it
///   uses the same limit value; with the true pi it would reject fov = 3.14159274f as out of range.
template <unsigned Digits>
struct ScalarTraits<reference::MpfrNumber<Digits>> {
  using S = reference::MpfrNumber<Digits>;
  using Wide = S;
  static S epsilon() {
    S one(1);
    const auto bits = static_cast<long>(mpfr_get_prec(one.backend().data()));
    return boost::multiprecision::ldexp(one, static_cast<int>(1 - bits));
  }
  static S pi() { return S(ScalarTraits<float>::pi()); }
};

}  // namespace sams
