// SPDX-License-Identifier: MIT
// Value types of the SAMS core. Everything is a plain aggregate over a scalar S; the production
// instantiation is S = float, the reference instantiates double and MPFR.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "sams/limits.hpp"
#include "sams/scalar.hpp"

namespace sams {

template <class S>
struct Vec2T {
  S x{};
  S y{};
};

/// One straight braking measurement: braking from speed v (m/s) took distance s (m).
template <class S>
struct BrakingMeasurementT {
  S v{};
  S s{};
};

/// The velocity box [v_min, v_max] x [w_min, w_max] that covers the true (v, w) (assumption A7).
template <class S>
struct VelocityBoxT {
  S v_min{};
  S v_max{};
  S w_min{};
  S w_max{};
};

/// Step 1* result: the braking configurations (s, alpha) of the whole velocity box lie inside.
template <class S>
struct BrakingBoxT {
  S s_min{};
  S s_max{};
  S alpha_min{};
  S alpha_max{};
};

/// A braking configuration: arc length s of the reference point, heading change alpha.
template <class S>
struct BrakingConfigT {
  S s{};
  S alpha{};
};

/// The buffer radius q of step 2* and its three parts.
template <class S>
struct BufferRadiusT {
  S q_a{};    ///< h^2 / 6 * max(|s_min|, |s_max|): the translation part's non-linearity.
  S q_b{};    ///< (1 - cos h) * D: the rotation part's arc-to-chord distance.
  S q_num{};  ///< 0.001 * max |W_k| (infinity norm): the numerical margin of paper §4.6.
  S q{};      ///< q_a + q_b + q_num.
};

/// Scanner set-up (SPEC §5 `scanner`): pose in C0, field of view in the scanner frame.
template <class S>
struct ScannerConfigT {
  S x{};
  S y{};
  S theta{};
  S fov_min{};
  S fov_max{};
  std::int32_t sectors = 0;
  S unit{};
};

/// A vehicle configuration as the caller gives it. Spans point into caller memory; nothing is
/// copied until prepare_vehicle.
template <class S>
struct VehicleConfigT {
  std::span<const Vec2T<S>> shape;
  std::span<const BrakingMeasurementT<S>> braking;
  S latency{};
  std::int32_t arc_segments = kDefaultArcSegments;
  bool has_scanner = false;
  ScannerConfigT<S> scanner{};
};

/// A sector boundary ray of the scanner, precomputed once per configuration in Wide precision:
/// unit direction and its pseudo-angle (monotone in the angle, unwrapped along the field of view).
template <class W>
struct ScanRayT {
  W ux{};
  W uy{};
  W pseudo{};
};

template <class S>
struct PreparedScannerT {
  using Wide = WideOf<S>;
  ScannerConfigT<S> config{};
  Wide cos_theta{};
  Wide sin_theta{};
  std::array<ScanRayT<Wide>, kMaxSectors + 1> rays{};
};

/// A validated vehicle: configuration checks done once (SPEC §3), derived constants cached.
/// Only prepare_vehicle fills it; every cycle function takes it as read-only input.
template <class S>
struct VehicleT {
  std::array<Vec2T<S>, kMaxShapePoints> shape{};
  std::int32_t shape_count = 0;
  S max_radius{};  ///< D = max_i |R_i|, rounded up (q_B needs an upper bound).
  WideOf<S> max_radius_wide{};  ///< D in Wide, within an ulp of Wide: step 1* brackets u with it.
  std::array<BrakingMeasurementT<S>, kMaxMeasurements> braking{};
  std::int32_t braking_count = 0;
  S latency{};
  std::int32_t arc_segments = kDefaultArcSegments;
  bool has_scanner = false;
  PreparedScannerT<S> scanner{};
};

using Vec2 = Vec2T<float>;
using BrakingMeasurement = BrakingMeasurementT<float>;
using VelocityBox = VelocityBoxT<float>;
using BrakingBox = BrakingBoxT<float>;
using BrakingConfig = BrakingConfigT<float>;
using BufferRadius = BufferRadiusT<float>;
using ScannerConfig = ScannerConfigT<float>;
using VehicleConfig = VehicleConfigT<float>;
using Vehicle = VehicleT<float>;

}  // namespace sams
