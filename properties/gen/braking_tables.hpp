// SPDX-License-Identifier: MIT
// Braking tables consistent with assumption A3b (convex through the origin, 1-16 entries) and,
// separately, tables that break it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "properties/gen/floats.hpp"
#include "sams/types.hpp"

namespace sams::gen {

/// Slopes of the polyline through (0, 0) never decrease, judged exactly (cross-multiplied in
/// long double, where products of floats are exact).
inline bool is_convex_table(const std::vector<BrakingMeasurement>& t) {
  long double pv = 0, ps = 0, dv = 0, ds = 0;
  for (std::size_t j = 0; j < t.size(); ++j) {
    const long double v = t[j].v, s = t[j].s;
    if (!(v > pv)) return false;
    if (j > 0 && (s - ps) * dv < ds * (v - pv)) return false;
    dv = v - pv;
    ds = s - ps;
    pv = v;
    ps = s;
  }
  return true;
}

/// s(v) = c1 v + c2 v^2 + c3 v^3 with c >= 0 (reaction distance, Coulomb and a stiffer part),
/// sampled at 1-16 increasing speeds up to v_max, rounded to float and repaired upwards where
/// the rounding dented the polyline, so the float table itself is convex.
inline rc::Gen<std::vector<BrakingMeasurement>> convex_table() {
  return rc::gen::exec([] {
    const int m = *rc::gen::weightedOneOf<int>({{3, rc::gen::just(1)}, {3, rc::gen::just(2)},
                                                {2, sams::gen::in_range(3, 10)}, {1, sams::gen::in_range(10, 17)}});
    const float v_max = *log_uniform(0.3f, 30.0f);
    const double c1 = *uniform(0.0f, 0.5f);
    const double c2 = *log_uniform(0.01f, 2.0f);
    const double c3 = *rc::gen::weightedOneOf<float>({{3, rc::gen::just(0.0f)}, {1, log_uniform(1e-4f, 0.05f)}});
    std::vector<float> speeds{v_max};
    for (int j = 1; j < m; ++j) speeds.push_back(*uniform(0.02f, 0.98f) * v_max);
    std::sort(speeds.begin(), speeds.end());
    speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
    const auto distance = [&](double v) { return c1 * v + c2 * v * v + c3 * v * v * v; };
    // Keep s <= 1000 m and s / v <= 1000 s (SPEC §3) by scaling the curve.
    const double peak = distance(v_max);
    const double scale = std::min({1.0, 900.0 / peak, 900.0 * v_max / peak});
    std::vector<BrakingMeasurement> t;
    for (float v : speeds) t.push_back({v, std::max(static_cast<float>(scale * distance(v)), 1e-6f)});
    for (std::size_t j = 1; j < t.size(); ++j) {
      std::vector<BrakingMeasurement> head(t.begin(), t.begin() + static_cast<long>(j) + 1);
      while (!is_convex_table(head)) {
        head[j].s = std::nextafter(head[j].s, 2000.0f);
      }
      t[j].s = head[j].s;
    }
    return t;
  });
}

/// A table with one dent: an interior measurement lifted above the chord of its neighbours
/// (the slope then decreases after it), or a first slope steeper than the second.
inline rc::Gen<std::vector<BrakingMeasurement>> non_convex_table() {
  return rc::gen::exec([] {
    std::vector<BrakingMeasurement> t = *rc::gen::suchThat(convex_table(), [](const auto& x) { return x.size() >= 2; });
    const std::size_t j = static_cast<std::size_t>(*sams::gen::in_range<int>(0, static_cast<int>(t.size()) - 1));
    const float lift = *uniform(0.05f, 0.9f);
    const float next_s = t[j + 1].s;
    t[j].s = t[j].s + lift * (next_s - t[j].s);
    while (is_convex_table(t)) t[j].s = std::nextafter(t[j].s, next_s);
    return t;
  });
}

}  // namespace sams::gen
