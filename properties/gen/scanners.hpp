// SPDX-License-Identifier: MIT
// Scanner set-ups: poses inside the footprint (interior points and vertices), fields of view up
// to the full circle, 1-4096 sectors, units from 1 um to 1 m.
#pragma once

#include <vector>

#include "properties/gen/floats.hpp"
#include "sams/types.hpp"

namespace sams::gen {

/// A point of conv(shape): a vertex, or a convex combination of three points.
inline rc::Gen<Vec2> point_in_footprint(const std::vector<Vec2>& shape) {
  return rc::gen::exec([shape] {
    const auto pick = [&] { return shape[static_cast<std::size_t>(*sams::gen::in_range<int>(0, static_cast<int>(shape.size())))]; };
    if (*sams::gen::in_range(0, 3) == 0) return pick();
    const Vec2 a = pick(), b = pick(), c = pick();
    float wa = *uniform(0.0f, 1.0f), wb = *uniform(0.0f, 1.0f), wc = *uniform(0.0f, 1.0f);
    const float sum = wa + wb + wc;
    if (sum == 0.0f) return a;
    wa /= sum;
    wb /= sum;
    wc /= sum;
    return Vec2{wa * a.x + wb * b.x + wc * c.x, wa * a.y + wb * b.y + wc * c.y};
  });
}

inline rc::Gen<ScannerConfig> scanner(const std::vector<Vec2>& shape) {
  return rc::gen::exec([shape] {
    const Vec2 at = *point_in_footprint(shape);
    ScannerConfig s;
    s.x = at.x;
    s.y = at.y;
    s.theta = *uniform(-3.14159265f, 3.14159265f);
    if (*sams::gen::in_range(0, 4) == 0) {
      s.fov_min = -3.14159265f;
      s.fov_max = 3.14159265f;
    } else {
      s.fov_min = *uniform(-3.14159265f, 3.0f);
      s.fov_max = *uniform(s.fov_min + 0.01f, 3.14159265f);
    }
    s.sectors = *rc::gen::weightedOneOf<int>({{1, rc::gen::just(1)}, {4, sams::gen::in_range(2, 1025)},
                                              {1, sams::gen::in_range(1025, 4097)}});
    s.unit = *rc::gen::weightedOneOf<float>({{3, rc::gen::just(0.001f)}, {1, log_uniform(1e-6f, 1.0f)}});
    return s;
  });
}

}  // namespace sams::gen
