// SPDX-License-Identifier: MIT
#include "judge/exp1.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "judge/containment.hpp"

namespace sams::judge {

using oracle::P2;
using oracle::Real;

namespace {

std::string num(Real v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(v));
  return buf;
}

std::string point_text(P2 p) { return "(" + num(p.x) + ", " + num(p.y) + ")"; }

Verdict exp1_verdict(Outcome outcome, std::size_t cases, Real worst, std::string witness) {
  Verdict v;
  v.id = "EXP-1";
  v.outcome = outcome;
  v.cases = cases;
  v.worst = static_cast<double>(worst);
  v.bound = 0;
  v.unit = "m";
  v.witness = std::move(witness);
  return v;
}

// Strictly convex, counter-clockwise, winding once: every turn a left turn (exact) and the turns
// adding up to one full turn (a star polygon also turns left at every vertex).
std::string convexity_failure(std::span<const P2> poly) {
  const std::size_t n = poly.size();
  if (n < 3) {
    return "the polygon has " + std::to_string(n) + " vertices";
  }
  Real turning = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const P2 a = poly[i];
    const P2 b = poly[(i + 1) % n];
    const P2 c = poly[(i + 2) % n];
    if (oracle::orientation_sign(a, b, c) <= 0) {
      return "vertex " + std::to_string((i + 1) % n) + " " + point_text(b) +
             " is not a strict left turn: the polygon is not convex and counter-clockwise";
    }
    turning += std::atan2(oracle::cross(b - a, c - b), oracle::dot(b - a, c - b));
  }
  if (std::fabs(turning - 2 * std::numbers::pi_v<Real>) > 1e-6L) {
    return "the polygon turns " + num(turning) + " rad, not once around";
  }
  return {};
}

}  // namespace

Verdict judge_exp1(std::span<const P2> w, Real q, std::span<const P2> polygon, Real stated_excess,
                   Real* largest_excess) {
  if (w.empty() || !(q >= 0)) {
    return not_judged("EXP-1", "no zone: W is empty or q is not a non-negative number");
  }
  if (const std::string bad = convexity_failure(polygon); !bad.empty()) {
    return exp1_verdict(Outcome::fail, 0, 0, bad);
  }
  const std::vector<P2> hull = oracle::exact_hull(w);
  const std::size_t n = polygon.size();
  // Containment: every hull vertex's disk inside every edge's half-plane.
  Real worst = 0;  // largest q - distance, clipped at 0
  Real closest = 0;
  bool first = true;
  std::string witness;
  std::size_t cases = 0;
  for (std::size_t e = 0; e < n; ++e) {
    const P2 a = polygon[e];
    const P2 d = polygon[(e + 1) % n] - a;
    const Real len = oracle::norm(d);
    const P2 outward{d.y / len, -d.x / len};
    for (const P2& p : hull) {
      ++cases;
      const Real distance = oracle::dot(a - p, outward);  // >= 0: p on the inner side
      if (first || distance - q < closest) {
        closest = distance - q;
        first = false;
        if (q - distance > 0) {
          worst = q - distance;
          witness = "hull vertex " + point_text(p) + " is " + num(distance) +
                    " m from edge " + std::to_string(e) + ", less than q = " + num(q);
        }
      }
    }
  }
  // Excess: the polygon's vertices against A(W; q).
  const FastZone zone(w, q);
  Real excess = 0;
  std::size_t excess_at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Real e = zone.excess(polygon[i]);
    if (e > excess) {
      excess = e;
      excess_at = i;
    }
  }
  if (largest_excess != nullptr) {
    *largest_excess = excess;
  }
  const std::string excess_text = "largest excess " + num(excess) + " m at vertex " +
                                  std::to_string(excess_at) + " (stated " +
                                  num(stated_excess) + " m)";
  if (worst > 0) {
    return exp1_verdict(Outcome::fail, cases, worst, witness + "; " + excess_text);
  }
  if (excess > stated_excess) {
    return exp1_verdict(Outcome::fail, cases, 0,
                        "the zone is inside, but vertex " + point_text(polygon[excess_at]) + " is beyond the stated excess: " +
                            excess_text);
  }
  return exp1_verdict(Outcome::pass, cases, 0,
                      "every hull vertex at least q from every edge (closest by " +
                          num(closest) + " m); " + excess_text);
}

}  // namespace sams::judge
