// SPDX-License-Identifier: MIT
// Value types of the SAMS core. Everything is a plain aggregate over a scalar S; the production
// instantiation is S = float, the reference instantiates double and MPFR.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <type_traits>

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

/// Brake kinds of the physics model (SPEC §5 `physics`): the force at the brake's point as a
/// function of that point's speed w. The values are stable (files, C API).
enum class BrakeKind : std::uint8_t {
  coulomb = 0,       ///< F = c (N)
  proportional = 1,  ///< F = c w (N s/m)
  power = 2,         ///< F = c / w (c is the power, W)
  viscous = 3,       ///< F = c w^2: excluded by A3b (never stops); refused by prepare_vehicle
};

/// One brake: its point of the robot frame C0, kind and coefficient.
template <class S>
struct BrakeT {
  Vec2T<S> at{};
  BrakeKind kind = BrakeKind::coulomb;
  S c{};
};

/// The vehicle's physics as BM* needs it (SPEC §5 `physics`). The file's defaults for `inertia`
/// and `centroid` (uniform density over conv(shape)) are filled in by the file reader; the core
/// takes explicit values.
template <class S>
struct PhysicsConfigT {
  S mass{};                            ///< kg
  std::span<const BrakeT<S>> brakes;   ///< at least one, at most kMaxBrakes
  S inertia{};                         ///< J about the reference point (C0's origin), kg m^2
  Vec2T<S> centroid{};                 ///< the mass centre in C0, m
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
  /// With physics, step 1 is BM* unless `paper_braking_model` asks for the paper's BM.
  bool has_physics = false;
  PhysicsConfigT<S> physics{};
  bool paper_braking_model = false;
};

/// A sector boundary ray of the scanner, precomputed once per configuration in Wide precision:
/// unit direction and its pseudo-angle (monotone in the angle, unwrapped along the field of view).
template <class W>
struct ScanRayT {
  W ux{};
  W uy{};
  W pseudo{};
};

/// What a prepared scanner holds in place of rays_f where it keeps no float copy: nothing.
struct NoFloatRays {};

/// Whether a prepared scanner of scalar S keeps its rays rounded to float (rays_f): for step 3*'s
/// float filter, which a streamed build (SAMS_SCAN_STREAMED) does not run.
template <class S>
inline constexpr bool kScanRaysInFloat = kWideInSoftware && !SAMS_SCAN_STREAMED && std::is_same_v<S, float>;

template <class S>
struct PreparedScannerT {
  using Wide = WideOf<S>;
  ScannerConfigT<S> config{};
  Wide cos_theta{};
  Wide sin_theta{};
  std::array<ScanRayT<Wide>, kMaxSectors + 1> rays{};
  /// Each ray's three values rounded to float once, where step 3*'s float filter runs
  /// (kWideInSoftware, S = float): the filter reads these instead of converting every ray in
  /// every cycle. Empty elsewhere.
  [[no_unique_address]] std::conditional_t<kScanRaysInFloat<S>, std::array<ScanRayT<float>, kMaxSectors + 1>, NoFloatRays>
      rays_f{};
};

/// BM*'s prepared physics (docs/braking-model.md): the energy form, the brakes per kind, and per
/// direction sector an enclosure [rho_lo, rho_hi] of the dissipation ratio rho.
template <class S>
struct PreparedPhysicsT {
  using Wide = WideOf<S>;
  std::array<BrakeT<S>, kMaxBrakes> brakes{};
  std::int32_t brake_count = 0;
  S mass{};
  S inertia{};
  Vec2T<S> centroid{};
  /// u*^2 = v^2 + 2 energy_vw v w + energy_ww w^2 = 2 E / m (energy_vw = -y_g, energy_ww = J / m).
  Wide energy_vw{};
  Wide energy_ww{};
  /// Scale of w in the directions (v, scale w) that the sectors divide: D.
  Wide scale{};
  /// Sum of c_k per kind (coulomb, proportional, power); 0 for a kind that is absent.
  std::array<Wide, 3> total{};
  std::array<S, kBmStarSectors> rho_lo{};
  std::array<S, kBmStarSectors> rho_hi{};
  S rho_max{};  ///< max of rho_hi: the most the layout stretches a stop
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
  std::int32_t arc_segments = 0;  // zero-initialised (.bss); prepare_vehicle writes it
  bool has_scanner = false;
  PreparedScannerT<S> scanner{};
  /// Step 1 is BM* (physics given and not overridden by `paper_braking_model`).
  bool uses_physics = false;
  bool has_physics = false;
  PreparedPhysicsT<S> physics{};
};

using Vec2 = Vec2T<float>;
using BrakingMeasurement = BrakingMeasurementT<float>;
using VelocityBox = VelocityBoxT<float>;
using BrakingBox = BrakingBoxT<float>;
using BrakingConfig = BrakingConfigT<float>;
using BufferRadius = BufferRadiusT<float>;
using ScannerConfig = ScannerConfigT<float>;
using Brake = BrakeT<float>;
using PhysicsConfig = PhysicsConfigT<float>;
using VehicleConfig = VehicleConfigT<float>;
using Vehicle = VehicleT<float>;
using PreparedPhysics = PreparedPhysicsT<float>;

}  // namespace sams
