// SPDX-License-Identifier: MIT
// Footprints: convex polygons, unsorted non-convex point clouds, rectangles with the reference
// point off-centre or outside, and degenerate sets; sizes from 5 cm to 100 m.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "properties/gen/floats.hpp"
#include "sams/types.hpp"

namespace sams::gen {

inline float clamp_coordinate(double x) { return static_cast<float>(std::clamp(x, -100.0, 100.0)); }

/// n points on an ellipse of half-axes (a, b), shifted by (cx, cy): a convex polygon, ccw.
inline rc::Gen<std::vector<Vec2>> convex_polygon() {
  return rc::gen::exec([] {
    const int n = *sams::gen::in_range(3, 13);
    const float a = *log_uniform(0.025f, 50.0f);
    const float ratio = *uniform(0.2f, 1.0f);
    const float cx = *uniform(-0.5f, 0.5f) * a;
    const float cy = *uniform(-0.5f, 0.5f) * a * ratio;
    std::vector<double> angles;
    for (int i = 0; i < n; ++i) angles.push_back(*uniform(0.0f, 6.2831853f));
    std::sort(angles.begin(), angles.end());
    std::vector<Vec2> shape;
    for (double t : angles) {
      shape.push_back({clamp_coordinate(cx + a * std::cos(t)), clamp_coordinate(cy + a * ratio * std::sin(t))});
    }
    return shape;
  });
}

/// An unsorted cloud: its hull is the footprint, the interior points must not matter.
inline rc::Gen<std::vector<Vec2>> point_cloud() {
  return rc::gen::exec([] {
    const int n = *sams::gen::in_range(1, 40);
    const float size = *log_uniform(0.05f, 100.0f);
    std::vector<Vec2> shape;
    for (int i = 0; i < n; ++i) shape.push_back({*uniform(-size, size), *uniform(-size, size) * 0.6f});
    return shape;
  });
}

/// A rectangle whose reference point is near an edge or outside the footprint's centre.
inline rc::Gen<std::vector<Vec2>> offset_rectangle() {
  return rc::gen::exec([] {
    const float length = *log_uniform(0.05f, 60.0f);
    const float width = *uniform(0.1f, 1.0f) * length;
    const float back = *uniform(-0.2f, 1.2f) * length;  // > length: reference point outside
    const float side = *uniform(-0.6f, 0.6f) * width;
    const float x0 = -back, x1 = length - back, y0 = -width / 2 - side, y1 = width / 2 - side;
    return std::vector<Vec2>{{x1, y1}, {x0, y1}, {x0, y0}, {x1, y0}};
  });
}

/// One point, two points, collinear points, duplicates.
inline rc::Gen<std::vector<Vec2>> degenerate_footprint() {
  return rc::gen::exec([] {
    const float size = *log_uniform(0.05f, 50.0f);
    const Vec2 a{*uniform(-size, size), *uniform(-size, size)};
    const Vec2 b{*uniform(-size, size), *uniform(-size, size)};
    switch (*sams::gen::in_range(0, 4)) {
      case 0: return std::vector<Vec2>{a};
      case 1: return std::vector<Vec2>{a, b};
      case 2: return std::vector<Vec2>{a, {(a.x + b.x) / 2, (a.y + b.y) / 2}, b};
      default: return std::vector<Vec2>{a, b, a, b, {(a.x + b.x) / 2, (a.y + b.y) / 2}};
    }
  });
}

inline rc::Gen<std::vector<Vec2>> footprint() {
  return rc::gen::weightedOneOf<std::vector<Vec2>>(
      {{4, convex_polygon()}, {2, point_cloud()}, {3, offset_rectangle()}, {1, degenerate_footprint()}});
}

}  // namespace sams::gen
