// SPDX-License-Identifier: MIT
// AV-1, the availability study of paper §6.3-6.5 (Fig. 17-19, 23, 24): how much larger the float32
// core's zone A(W; q) is than the area the footprint really sweeps while braking in the §6.2
// simulator, over a (v, w) grid and for tables of 1, 2 and 9 straight braking measurements taken in
// the same simulator; and the buffer radius q for +-e encoder error on both wheels of a
// differential drive.
//
// True braking area. The simulated stop (s, alpha) keeps the curvature (A2), so the footprint F
// moves by T(lambda s, lambda alpha), lambda in [0, 1] (a rotation about (0, s/alpha), a translation
// for alpha = 0). For a translation the swept set is conv(F u F_end), exactly. Otherwise it is
// bracketed with Boost.Geometry unions over N + 1 equally spaced poses F_k:
//   lower = area(union_k F_k)                                (a subset of the swept set)
//   upper = area(union_k conv(F_k u F_k+1 u {V_ik}))         (a superset)
// where V_ik is the intersection of the tangents of vertex i's arc at poses k and k+1: every
// vertex's arc between the poses lies in the triangle (p_ik, V_ik, p_ik+1), so every intermediate
// pose is inside that hull. n is chosen so that successive poses turn by at most 0.5 degrees and
// no footprint point moves by more than 5 mm between them. Both bounds converge as 1/n (the edges'
// envelopes leave a saw-tooth of O(1/n^2) per step), so the estimate is the Richardson extrapolation
// from n and 2 n poses of each bound; the two extrapolations agree to ~1e-6 relative (`spread`),
// the guaranteed bracket [lower, upper] at 2 n poses is <= 2e-3 wide (measured).
//
// Zone area. A(W; q) = conv(W) + disk(q) of sams::compute_zone for the point box (v, v) x (w, w)
// (or the encoder box), latency 0: area(conv W) + perimeter(conv W) q + pi q^2.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "reference/simulator.hpp"
#include "sams/status.hpp"
#include "sams/types.hpp"

namespace sams::sim {

struct SweptArea {
  double lower = 0;     ///< area of a subset of the swept set (union of poses)
  double upper = 0;     ///< area of a superset (union of sub-motion hulls)
  double estimate = 0;  ///< Richardson extrapolation (n, 2 n poses) from both sides, in [lower, upper]
  double spread = 0;    ///< |from above - from below| of the two extrapolations (the estimate's accuracy)
  int poses = 0;        ///< of the finest union (2 for a translation, which is exact)
  [[nodiscard]] double relative_bracket() const { return lower > 0 ? (upper - lower) / lower : 0.0; }
};

/// The area swept by conv(shape) along T(lambda s, lambda alpha), lambda in [0, 1].
/// `poses` > 0 forces N + 1 = poses poses (for the convergence test).
[[nodiscard]] SweptArea swept_area(std::span<const Vec2> shape, double s, double alpha, int poses = 0);

/// Exact membership in the swept set (for tests): is x covered by some pose T(lambda s, lambda alpha) F?
[[nodiscard]] bool in_swept_set(std::span<const Vec2> shape, double s, double alpha, double x, double y);

struct ZoneArea {
  Status status = Status::safe;
  Diagnostic diagnostic{};
  BrakingBox box{};
  BufferRadius radius{};
  double hull_area = 0;
  double perimeter = 0;
  double area = 0;  ///< hull_area + perimeter q + pi q^2
};

/// The float32 core's zone (latency 0, L = arc_segments, no scanner) for the velocity box.
/// With `physics`, step 1 is BM* (docs/braking-model.md).
[[nodiscard]] ZoneArea zone_area(std::span<const Vec2> shape, std::span<const BrakingMeasurement> table,
                                 const VelocityBox& box, int arc_segments = 8, const PhysicsConfig* physics = nullptr);

/// The +-error wheel-encoder box of a differential drive with wheels at y = +-track/2: the
/// bounding box of (v, w) over the four corners of the wheel-speed rectangle
/// [v_l (1 - e), v_l (1 + e)] x [v_r (1 - e), v_r (1 + e)], v_l,r = v -+ w track / 2.
[[nodiscard]] VelocityBox encoder_box(double v, double w, double error, double track);

struct AvailabilitySetup {
  std::string vehicle_name = "demo";
  std::vector<double> v_grid;  ///< default 0 .. v_max step v_max / 25
  std::vector<double> w_grid;  ///< default 0 .. 1.5 step 0.1
  std::vector<int> measurement_counts = {1, 2, 9};
  int arc_segments = 8;
  double encoder_error = 0.02;
  double track_width = 0.5;  ///< m, wheels at y = +-track/2
  double fig18_speed = 0;    ///< u of the Fig. 18 line (default v_max)
};

/// The whole study as one JSON document (grids with axes; see reference/SIMULATOR.md).
[[nodiscard]] std::string availability_json(const SimVehicle& vehicle, AvailabilitySetup setup);

}  // namespace sams::sim
