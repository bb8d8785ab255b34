// SPDX-License-Identifier: MIT
// Membership in a sphere-swept hull A(P; q) = conv(P) + disk(q), fast enough for fuzzing and exact
// where it matters: the building block of NUM-2 (num2.hpp) and of the sweeps of SZ-1/2/3.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reference/oracle_geometry.hpp"
#include "reference/reference.hpp"

namespace sams::judge {

using oracle::P2;
using oracle::Real;

/// A(P; q) with the membership of oracle::ConvexZone (distance to conv(P) minus q, against the
/// same tolerance 1e-15 max(1, |coordinates|, q)), decided by signed distances to the edge lines
/// (unit normals precomputed; a first pass in double) and falling back to exact segment
/// distances (long double) only for the edges a point is near or beyond. exact_hull of P;
/// agrees with oracle::hull_distance on that hull (cross_check_zone).
class FastZone {
 public:
  FastZone(std::span<const P2> points, Real q);
  /// dist(x, conv(P)) - q - tolerance(x): <= 0 inside.
  [[nodiscard]] Real excess(P2 x) const;
  [[nodiscard]] const std::vector<P2>& hull() const { return hull_; }
  [[nodiscard]] Real q() const { return q_; }

 private:
  [[nodiscard]] Real distance(P2 x) const;
  std::vector<P2> hull_;
  std::vector<P2> normals_;  ///< outward unit normal of edge i (hull[i] -> hull[i + 1])
  // The same in double for a first pass that only sorts out the points far inside or far
  // outside (by 1e-9 of the scale, 10^7 times double's rounding); everything near is long double.
  std::vector<double> hx_, hy_, nx_, ny_;
  double margin_ = 0;
  Real q_ = 0;
  Real scale_ = 1;
};

/// A(W_f32; q_f32) of a computed zone.
FastZone float_zone(const reference::ReferenceZone<float>& zone);

/// FastZone against oracle::hull_distance on its own hull, with oracle::ConvexZone's tolerance for
/// the points `w` and q (a self-check of the harness): empty when they agree, else where not.
std::string cross_check_zone(const FastZone& fast, std::span<const P2> w, Real q, std::span<const P2> queries);

/// The boundary samples of A(hull; r) that NUM-2 checks: oracle::buffered_boundary(hull, r, 16
/// directions, 0.01 rad, 9 per edge), the same points, with the arcs stepped by a rotation.
std::vector<P2> boundary_samples(std::span<const P2> hull, Real r);

}  // namespace sams::judge
