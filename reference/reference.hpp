// SPDX-License-Identifier: MIT
// The core algorithm instantiated for double (fast) and for MPFR (the reference), on the same
// float32 input as the production core. The float input is converted exactly (every float is a
// double and an MPFR number), prepared with sams::prepare_vehicle<T> and run with
// sams::compute_zone<T>; the result is owned (std::vector), unlike the core's caller buffers.
#pragma once

#include <cstdint>
#include <vector>

#include "reference/mpfr.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams::reference {

/// One cycle's outputs in scalar type T. On a status other than safe only `status` and
/// `diagnostic` are meaningful and the vectors are empty.
template <class T>
struct ReferenceZone {
  Status status = Status::safe;
  Diagnostic diagnostic{};
  BrakingBoxT<T> box{};
  BufferRadiusT<T> radius{};
  std::vector<Vec2T<T>> points;    ///< W, K = n + 4 n (L + 1) points, in the core's order
  std::vector<Vec2T<T>> hull;      ///< conv(W) as the core computes it, counter-clockwise
  std::vector<std::int32_t> scan;  ///< d_j, j < N; empty without a scanner
};

/// The production float32 core (sams_core's float instantiation) with owned output.
ReferenceZone<float> core_zone_f32(const VehicleConfig& config, const VelocityBox& velocity);

/// The core algorithm in double.
ReferenceZone<double> reference_zone_double(const VehicleConfig& config, const VelocityBox& velocity);

/// The core algorithm in MPFR with kReferenceDigits digits: the reference of NUM-1.
ReferenceZone<Mp> reference_zone_mpfr(const VehicleConfig& config, const VelocityBox& velocity);

/// Step 2 alone for one braking configuration (s, alpha) given in MPFR (it need not be a float):
/// the n (L + 1) points of sams::safety_zone<Mp>, for the SZ-1 oracle. Returns the core's status.
Status reference_motion_points_mpfr(const VehicleConfig& config, const Mp& s, const Mp& alpha,
                                    std::vector<Vec2T<Mp>>* out);

/// Median cost of one cycle (compute_zone) and of preparing the vehicle, in microseconds.
struct CycleCost {
  Status status = Status::safe;
  double prepare_us = 0;
  double cycle_us = 0;
};
CycleCost measure_cycle_f32(const VehicleConfig& config, const VelocityBox& velocity, int repeats);
CycleCost measure_cycle_double(const VehicleConfig& config, const VelocityBox& velocity, int repeats);
CycleCost measure_cycle_mpfr(const VehicleConfig& config, const VelocityBox& velocity, int repeats);

}  // namespace sams::reference
