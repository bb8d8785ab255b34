// SPDX-License-Identifier: MIT
// Oracle geometry: points, rigid motion, convex hull, distance to a hull and the sphere-swept hull
// A(P; q) = conv(P) + disk(q), in long double.
//
// What it checks: membership of a point in A(P; q) (the `in_zone` oracle), on which the SZ-1/2/3
// and NUM-2 oracles are built.
//
// Why it shares no code with core: nothing here includes a core header except the plain value
// types (sams/types.hpp, for the input only). The hull is a monotone chain like the core's, but
// its own code over its own predicate (long double with an error bound, then MPFR, exact for
// any long double input; the core's is a float32 expansion), so an arithmetic or indexing slip
// in one is not repeated in the other (a gift-wrapping march with a plain long double predicate
// was the first choice and failed, see exact_hull); the motion is evaluated from SPEC §1 with its own sinc
// series; the distance to conv(P) is a point-to-segment minimum, which the core never computes.
// A bug in the core's hull, motion or buffer therefore cannot be repeated here.
//
// Tolerance: `ConvexZone::contains` accepts distance <= q + tolerance with
// tolerance = kRelativeTolerance * scale, scale = max(1 m, largest |coordinate| of P, of the
// query point, and q). The oracle's own rounding is a few dozen long double operations of relative
// error 2^-64 ~ 5.4e-20 each on magnitudes <= scale, plus the rounding of MPFR inputs to long double
// (2^-64): below 1e-17 * scale. kRelativeTolerance = 1e-15 is 100 times that, and 6e7 times below the
// smallest effect that matters (float32 rounding ~6e-8 of scale; q_num is 1e-3 of scale).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sams::oracle {

using Real = long double;

inline constexpr Real kRelativeTolerance = 1e-15L;

struct P2 {
  Real x = 0;
  Real y = 0;
};

inline P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
inline P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
inline P2 operator*(Real k, P2 a) { return {k * a.x, k * a.y}; }
inline Real dot(P2 a, P2 b) { return a.x * b.x + a.y * b.y; }
inline Real cross(P2 a, P2 b) { return a.x * b.y - a.y * b.x; }
Real norm(P2 a);

inline constexpr Real kPi = 3.141592653589793238462643383279502884L;

/// T(s, alpha) of SPEC §1 as a rotation matrix [[c, -s], [s, c]] and a translation: rotation by
/// alpha, then translation s sinc(alpha/2) (cos, sin)(alpha/2). The one definition of T outside
/// core/: every oracle and judge moves points with it (one transform for many points).
struct RigidMotion {
  Real c = 1, s = 0, tx = 0, ty = 0;
  [[nodiscard]] P2 apply(P2 p) const { return {c * p.x - s * p.y + tx, s * p.x + c * p.y + ty}; }
};
/// sinc is evaluated by its Taylor series below |x| = 1e-2 (exact to long double there), by
/// sin(x)/x above.
RigidMotion rigid_motion(Real s, Real alpha);

/// T(s, alpha) p = rigid_motion(s, alpha).apply(p).
P2 motion(Real s, Real alpha, P2 p);

/// The same motion from the instantaneous centre of rotation (0, s/alpha): c + R(alpha) (p - c),
/// or p + (s, 0) for alpha = 0. Independent of `motion`; the self-test compares the two.
P2 motion_about_centre(Real s, Real alpha, P2 p);

/// Sign of the orientation of (a, b, c), exact for any long double inputs: long double with an
/// error bound, then MPFR at the precision that makes the differences and products exact.
int orientation_sign(const P2& a, const P2& b, const P2& c);

/// Andrew's monotone chain over points sorted lexicographically without duplicates (at least
/// two), with the given exact orientation sign: the counter-clockwise hull from the smallest
/// point, collinear points dropped. exact_hull, the domain's scanner rule (judge/domain_config.cpp)
/// and the hull test's integer reference (tests/test_convex_hull.cpp) use it.
template <class P, class Sign>
std::vector<P> monotone_chain(const std::vector<P>& pts, Sign sign) {
  std::vector<P> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && sign(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && sign(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

/// Counter-clockwise convex hull without collinear or duplicate vertices, from the
/// lexicographically smallest point (0, 1 or 2 vertices for degenerate input): an octagon
/// filter, then monotone_chain with orientation_sign, so every decision is exact. It replaced a
/// gift wrapping with a long double predicate, which dropped true vertices at mixed magnitudes
/// ((0, 0) and (0, 2.8e-45) next to 0.3 m) and, on a nearly collinear footprint's motion, walked
/// back and forth between two points and returned a polygon 1.5 m short of its points (both
/// harness findings, corpus/README.md).
std::vector<P2> exact_hull(std::span<const P2> points);

/// Distance from x to the segment [a, b].
Real segment_distance(P2 x, P2 a, P2 b);

/// Distance from x to the convex polygon `hull` (counter-clockwise, as exact_hull): 0 inside.
Real hull_distance(std::span<const P2> hull, P2 x);

/// A(P; q): the hull of P (own), the buffer q and the tolerance scale.
class ConvexZone {
 public:
  ConvexZone(std::span<const P2> points, Real q);

  /// dist(x, conv(P)) - q: <= 0 inside A(P; q).
  [[nodiscard]] Real excess(P2 x) const;
  /// The oracle's rounding allowance for a query at x (see the header comment).
  [[nodiscard]] Real tolerance(P2 x) const;
  [[nodiscard]] bool contains(P2 x) const { return excess(x) <= tolerance(x); }

  [[nodiscard]] const std::vector<P2>& hull() const { return hull_; }
  [[nodiscard]] Real q() const { return q_; }
  [[nodiscard]] Real scale() const { return scale_; }

 private:
  std::vector<P2> hull_;
  Real q_ = 0;
  Real scale_ = 1;
};

/// Points on the boundary of A(hull; r) for a counter-clockwise hull: every vertex offset by r in
/// `directions` evenly spread directions; each vertex arc (between the outward normals of its two
/// edges) at angular steps of at most `arc_step` rad, ends included; each offset edge at
/// `per_edge` points, ends included.
std::vector<P2> buffered_boundary(std::span<const P2> hull, Real r, int directions, Real arc_step,
                                  int per_edge);

/// The worst point of a containment check.
struct ContainmentReport {
  bool holds = true;
  std::size_t checked = 0;
  Real worst_excess = 0;  ///< max over points of excess - tolerance (> 0: outside)
  P2 worst_point{};
};

/// NUM-2 form: A(inner; inner_q) within `outer`, checked on buffered_boundary(exact_hull(inner),
/// inner_q, 16 directions, 0.01 rad, 9 per edge). Both sets are convex, so containment of the
/// sampled boundary means containment of its convex hull; that hull misses A(inner; inner_q) only
/// between arc samples, by at most inner_q (1 - cos 0.005) = 1.25e-5 inner_q (the offset edges are
/// straight, their samples miss nothing). A violation shallower than that would be 80 times below
/// q_num whenever inner_q < scale, so it cannot hide a NUM-2 failure that matters.
ContainmentReport check_contains(const ConvexZone& outer, std::span<const P2> inner, Real inner_q);

}  // namespace sams::oracle
