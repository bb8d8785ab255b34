// SPDX-License-Identifier: MIT
// The premises of core/MCDC-JUSTIFICATIONS.md that a computation can check (COV-1): each test
// here fails when its row's argument no longer holds, so a justification cannot outlive it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "sams/limits.hpp"
#include "sams/types.hpp"
#include "sams/vehicle.hpp"
#include "test_util.hpp"

namespace sams::test {
namespace {

// REQ: COV-1
TEST(McdcPremises, noFloatPointRoundsOntoTheSmallestRadiusFromBelow) {
  // vehicle_impl.hpp radius_squared_at_least, `sum == r2 && !(error < W(0))`: C3 false needs a
  // float point whose x^2 + y^2 lies below r2 = kMinVehicleRadius^2 and rounds onto r2 in double.
  // Let |x| >= |y| (the sum is symmetric). If |x| >= r the sum is >= r2 exactly. If
  // x^2 < r2 / 2 the sum is below r2 by far more than an ulp. Every other x is a float in
  // [r / sqrt 2, r), and for it only the floats y next to sqrt(r2 - x^2) can bring the sum within
  // half an ulp of r2: all of them are tried here. x^2, y^2 and D = r2 - x^2 are exact in double
  // (48-bit squares of floats; D by Sterbenz), so `y * y < d` is the exact sign of the error.
  const float r = kMinVehicleRadius;
  const double r2 = static_cast<double>(r) * static_cast<double>(r);
  const float x_lo = std::nextafter(static_cast<float>(static_cast<double>(r) / std::sqrt(2.0)), 0.0f);
  std::int64_t candidates = 0;
  std::int64_t below = 0;
  std::int64_t onto_from_above = 0;  // exact sum above r2, rounded onto it: C3's true side
  for (float x = x_lo; x < r; x = std::nextafter(x, 1.0f)) {
    const double xx = static_cast<double>(x) * static_cast<double>(x);
    const double d = r2 - xx;
    const float y0 = static_cast<float>(std::sqrt(d));
    float y = std::nextafter(std::nextafter(y0, 0.0f), 0.0f);
    for (int k = 0; k < 5; ++k, y = std::nextafter(y, 1.0f)) {
      const double yy = static_cast<double>(y) * static_cast<double>(y);
      ++candidates;
      if (xx + yy == r2 && yy != d) {
        (yy < d ? below : onto_from_above) += 1;
      }
    }
  }
  EXPECT_EQ(below, 0) << "a float point rounds onto kMinVehicleRadius^2 from below: C3 of "
                         "radius_squared_at_least is reachable, replace its justification by a test";
  EXPECT_GT(candidates, 20'000'000);  // every float x of [r / sqrt 2, r), five y each
  std::printf("radius premise: %lld candidates, %lld below, %lld onto r2 from above\n",
              static_cast<long long>(candidates), static_cast<long long>(below),
              static_cast<long long>(onto_from_above));
}

// REQ: COV-1
TEST(McdcPremises, aBrakeKindIsNeverNegative) {
  // physics_impl.hpp check_physics, `kind < 0 || kind > ...viscous`: kind is the BrakeKind's value
  // widened to int32, and BrakeKind's underlying type is unsigned (C API: sams_c.cpp converts).
  static_assert(std::is_unsigned_v<std::underlying_type_t<BrakeKind>>);
  const auto widest = static_cast<std::int32_t>(static_cast<BrakeKind>(std::numeric_limits<std::uint8_t>::max()));
  EXPECT_EQ(widest, 255);
  VehicleSpec spec = table_vehicle();
  spec.has_physics = true;
  spec.mass = 80.0f;
  spec.inertia = 320.0f;
  spec.brakes = {Brake{{0.1f, 0.25f}, static_cast<BrakeKind>(255), 120.0f}};
  EXPECT_EQ(validate_vehicle(spec.config()), Status::physics_brake_kind_invalid);
}

}  // namespace
}  // namespace sams::test
