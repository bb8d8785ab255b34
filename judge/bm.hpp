// SPDX-License-Identifier: MIT
// BM of docs/requirements.md §2 in long double, written from the formulas, not from core/ (the
// domain's alpha rules and the fast SZ-3 sweep move points with it); and BM-2, judged once, by the
// MPFR oracle.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "judge/verdict.hpp"
#include "reference/oracle_braking.hpp"
#include "sams/types.hpp"

namespace sams::judge {

/// D^2 = max |R_i|^2 in long double (exact: float squares fit long double's 64 bits).
inline long double radius_squared(const VehicleConfig& c) {
  long double d2 = 0;
  for (const Vec2& p : c.shape) {
    d2 = std::fmax(d2, static_cast<long double>(p.x) * p.x + static_cast<long double>(p.y) * p.y);
  }
  return d2;
}

/// BM from SPEC §2 in long double, written from the formulas, not from core/. A configuration
/// whose step 1 is BM* (physics) is evaluated by the MPFR oracle (the one BM* outside core/).
inline void bm_long_double(const VehicleConfig& c, long double v, long double w, long double* s, long double* a) {
  using LD = long double;
  if (c.has_physics && !c.paper_braking_model) {
    const oracle::BrakingOracle star(c);
    const BrakingConfigT<reference::Mp> r = star.bm(reference::Mp(static_cast<double>(v)), reference::Mp(static_cast<double>(w)));
    *s = static_cast<LD>(static_cast<double>(r.s));
    *a = static_cast<LD>(static_cast<double>(r.alpha));
    return;
  }
  const LD d = std::sqrt(radius_squared(c));
  const LD u = std::sqrt(v * v + d * d * w * w);
  const auto& t = c.braking;
  LD tau = 0;  // every branch below sets it
  if (u <= t[0].v) {
    tau = static_cast<LD>(t[0].s) / t[0].v;
  } else if (u > t.back().v) {
    tau = static_cast<LD>(t.back().s) * u * u / (static_cast<LD>(t.back().v) * t.back().v * t.back().v);
  } else {
    std::size_t j = 1;
    while (u > t[j].v) ++j;
    const LD v0 = t[j - 1].v, s0 = t[j - 1].s, v1 = t[j].v, s1 = t[j].s;
    tau = (s0 + (s1 - s0) * (u - v0) / (v1 - v0)) / u;
  }
  const LD time = tau + static_cast<LD>(c.latency);
  *s = time * v;
  *a = time * w;
}


/// BM-2 (docs/requirements.md §4): every BM(v, w) of the velocity box lies in the braking box,
/// judged by the MPFR oracle (reference/oracle_braking.hpp: the analytic extremes, a `grid` x `grid`
/// grid with the zero crossings, `random` seeded points). The fuzz targets pass a small grid and no
/// random points; the suite a dense one. worst: the largest excess beyond the box (m or rad).
Verdict judge_bm2(const VehicleConfig& config, const VelocityBox& velocity, const BrakingBox& box, int grid,
                  int random, std::uint64_t seed = 1);

}  // namespace sams::judge
